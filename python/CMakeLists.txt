# The Python module: fapkit/_fapkit (pybind11 over the library) and the fapkit package's Python
# files, assembled under <build>/python so that PYTHONPATH=<build>/python imports it.
# NO_EXTRAS: no link-time optimisation (its serial-compilation notes would break the warning-free build).
pybind11_add_module(_fapkit MODULE NO_EXTRAS src/module.cpp src/streams.cpp src/faces.cpp src/tables.cpp src/conversion.cpp
  src/landmarks.cpp src/expressions.cpp src/action_units.cpp
  src/pictures.cpp src/file_commands.cpp)
target_link_libraries(_fapkit PRIVATE fapkit::fapkit)
fapkit_warnings(_fapkit)
set(package_dir ${PROJECT_BINARY_DIR}/python/fapkit)
set_target_properties(_fapkit PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fapkit/*)
foreach(file IN LISTS package_files)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${package_dir}/${name} COPYONLY)
endforeach()

if(FAPKIT_BUILD_TESTS)
  add_test(NAME python_tests
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FAPKIT_BIN=$<TARGET_FILE:fapkit_cli>;FAPKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR};FAPKIT_CORPUS_DIR=${FAPKIT_CORPUS_DIR}"
    SKIP_RETURN_CODE 77 TIMEOUT 600
    # The longest test (about 90 s): first, so that the others run beside it. Added last, a fresh
    # build's ctest (which has no timings yet) started it last and ran it alone.
    COST 1000)
endif()

install(TARGETS _fapkit LIBRARY DESTINATION ${FAPKIT_PYTHON_INSTALL_DIR}/fapkit)
install(FILES ${package_files} DESTINATION ${FAPKIT_PYTHON_INSTALL_DIR}/fapkit)

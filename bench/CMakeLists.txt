# One executable per bench/*.cpp, each linked to Google Benchmark and the library. The tests'
# generators (tests/*.hpp: synthetic landmark tracks) make the benchmarks' inputs too.
file(GLOB FAPKIT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS FAPKIT_BENCH_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fapkit::fapkit benchmark::benchmark fmt::fmt)
  fapkit_warnings(${name} TEST_CODE)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE FAPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endforeach()

# One library per layer (FAPKIT_LAYERS, docs/modules.md), each linking the layer before it and
# only what it needs: a program that reads FAP streams links fapkit::streams, and no dlib or
# FFmpeg; fapkit::fapkit is every layer.

# Data the library carries (cmake/embed.cmake): the specs/ tables (faces layer), and the player
# page's style and script (pictures layer, lib/src/pictures/player/).
file(GLOB_RECURSE FAPKIT_SPECS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/specs/*.xml ${PROJECT_SOURCE_DIR}/specs/*.fdt)
# Table I of the paper, a source of the expression library that `expressions build` and
# `evaluate` read by default: built in, so that they work from any folder.
list(APPEND FAPKIT_SPECS ${PROJECT_SOURCE_DIR}/samples/smile.fdt)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_specs.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} "-DFILES=${FAPKIT_SPECS}" -DFOLDER=${PROJECT_SOURCE_DIR}/specs -DNAME=spec
    -DHEADER=faces/embedded_specs.hpp -DLISTING=ON -DOUTPUT=${embedded} -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${FAPKIT_SPECS} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding specs/ into the library"
  VERBATIM)
set(player_assets_dir ${CMAKE_CURRENT_SOURCE_DIR}/src/pictures/player)
file(GLOB FAPKIT_PLAYER_ASSETS CONFIGURE_DEPENDS ${player_assets_dir}/*.css ${player_assets_dir}/*.js)
set(embedded_assets ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp)
add_custom_command(
  OUTPUT ${embedded_assets}
  COMMAND ${CMAKE_COMMAND} "-DFILES=${FAPKIT_PLAYER_ASSETS}" -DFOLDER=${player_assets_dir} -DNAME=asset
    -DHEADER=pictures/embedded_assets.hpp -DOUTPUT=${embedded_assets} -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${FAPKIT_PLAYER_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding the player's style and script into the library"
  VERBATIM)
set(FAPKIT_faces_EXTRA_SOURCES ${embedded})
set(FAPKIT_pictures_EXTRA_SOURCES ${embedded_assets})

# The file kinds a layer registers (lib/src/core/file_kind_registry.hpp): the program keeps the
# layer's registration function whenever it links the layer.
set(FAPKIT_model_REGISTRATIONS model fdt_sequence)
set(FAPKIT_faces_REGISTRATIONS face)
set(FAPKIT_streams_REGISTRATIONS stream)
set(FAPKIT_landmarks_REGISTRATIONS landmark)
set(FAPKIT_expressions_REGISTRATIONS script)
set(FAPKIT_pictures_REGISTRATIONS image)
set(FAPKIT_tracking_REGISTRATIONS video)

find_package(PkgConfig REQUIRED)
set(below "")
foreach(layer IN LISTS FAPKIT_LAYERS)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp)
  set(target fapkit_${layer})
  add_library(${target} ${sources} ${FAPKIT_${layer}_EXTRA_SOURCES})
  add_library(fapkit::${layer} ALIAS ${target})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC ${below} PRIVATE Eigen3::Eigen pugixml::pugixml fmt::fmt)
  foreach(registration IN LISTS FAPKIT_${layer}_REGISTRATIONS)
    target_link_options(${target} INTERFACE "LINKER:--undefined=fapkit_register_${registration}_file_kinds")
  endforeach()
  fapkit_warnings(${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer} VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR} POSITION_INDEPENDENT_CODE ON)
  set(below ${target})
endforeach()

# Images (PNG, JPEG in; PNG out): Debian's libstb-dev ships stb_image and stb_image_write compiled
# as libstb, found through its pkg-config file. Animated GIF out: Debian's libgif-dev (giflib),
# found by CMake's FindGIF.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)
find_package(GIF REQUIRED)
target_link_libraries(fapkit_pictures PRIVATE PkgConfig::STB GIF::GIF)
# The face tracker (lib/src/tracking): dlib's face detector and shape predictor (the predictor's
# model is in libdlib-data, read at run time) and FFmpeg's libraries to decode video.
include(${PROJECT_SOURCE_DIR}/cmake/tracking_dependencies.cmake)
target_link_libraries(fapkit_tracking PRIVATE PkgConfig::DLIB PkgConfig::FFMPEG)
# dlib's detector and predictor are templates compiled into face_detector.cpp: unoptimised (the
# Debug preset) they are too slow for the tests, so that file is optimised in every build type.
# It is compiled without the sanitizers too: under them dlib's HOG scanning took 92% of the
# tracking tests' time (their ASan run: 113 s of processor time, 46 s after). The file's own code
# is the glue around dlib, which the release tests run.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/tracking/face_detector.cpp PROPERTIES COMPILE_OPTIONS
  "-O2;-fno-sanitize=all")

add_library(fapkit INTERFACE)
add_library(fapkit::fapkit ALIAS fapkit)
target_link_libraries(fapkit INTERFACE fapkit_operations)

# The project's build tools for the shipped libraries (lib/tools: how specs/expressions and
# specs/aus are made, the library's leave-one-source-out evaluation), for `fapkit expressions
# build` and `evaluate` and their tests: in the tree only, not installed, not the library's API.
add_library(fapkit_tools STATIC ${CMAKE_CURRENT_SOURCE_DIR}/tools/library_build.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tools/recognition_evaluation.cpp)
target_include_directories(fapkit_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fapkit_tools PUBLIC fapkit_pictures PRIVATE fmt::fmt)
fapkit_warnings(fapkit_tools)
set_target_properties(fapkit_tools PROPERTIES POSITION_INDEPENDENT_CODE ON)

include(CMakePackageConfigHelpers)
# Two export sets: the layers without the tracker, and the tracker with fapkit::fapkit, so that
# fapkitConfig.cmake looks for dlib and FFmpeg only where the tracking component is asked for.
set(untracked_layers ${FAPKIT_LAYERS})
list(REMOVE_ITEM untracked_layers tracking operations)
list(TRANSFORM untracked_layers PREPEND fapkit_ OUTPUT_VARIABLE untracked_targets)
install(TARGETS ${untracked_targets} EXPORT fapkitTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS fapkit_tracking fapkit_operations fapkit EXPORT fapkitTrackingTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/fapkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT fapkitTargets NAMESPACE fapkit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fapkit)
install(EXPORT fapkitTrackingTargets NAMESPACE fapkit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fapkit)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fapkitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/fapkitConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fapkit)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fapkitConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fapkitConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/fapkitConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/tracking_dependencies.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fapkit)

file(GLOB_RECURSE FAPKIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# Data the library carries (cmake/embed.cmake): the specs/ tables, and the player page's style
# and script (lib/src/pictures/player/).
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

add_library(fapkit ${FAPKIT_SOURCES} ${embedded} ${embedded_assets})
add_library(fapkit::fapkit ALIAS fapkit)
target_include_directories(fapkit
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(fapkit PUBLIC cxx_std_20)
fapkit_warnings(fapkit)
# Images (PNG, JPEG in; PNG out): Debian's libstb-dev ships stb_image and stb_image_write compiled
# as libstb, found through its pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)
# Animated GIF out: Debian's libgif-dev (giflib), found by CMake's FindGIF.
find_package(GIF REQUIRED)
# The face tracker (lib/src/tracking): dlib's face detector and shape predictor (the predictor's
# model is in libdlib-data, read at run time) and FFmpeg's libraries to decode video.
include(${PROJECT_SOURCE_DIR}/cmake/tracking_dependencies.cmake)
target_link_libraries(fapkit PRIVATE Eigen3::Eigen pugixml::pugixml fmt::fmt PkgConfig::STB GIF::GIF PkgConfig::DLIB
  PkgConfig::FFMPEG)
# dlib's detector and predictor are templates compiled into face_detector.cpp: unoptimised (the
# Debug preset) they are too slow for the tests, so that file is optimised in every build type.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/tracking/face_detector.cpp PROPERTIES COMPILE_OPTIONS -O2)
set_target_properties(fapkit PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  POSITION_INDEPENDENT_CODE ON)

# The project's build tools for the shipped libraries (lib/tools: how specs/expressions and
# specs/aus are made, the library's leave-one-source-out evaluation), for `fapkit expressions
# build` and `evaluate` and their tests: in the tree only, not installed, not the library's API.
add_library(fapkit_tools STATIC ${CMAKE_CURRENT_SOURCE_DIR}/tools/library_build.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tools/recognition_evaluation.cpp)
target_include_directories(fapkit_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fapkit_tools PUBLIC fapkit PRIVATE fmt::fmt)
fapkit_warnings(fapkit_tools)
set_target_properties(fapkit_tools PROPERTIES POSITION_INDEPENDENT_CODE ON)

include(CMakePackageConfigHelpers)
install(TARGETS fapkit EXPORT fapkitTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/fapkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT fapkitTargets NAMESPACE fapkit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fapkit)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fapkitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/fapkitConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fapkit)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fapkitConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fapkitConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/fapkitConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/tracking_dependencies.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fapkit)

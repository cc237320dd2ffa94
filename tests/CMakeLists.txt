find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake OPTIONAL RESULT_VARIABLE have_discover)

set(FAPKIT_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus" CACHE PATH
  "The real FAP streams and faces; tests that need them are skipped where it is absent")

# One executable per tests/test_*.cpp and tests/cli/test_*.cpp, so that each module's tests build
# and fail alone.
add_library(fapkit_test_support STATIC main.cpp support.cpp)
target_link_libraries(fapkit_test_support PUBLIC fapkit::fapkit fapkit_tools doctest::doctest pugixml::pugixml fmt::fmt)
target_include_directories(fapkit_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
fapkit_warnings(fapkit_test_support TEST_CODE)
# PUBLIC: the tests reuse this target's precompiled header, which needs the same flags.
target_compile_options(fapkit_test_support PUBLIC ${FAPKIT_TEST_CODE_FLAGS})
# The headers nearly every test includes: about a tenth of each test file's compile time.
target_precompile_headers(fapkit_test_support PUBLIC <doctest/doctest.h> <fmt/format.h> <pugixml.hpp> <algorithm>
                          <array> <cmath> <filesystem> <fstream> <functional> <map> <memory> <optional> <random>
                          <set> <span> <sstream> <string> <string_view> <vector>)
# main.cpp defines DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN before including doctest: the
# precompiled header would include it first and leave the test runner out.
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_compile_definitions(fapkit_test_support PUBLIC
  FAPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FAPKIT_CORPUS_DIR="${FAPKIT_CORPUS_DIR}"
  FAPKIT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FAPKIT_BIN="$<IF:$<TARGET_EXISTS:fapkit_cli>,$<TARGET_FILE:fapkit_cli>,fapkit>")

# Tests labelled release_only, which scripts/test leaves out of the sanitizer build, since they
# take minutes under ASan and other tests cover their code there: the tracking commands' tests
# run the face detector on many frames through the fapkit command (test_tracking runs the same
# library code); the malformed inputs start the command hundreds of times (the fuzzers and the
# readers' tests read such inputs under ASan).
set(FAPKIT_RELEASE_ONLY_TESTS test_tracking_cli test_malformed_cli)

# The command's own tests (they run the fapkit executable) are under cli/.
file(GLOB FAPKIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp)
foreach(source IN LISTS FAPKIT_TEST_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  set(labels "")
  if(name IN_LIST FAPKIT_RELEASE_ONLY_TESTS)
    set(labels release_only)
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fapkit_test_support)
  fapkit_warnings(${name} TEST_CODE)
  target_precompile_headers(${name} REUSE_FROM fapkit_test_support)
  if(TARGET fapkit_cli)
    add_dependencies(${name} fapkit_cli)
  endif()
  if(have_discover)
    doctest_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES SKIP_RETURN_CODE 77 LABELS "${labels}")
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "${labels}")
  endif()
endforeach()

# The image tests write JPEGs with stb_image_write (the library reads JPEG, writes only PNG);
# the GIF tests read GIFs back with stb_image (gif_frames.hpp).
foreach(name IN ITEMS test_image test_gif test_warp_cli)
  if(TARGET ${name})
    target_link_libraries(${name} PRIVATE PkgConfig::STB)
  endif()
endforeach()

# The installed tree works for another project: install into a scratch prefix, then
# configure and build tests/consumer against it with find_package(fapkit).
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DSAMPLE_STREAM=${CMAKE_CURRENT_SOURCE_DIR}/data/wave.fap
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)

# The HTML player in headless chromium (skipped when chromium is not installed).
if(TARGET fapkit_cli)
  add_test(NAME player_browser
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/player_browser.sh $<TARGET_FILE:fapkit_cli> ${CMAKE_CURRENT_SOURCE_DIR}/data/wave.fap)
  set_tests_properties(player_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

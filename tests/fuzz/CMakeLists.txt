# libFuzzer targets, one per tests/fuzz/fuzz_<target>.cpp (scripts/fuzz builds and runs them).
# Only with clang: configure a build of its own with -DCMAKE_CXX_COMPILER=clang++
# -DFAPKIT_BUILD_FUZZ=ON. The library is instrumented too (coverage, ASan, UBSan), so every
# executable of that build links the sanitizer runtimes.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FAPKIT_BUILD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(FAPKIT_FUZZ_SANITIZERS address,undefined)
set(sanitizer_flags -fsanitize=${FAPKIT_FUZZ_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
foreach(layer IN LISTS FAPKIT_LAYERS)
  target_compile_options(fapkit_${layer} PRIVATE -fsanitize=fuzzer-no-link ${sanitizer_flags})
  target_link_options(fapkit_${layer} INTERFACE -fsanitize=${FAPKIT_FUZZ_SANITIZERS})
endforeach()

# Every target reads through fuzz_inputs.hpp, whose readers reach up to the tracking layer (the
# video reader); none needs the operations above it. `fuzz_targets` builds the targets and only
# what they link, which is what scripts/fuzz builds.
add_custom_target(fuzz_targets)
file(GLOB FAPKIT_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source IN LISTS FAPKIT_FUZZ_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  add_dependencies(fuzz_targets ${name})
  target_link_libraries(${name} PRIVATE fapkit::tracking)
  fapkit_warnings(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${sanitizer_flags})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

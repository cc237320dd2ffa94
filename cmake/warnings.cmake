# The warnings every target of the project is built with; FAPKIT_WERROR=ON makes them errors
# (scripts/test turns it on, so that a new warning fails CI).
option(FAPKIT_WERROR "Treat compiler warnings of the project's own targets as errors" OFF)

# fapkit_warnings(target [TEST_CODE]): TEST_CODE (tests, benchmarks) leaves out GCC 12's
# -Wmaybe-uninitialized and -Wrestrict, whose known false positives at -O3 fire on temporaries
# of option structs holding a std::function and on std::string concatenation inlined into long
# test functions; the library, the command and the Python module keep them.
function(fapkit_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${FAPKIT_WERROR}>:-Werror>)
  if("TEST_CODE" IN_LIST ARGN AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized -Wno-restrict)
  endif()
endfunction()

# The warnings every target of the project is built with; FAPKIT_WERROR=ON makes them errors
# (scripts/test turns it on, so that a new warning fails CI).
option(FAPKIT_WERROR "Treat compiler warnings of the project's own targets as errors" OFF)

function(fapkit_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${FAPKIT_WERROR}>:-Werror>)
endfunction()

#include "fuzz_main.hpp"

FAPKIT_FUZZ_TARGET(layout)

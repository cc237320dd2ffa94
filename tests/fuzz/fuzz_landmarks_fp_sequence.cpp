#include "fuzz_main.hpp"

FAPKIT_FUZZ_TARGET(landmarks_fp_sequence)

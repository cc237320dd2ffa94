#pragma once
// The libFuzzer entry point of one target: FAPKIT_FUZZ_TARGET(fap_text) in fuzz_fap_text.cpp.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_inputs.hpp"

#define FAPKIT_FUZZ_TARGET(target)                                                       \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {    \
    ::fapkit::fuzz::target(std::string_view(reinterpret_cast<const char*>(data), size)); \
    return 0;                                                                            \
  }

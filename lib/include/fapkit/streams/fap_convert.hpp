#pragma once
// Re-emitting a FAP stream canonically (fapkit convert): frames numbered 0..n-1 unless the
// source's numbers are kept, optionally resampled to another rate, frame by frame in constant
// memory. With a rate, a file is read twice (the first pass finds whether its frame numbers
// are milliseconds); standard input, which cannot be read twice, is held compactly
// (fap_frame_store.hpp).
#include <optional>
#include <string>

#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_writer.hpp"

namespace fapkit {

struct FapConvertOptions {
  ReadOptions read;
  WriteOptions write;
  std::optional<double> fps;  // resample to this rate (fap_resample.hpp)
};

// Reads input ("-": standard input) and writes output whole or not at all ("-": standard output).
// Throws InvalidArgument, before reading, for an output whose extension says another format
// (check_fap_output_path).
void convert_fap_file(const std::string& input, const std::string& output, const FapConvertOptions& options);

}  // namespace fapkit

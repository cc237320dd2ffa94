#pragma once
// Every frame of a stream as a table, into an FDT sequence (fapkit fap2fdt --all), on several
// threads: the stream is read ahead in chunks of frames while worker threads fit and format the
// chunks before (each with its own converter); the worker that finishes a chunk writes the
// complete chunks in stream order, so the file is the same whatever the thread count.
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/model/fdt_sequence.hpp"
#include "fapkit/streams/fap_reader.hpp"

namespace fapkit {

struct SequenceConversionOptions {
  ConvertOptions convert;
  unsigned threads = 0;  // worker threads; 0: one per core
  std::size_t chunk_frames = 2048;
};

// Reads the reader to its end and writes every frame to the writer (not finished here). Returns
// the frames written. A reader's error is thrown once the workers have stopped, with nothing
// after the last whole chunk written.
long long convert_stream_to_sequence(FapReader& reader, const FaceRig& rig, FdtSequenceWriter& writer,
                                     const SequenceConversionOptions& options = {});

}  // namespace fapkit

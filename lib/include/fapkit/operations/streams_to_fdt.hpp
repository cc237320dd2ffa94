#pragma once
// `fapkit fap2fdt` as one operation: FAP streams to one Facial Deformation Table, a frame of each
// (the apex, the plateau or an index) fitted on a face, several streams read and fitted in
// parallel and made into their mean and spread. The table's name, the expansion of folders and
// the rule that one failing stream leaves no table are decided here; the command and the Python
// module only call it.
#include <cstddef>
#include <exception>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit {

struct StreamsToFdtRequest {
  std::vector<std::string> inputs;  // streams ("-": standard input) or folders (every .fap below)
  FrameChoice choice = FrameChoice::apex;
  std::size_t index = 0;  // the frame, for FrameChoice::index (0-based)
  ConvertOptions convert;
  // The table's expression; empty: the first input's name as given (a folder's name for the
  // streams below it), or for a stream on standard input its header's name.
  std::string expression;
  unsigned jobs = 0;  // streams read at once (0: one per core)
};

// One stream's frame and its fit; `error` set instead when the stream failed.
struct StreamFit {
  std::string input;
  ChosenFrame chosen;
  FrameFdt fdt;
  std::vector<Warning> warnings;  // the reader's, in order
  std::exception_ptr error;
};

struct StreamsToFdtResult {
  std::vector<StreamFit> fits;  // per stream, in the order of the expanded inputs
  std::size_t failed = 0;
  std::optional<Fdt> table;  // the stream's table, or the mean of several; none when any failed
};

struct StreamsToFdtProgress {
  // Each stream's fit, in input order, as soon as it and all before it are done (on the calling
  // thread): a command prints its report there.
  std::function<void(const StreamFit&)> completed;
  std::function<void(std::size_t done, std::size_t total)> progress;
};

// Throws InvalidArgument when the inputs name no stream at all (an empty folder). A stream that
// fails is a StreamFit with its error (a stream on standard input without a name, when nothing
// else names the table, among them), and the others are still fitted.
StreamsToFdtResult streams_to_fdt(const FaceRig& rig, const StreamsToFdtRequest& request,
                                  const StreamsToFdtProgress& progress = {});

}  // namespace fapkit

#pragma once
// `fapkit fdt apply` as one operation: a person's landmark set (a landmark file, or an image
// through the face tracker) deformed by a table, written back in the format it was read in. The
// command and Python's fapkit.apply_fdt (given a landmark file) call it.
#include <optional>
#include <string>

#include "fapkit/core/error.hpp"
#include "fapkit/landmarks/landmark_input.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/operations/landmark_request.hpp"

namespace fapkit {

struct ApplyTableRequest {
  // How the set is read: its layout, a MediaPipe file's image size, the tracker for images. The
  // set is read as the file holds it (not frontalised), since it is written back so.
  LandmarkRequest landmarks;
  double intensity = 1;  // 0 neutral, 1 the table as it is, above 1 exaggerated
};

struct AppliedTable {
  LandmarkFileSet set;   // as read
  LandmarkFrame moved;   // in fapkit's frame, as the set
};

// Throws what reading the set and apply_fdt throw.
AppliedTable apply_table_to_landmarks(const Fdt& table, const std::string& landmarks, const ApplyTableRequest& request,
                                      const WarningSink& warnings = {});

// The table applied and the moved set written to `output` whole or not at all, in the format
// read (its folder checked before the set is read; a name whose extension says another format
// refused, InvalidArgument, before anything is written; "-": standard output).
AppliedTable apply_table_file(const Fdt& table, const std::string& landmarks, const std::string& output,
                              const ApplyTableRequest& request, const WarningSink& warnings = {});

}  // namespace fapkit

#pragma once
// Action-unit intensities per frame, read from the CSV files facial-behaviour tools write
// (docs/action-units.md), told apart by their header:
//   openface  OpenFace FeatureExtraction: columns AU01_r .. AU45_r on 0..5 (0 absent, 5 maximal),
//             with frame, timestamp and success; intensity = r / 5 (FACS's E = the table's full
//             intensity). Presence columns (_c) and every other block are ignored.
//   pyfeat    py-feat's detector output (a FaceRectX or FaceScore column): columns AU01 .. AU43
//             holding probabilities 0..1, used as intensities (py-feat gives no intensity).
//             A row without a face (empty or NaN FaceScore) is a row without a face.
//   plain     frame,AU01,AU02,...: a frame column and action units, 0..1 of the table's full
//             intensity; fapkit aus's CSV is one (its input and residual columns and its per-side
//             AU12L/AU12R columns are skipped: the bilateral column is blended).
// One pass, a row at a time, in constant memory. AU45 (blink) goes to AU43's table
// (library_action_unit_index). Errors are ParseError at file:line:column: a header of none of
// these forms, a plain column that is no action unit of the library, a value that is no number
// or is outside its scale, frames missing (a frame number that is not the one before plus 1),
// a row with another field count. Warnings:
//   W-AU-UNUSED  action-unit columns the library has no table for (py-feat's AU11, AU28), once
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/core/error.hpp"

namespace fapkit {

enum class AuCsvKind { openface, pyfeat, plain };
std::string_view to_string(AuCsvKind kind);

inline constexpr std::size_t library_action_unit_count = 20;

struct AuIntensityFrame {
  long long number = 0;  // the file's frame number (rows counted from 0 where it has none)
  double time = 0;       // seconds, where the file has timestamps (OpenFace); else 0
  bool face = true;      // false: OpenFace success 0, py-feat no face: the intensities mean nothing
  // Per unit of library_action_units(), 0 where the file has no column for it.
  std::array<double, library_action_unit_count> intensity{};
  int line = 0;
};

class AuIntensityReader {
 public:
  // Reads the header. Throws IoError, ParseError.
  explicit AuIntensityReader(const std::string& path, const WarningSink& warnings = {});
  ~AuIntensityReader();
  AuIntensityReader(const AuIntensityReader&) = delete;
  AuIntensityReader& operator=(const AuIntensityReader&) = delete;

  AuCsvKind kind() const;
  const std::string& name() const;
  // The FACS numbers of the file's columns that the library has tables for, in column order.
  const std::vector<int>& units() const;
  // The next row; false at the end. Throws ParseError.
  bool next(AuIntensityFrame& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fapkit

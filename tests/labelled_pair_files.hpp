#pragma once
// Labelled pairs written as files: each set as .pts under `dir`/sets/, and the pairs CSV
// (subject,neutral,expressive,label) beside them, as `expressions train --pairs` reads it.
#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <vector>

#include "fapkit/expressions/labelled_pairs.hpp"
#include "landmark_faces.hpp"
#include "landmark_files.hpp"
#include "support.hpp"

namespace fapkit::test {

// Returns the CSV's path.
inline fs::path write_pairs_csv(const fs::path& dir, const std::vector<LabelledPair>& pairs) {
  std::string csv = "subject,neutral,expressive,label\n";
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::string neutral = fmt::format("sets/{}_n.pts", i), expressive = fmt::format("sets/{}_e.pts", i);
    fs::create_directories(dir / "sets");
    write_text(dir / neutral, pts_text(present(pairs[i].neutral)));
    write_text(dir / expressive, pts_text(present(pairs[i].expressive)));
    csv += fmt::format("{},{},{},{}\n", pairs[i].subject, neutral, expressive, pairs[i].label);
  }
  write_text(dir / "pairs.csv", csv);
  return dir / "pairs.csv";
}

}  // namespace fapkit::test

#pragma once
// The corpus's Greta heads as synthetic 68-point faces (landmark_faces.hpp), for the tests that
// try a method on faces of other shapes than the built-in one. Needs the test support library
// (corpus_dir), so the benchmarks, which share landmark_faces.hpp, do not include it.
#include <fmt/format.h>

#include <functional>
#include <string>
#include <vector>

#include "fapkit/faces/face.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "landmark_faces.hpp"
#include "support.hpp"

namespace fapkit::test {

// The corpus's Greta heads whose 68 landmarks the layout accepts (check_landmarks; the greta
// head's come out upside down after pupil normalisation, its eye points mirrored); `left_out`
// hears why a head is not taken. None without the corpus.
inline std::vector<Face> corpus_heads_in_68_landmarks(const std::function<void(const std::string&)>& left_out = {}) {
  std::vector<Face> faces;
  const fs::path corpus = corpus_dir();
  if (corpus.empty()) return faces;
  for (const char* head : {"girl", "greta"}) {
    const fs::path path = corpus / "semaine/c++/src/Greta/Greta/bin/characters/heads/vertices" / fmt::format("{}_FDPs.txt", head);
    if (!fs::exists(path)) continue;
    Face face = load_face(path.string(), [](const Warning&) {});
    face.name = head;
    try {
      check_landmarks(ibug68_on(face), builtin_layout("ibug68"));
    } catch (const ParseError& e) {
      if (left_out) left_out(e.what());
      continue;
    }
    faces.push_back(std::move(face));
  }
  return faces;
}

}  // namespace fapkit::test

// face_label.hpp: how legends and reports name a face.
#include "fapkit/faces/face_label.hpp"
#include "support.hpp"

using namespace fapkit;

TEST_CASE("the built-in face is labelled (built in), a face file by its file name") {
  CHECK(face_label(default_face().name, std::string(default_face_path)) == default_face().name + " (built in)");
  CHECK(face_label("Alice", "faces/alice_FDPs.txt") == "Alice (alice_FDPs.txt)");
}

// Where an output may go (fapkit/core/output_path.hpp): its name says its format, its folder exists.
#include "fapkit/core/output_path.hpp"

#include <filesystem>
#include <string>

#include "fapkit/core/error.hpp"
#include "support.hpp"

using namespace fapkit;

namespace {

std::string refusal(const std::string& path, std::initializer_list<std::string_view> extensions) {
  try {
    check_output_path(path, extensions, "a PNG image");
  } catch (const InvalidArgument& error) {
    CHECK(error.where().file == path);
    return error.message();
  }
  return "";
}

}  // namespace

TEST_CASE("an output named for another format is refused, and its own extension in any case, no extension and - pass") {
  CHECK(refusal("out.jpg", {".png"}) == "this command writes a PNG image (.png); a .jpg name would say another format");
  CHECK(refusal("OUT.PNG", {".png"}).empty());
  CHECK(refusal("out", {".png"}).empty());
  CHECK(refusal("-", {".png"}).empty());
  CHECK(refusal("clip.gif", {".gif", ".png"}).empty());
  CHECK_THROWS_AS(check_fap_output_path("stream.csv"), InvalidArgument);
  CHECK_NOTHROW(check_fap_output_path("stream.fap"));
}

TEST_CASE("an output in a folder that does not exist, or whose folder is a file, is refused before any work") {
  const fapkit::test::TempDir scratch;
  const std::filesystem::path& folder = scratch.path();
  CHECK(refusal((folder / "missing" / "out.png").string(), {".png"}).starts_with("the folder "));
  CHECK(refusal((folder / "missing" / "out.png").string(), {".png"}).ends_with("does not exist (make it first)"));
  CHECK(refusal((folder / "out.png").string(), {".png"}).empty());
  const std::string file = (folder / "plain").string();
  fapkit::test::write_text(file, "x");
  CHECK(refusal(file + "/out.png", {".png"}) == file + " is not a folder");
  CHECK_NOTHROW(check_output_folder("bare-name.png"));  // the current folder
}

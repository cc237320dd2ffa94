#pragma once
// Shared helpers of the test suite: the real corpus (skipped with a message where it is
// absent), scratch folders, and running the fapkit command.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <pugixml.hpp>
#include <string>
#include <vector>

#include "fapkit/conversion/fdt_to_fap.hpp"

namespace fapkit::test {

namespace fs = std::filesystem;

inline fs::path source_dir() { return FAPKIT_SOURCE_DIR; }
inline fs::path test_data() { return FAPKIT_TEST_DATA; }
// The files the operation tests take: the shipped smile table, the test wave stream, a landmark file.
inline std::string smile_table_path() { return (source_dir() / "samples" / "smile.fdt").string(); }
inline std::string wave_stream_path() { return (test_data() / "wave.fap").string(); }
inline std::string landmark_data_path(const std::string& name) { return (test_data() / "landmarks" / name).string(); }

// What the tests ask of a command's text output.
inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
inline std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}
inline std::size_t count_occurrences(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// The corpus folder beside the checkout, or empty when this clone has none.
fs::path corpus_dir();
// Every file below the corpus with this extension, sorted. Skips the test where the corpus
// is absent and fails it where the corpus holds no such file (a loop over nothing passes).
std::vector<fs::path> corpus_files(const std::string& extension);

// The exit code ctest reports as "skipped" (SKIP_RETURN_CODE in tests/CMakeLists.txt).
inline constexpr int skip_exit_code = 77;
// Ends the test executable with skip_exit_code. ctest runs one test case per process, so
// exactly the test that needs the missing input is reported as skipped, not as passed.
[[noreturn]] void skip_test(const std::string& why);

// Use at the top of a test that needs ../shared/corpus.
#define FAPKIT_REQUIRE_CORPUS()                                                                     \
  do {                                                                                             \
    if (::fapkit::test::corpus_dir().empty())                                                      \
      ::fapkit::test::skip_test("../shared/corpus is not beside this checkout");                   \
  } while (false)

// FDT -> FAP on the built-in face, prepared once.
const FdtToFapConverter& default_to_fap();

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs the built fapkit command with a shell-quoted argument list; standard input is empty,
// or the file `input`.
CommandResult run_fapkit(const std::vector<std::string>& args, const fs::path& input = "/dev/null");
// The same with standard input, output and error on a pseudo-terminal (util-linux `script`), as a
// user at a terminal runs it: `out` is all the terminal showed, both streams together. Skips the
// test where `script` is not installed.
CommandResult run_fapkit_on_terminal(const std::vector<std::string>& args);

// Parses generated XML (SVG, the player page) and checks its root element's name.
pugi::xml_document parse_xml(const std::string& text, const std::string& root);

std::string read_text(const fs::path& path);
// The lines of a text, without their line ends.
std::vector<std::string> lines_of(const std::string& text);
void write_text(const fs::path& path, const std::string& text);

}  // namespace fapkit::test

#pragma once
// Shared helpers of the test suite: the real corpus (skipped with a message where it is
// absent), scratch folders, and running the fapkit command.
#include <doctest/doctest.h>

#include <filesystem>
#include <pugixml.hpp>
#include <string>
#include <vector>

namespace fapkit::test {

namespace fs = std::filesystem;

inline fs::path source_dir() { return FAPKIT_SOURCE_DIR; }
inline fs::path test_data() { return FAPKIT_TEST_DATA; }

// The corpus folder beside the checkout, or empty when this clone has none.
fs::path corpus_dir();
// Every file below the corpus with this extension, sorted.
std::vector<fs::path> corpus_files(const std::string& extension);

// Use at the top of a test that needs ../shared/corpus.
#define FAPKIT_REQUIRE_CORPUS()                                                    \
  do {                                                                            \
    if (::fapkit::test::corpus_dir().empty()) {                                   \
      MESSAGE("skipped: ../shared/corpus is not beside this checkout");           \
      return;                                                                     \
    }                                                                             \
  } while (false)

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

// Runs the built fapkit command with a shell-quoted argument list.
CommandResult run_fapkit(const std::vector<std::string>& args);

// Parses generated XML (SVG, the player page) and checks its root element's name.
pugi::xml_document parse_xml(const std::string& text, const std::string& root);

std::string read_text(const fs::path& path);
void write_text(const fs::path& path, const std::string& text);

}  // namespace fapkit::test

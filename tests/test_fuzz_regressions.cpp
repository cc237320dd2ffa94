// Replays what the fuzzers found (tests/data/fuzz/<target>/*, each file a reproducer) through
// the same code as the fuzz targets: each input parses or is refused with fapkit::Error.
#include <algorithm>
#include <filesystem>
#include <vector>

#include "fuzz/fuzz_inputs.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using fapkit::test::read_text;
using fapkit::test::test_data;

namespace {

fs::path reproducers() { return test_data() / "fuzz"; }

std::vector<fs::path> sorted_entries(const fs::path& folder) {
  std::vector<fs::path> entries;
  if (fs::is_directory(folder))
    for (const auto& entry : fs::directory_iterator(folder)) entries.push_back(entry.path());
  std::sort(entries.begin(), entries.end());
  return entries;
}

}  // namespace

TEST_CASE("every reproducer folder is named after a fuzz target") {
  for (const fs::path& folder : sorted_entries(reproducers())) {
    CAPTURE(folder.filename().string());
    CHECK(fs::is_directory(folder));
    CHECK(fapkit::fuzz::find_target(folder.filename().string()) != nullptr);
  }
}

TEST_CASE("every reproducer parses or is refused with fapkit::Error") {
  int replayed = 0;
  for (const fs::path& folder : sorted_entries(reproducers())) {
    const fapkit::fuzz::Target* target = fapkit::fuzz::find_target(folder.filename().string());
    if (!target) continue;
    for (const fs::path& file : sorted_entries(folder)) {
      CAPTURE(file.string());
      const std::string input = read_text(file);
      CHECK_NOTHROW(target->run(input));
      ++replayed;
    }
  }
  MESSAGE(replayed << " reproducers replayed");
  CHECK(replayed > 0);
}

TEST_CASE("a finding is reported, a refusal is not") {
  using fapkit::fuzz::find_target;
  // Refused with ParseError: fine.
  CHECK_NOTHROW(find_target("fdt_csv")->run("region,a1\n"));
  CHECK_NOTHROW(find_target("fap_text")->run("2.1 x 25 3\n"));
  // A promise broken by an accepted input is a finding.
  CHECK_THROWS_AS(fapkit::fuzz::violated("test"), std::logic_error);
  int calls = 0;
  CHECK_FALSE(fapkit::fuzz::accepted([&] {
    ++calls;
    throw fapkit::ParseError({"x"}, "bad");
  }));
  CHECK(calls == 1);
  CHECK_THROWS_AS(fapkit::fuzz::accepted([] { throw std::runtime_error("not a fapkit error"); }), std::runtime_error);
}

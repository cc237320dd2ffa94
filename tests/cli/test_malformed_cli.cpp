// Malformed inputs through every command that reads them: exit 1, one message naming the file,
// line and column, nothing written. Each case starts the command hundreds of times, which under
// AddressSanitizer takes minutes, so these run in the release build only (tests/CMakeLists.txt);
// the fuzzers read the same kinds of input under ASan and UBSan, and the readers' own tests check
// each error's place under ASan.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

#include "landmark_malformed.hpp"
#include "landmark_track.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

struct Malformed {
  std::string name;
  std::string text;
  int line, column;
  std::string says;
};

// The cases of tests/data/malformed/index.tsv (shared with the Python tests), and one made here
// that is too big to keep as a file.
const std::vector<Malformed>& malformed_table() {
  static const std::vector<Malformed> table = [] {
    const fs::path folder = source_dir() / "tests" / "data" / "malformed";
    std::vector<Malformed> cases;
    std::ifstream index(folder / "index.tsv");
    for (std::string row; std::getline(index, row);) {
      if (row.empty() || row.front() == '#') continue;
      std::vector<std::string> field;
      std::istringstream fields(row);
      for (std::string part; std::getline(fields, part, '\t');) field.push_back(part);
      REQUIRE(field.size() == 5);
      std::ifstream file(folder / field[0], std::ios::binary);
      REQUIRE(file);
      const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
      cases.push_back({field[4], text, std::stoi(field[1]), std::stoi(field[2]), field[3]});
    }
    cases.push_back({"100 MB line", std::string(100u << 20, '1'), 1, 1048577, "longer than"});
    return cases;
  }();
  return table;
}

// "file:line:column: ", or "file:line: " for a problem of a whole data line.
std::string place(const std::string& path, const Malformed& m) {
  return m.column > 0 ? fmt::format("{}:{}:{}: ", path, m.line, m.column) : fmt::format("{}:{}: ", path, m.line);
}

}  // namespace

TEST_CASE("malformed input: validate says invalid with line and column") {
  REQUIRE(malformed_table().size() >= 25);
  for (const Malformed& m : malformed_table()) {
    INFO(m.name);
    TempDir in;
    auto path = (in / "bad.fap").string();
    write_text(path, m.text);
    CommandResult v = run_fapkit({"validate", path});
    INFO(v.out);
    CHECK(v.exit_code == 1);
    CHECK(count_lines(v.out) == 1);
    CHECK(contains(v.out, ": invalid: " + place(path, m)));
    CHECK(contains(v.out, m.says));
  }
}

TEST_CASE("malformed input: every command that reads a stream exits 1 with one message and writes nothing") {
  for (const Malformed& m : malformed_table()) {
    INFO(m.name);
    TempDir in, out;
    auto path = (in / "bad.fap").string();
    write_text(path, m.text);
    const std::vector<std::vector<std::string>> commands = {
        {"convert", path, "-o", (out / "out.fap").string()},
        {"convert", path, "-o", (out / "out.fap").string(), "--fps", "50"},
        {"info", path},
        {"fap2fdt", path, "-o", (out / "out.fdt").string()},
        {"fap2fdt", path, "--all", "-o", (out / "out.csv").string()},
        {"roundtrip", path},
        {"render", path, "-o", (out / "out.svg").string()},
        {"player", path, "-o", (out / "out.html").string()},
        {"compare", path, path},
    };
    for (const auto& command : commands) {
      INFO(fmt::format("{}", fmt::join(command, " ")));
      CommandResult r = run_fapkit(command);
      INFO(r.err);
      CHECK(r.exit_code == 1);
      CHECK(contains(r.err, "fapkit: error: " + place(path, m)));
      CHECK(contains(r.err, m.says));
      CHECK(count_occurrences(r.err, "fapkit: error: ") == 1);
      CHECK(std::filesystem::is_empty(out.path()));
      CHECK(std::distance(std::filesystem::directory_iterator(in.path()), std::filesystem::directory_iterator()) == 1);
    }
  }
}

TEST_CASE("malformed landmark files through every command: exit 1, file:line, no output file") {
  TempDir dir;
  for (const MalformedLandmarks& bad : malformed_landmark_files()) {
    const fs::path path = dir / bad.name;
    write_text(path, bad.text);
    const std::vector<std::vector<std::string>> commands = {
        {"landmarks2fdt", path.string(), path.string(), "-o"},
        {"landmarks2fdt", landmark_data_path("default68.pts"), path.string(), "-o"},
        {"track2fap", path.string(), "-o"},
        {"track2fdt", path.string(), "-o"},
        {"track2fdt", path.string(), "--all", "-o"},
    };
    for (std::vector<std::string> args : commands) {
      const fs::path out = dir / "out";
      args.push_back(out.string());
      const CommandResult r = run_fapkit(args);
      INFO(bad.name << ": " << args[0] << " " << args[1] << "\n" << r.err);
      // A pair whose good neutral is a 68-point set: files of other layouts fail on the layout.
      CHECK(r.exit_code == 1);
      if (args[1] == path.string()) CHECK(contains(r.err, bad.name + ":" + std::to_string(bad.line)));
      else CHECK(contains(r.err, bad.name + ":"));
      CHECK(!fs::exists(out));
    }
  }
  // An OpenFace file whose every row failed.
  OpenFaceColumns columns;
  columns.every_block = false;
  OpenFaceRow row;
  row.model = ibug68_model(default_face());
  row.success = 0;
  write_text(dir / "failed.csv", openface_header(columns) + openface_line(row, columns) + openface_line(row, columns));
  const CommandResult r = run_fapkit({"track2fap", (dir / "failed.csv").string(), "-o", (dir / "out").string()});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, "failed.csv: no usable landmark set: all 2 rows were skipped"));
  CHECK(!fs::exists(dir / "out"));
}

// docs/modules.md, the map of the library, names every public header and only headers that exist,
// and its layer order is the one every include of the library keeps.
#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support.hpp"

using namespace fapkit::test;

namespace {

std::string file_text(const fs::path& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The layers in the order of the map's table: the first column of each layer's first row.
std::vector<std::string> documented_layers(const std::string& map) {
  std::vector<std::string> layers;
  const std::regex row("\\n\\| ([a-z]+) \\| `");
  for (auto m = std::sregex_iterator(map.begin(), map.end(), row); m != std::sregex_iterator(); ++m)
    layers.push_back((*m)[1]);
  return layers;
}

struct IncludeEdge {
  std::string file, from, to;
};

// Every include of one layer by another in the library's headers and sources: "fapkit/<layer>/"
// or <fapkit/<layer>/> (public), or "<layer>/" (a source folder's private header).
std::vector<IncludeEdge> include_edges(const std::vector<std::string>& layers) {
  const fs::path lib = source_dir() / "lib";
  const std::regex include("#include [<\"](?:fapkit/)?([a-z_]+)/");
  std::vector<IncludeEdge> edges;
  for (const fs::path& root : {lib / "include" / "fapkit", lib / "src"})
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (entry.path().extension() != ".hpp" && entry.path().extension() != ".cpp") continue;
      const std::string from = fs::relative(entry.path(), root).begin()->string();
      const std::string text = file_text(entry.path());
      for (auto m = std::sregex_iterator(text.begin(), text.end(), include); m != std::sregex_iterator(); ++m)
        if (std::find(layers.begin(), layers.end(), (*m)[1]) != layers.end())
          edges.push_back({fs::relative(entry.path(), lib).generic_string(), from, (*m)[1]});
    }
  return edges;
}

}  // namespace

TEST_CASE("the map's layer order is core, model, faces, streams, ... and every include keeps it") {
  const std::vector<std::string> layers = documented_layers(file_text(source_dir() / "docs" / "modules.md"));
  CHECK(layers == std::vector<std::string>{"core", "model", "faces", "streams", "conversion", "landmarks",
                                           "expressions", "pictures", "tracking"});
  std::set<std::string> folders;
  for (const auto& entry : fs::directory_iterator(source_dir() / "lib" / "include" / "fapkit")) folders.insert(entry.path().filename());
  CHECK(folders == std::set<std::string>(layers.begin(), layers.end()));

  const auto rank = [&](const std::string& layer) { return std::find(layers.begin(), layers.end(), layer) - layers.begin(); };
  const std::vector<IncludeEdge> edges = include_edges(layers);
  CHECK(edges.size() > 200);  // the scan sees the library's includes
  for (const IncludeEdge& edge : edges) {
    CAPTURE(edge.file);
    CAPTURE(edge.to);
    CHECK(rank(edge.to) <= rank(edge.from));
  }
}

TEST_CASE("docs/modules.md lists every public header, and no header that is gone") {
  const std::string map = file_text(source_dir() / "docs" / "modules.md");
  std::set<std::string> named;
  const std::regex header("`([a-z_]+/[a-z0-9_]+\\.hpp)`");
  for (auto m = std::sregex_iterator(map.begin(), map.end(), header); m != std::sregex_iterator(); ++m)
    named.insert((*m)[1]);

  const fs::path include = source_dir() / "lib" / "include" / "fapkit";
  std::set<std::string> headers;
  for (const auto& entry : fs::recursive_directory_iterator(include))
    if (entry.path().extension() == ".hpp") headers.insert(fs::relative(entry.path(), include).generic_string());

  for (const std::string& h : headers) {
    CAPTURE(h);
    CHECK(named.count(h) == 1);
  }
  for (const std::string& n : named) {
    CAPTURE(n);
    CHECK(headers.count(n) == 1);
  }
}

TEST_CASE("every public header has its test file: tests/test_<name>.cpp or the one docs/modules.md names") {
  const std::string map = file_text(source_dir() / "docs" / "modules.md");
  std::map<std::string, std::string> tested_in;
  const std::regex row("\\n\\| `([a-z_]+/[a-z0-9_]+\\.hpp)` \\| `(tests/[a-z0-9_/]+\\.cpp)` \\|");
  for (auto m = std::sregex_iterator(map.begin(), map.end(), row); m != std::sregex_iterator(); ++m)
    tested_in[(*m)[1]] = (*m)[2];
  CHECK(tested_in.size() > 20);  // the scan sees the table

  const fs::path include = source_dir() / "lib" / "include" / "fapkit";
  for (const auto& entry : fs::recursive_directory_iterator(include)) {
    if (entry.path().extension() != ".hpp") continue;
    const std::string header = fs::relative(entry.path(), include).generic_string();
    CAPTURE(header);
    const fs::path own = source_dir() / "tests" / ("test_" + entry.path().stem().string() + ".cpp");
    const auto named = tested_in.find(header);
    if (named == tested_in.end()) {
      CHECK(fs::exists(own));
    } else {
      CHECK_FALSE(fs::exists(own));  // a header with its own test file is not listed
      CHECK(fs::exists(source_dir() / named->second));
    }
  }
}

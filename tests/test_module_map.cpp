// docs/modules.md, the map of the library, names every public header and only headers that exist.
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "support.hpp"

using namespace fapkit::test;

TEST_CASE("docs/modules.md lists every public header, and no header that is gone") {
  std::ifstream in(source_dir() / "docs" / "modules.md");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string map = text.str();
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

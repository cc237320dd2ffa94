// The test suite's own titles: ctest runs each test case by its title (doctest_discover_tests),
// and a title that does not come through whole runs nothing and passes.
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "support.hpp"

using namespace fapkit::test;

TEST_CASE("every test case's title reaches ctest whole: none holds a semicolon") {
  // CMake splits a list at ';': a title "a; b" became the tests "a" and " b", each running the
  // test cases named exactly so, none, and passing. 46 test cases never ran that way.
  const std::regex title(R"re(TEST_CASE\("((?:[^"\\]|\\.)*)"\))re");
  int titles = 0;
  for (const auto& entry : fs::recursive_directory_iterator(source_dir() / "tests")) {
    if (entry.path().extension() != ".cpp") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string source = text.str();
    for (auto m = std::sregex_iterator(source.begin(), source.end(), title); m != std::sregex_iterator(); ++m) {
      ++titles;
      CAPTURE(entry.path().filename().string());
      CHECK_MESSAGE((*m)[1].str().find(';') == std::string::npos, (*m)[1].str());
    }
  }
  CHECK(titles > 400);
}

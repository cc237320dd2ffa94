#include "support.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace fapkit::test {

fs::path corpus_dir() {
  fs::path dir = FAPKIT_CORPUS_DIR;
  std::error_code code;
  return fs::is_directory(dir, code) ? fs::canonical(dir) : fs::path();
}

void skip_test(const std::string& why) {
  std::fprintf(stderr, "skipped: %s\n", why.c_str());
  std::fflush(nullptr);
  std::_Exit(skip_exit_code);
}

std::vector<fs::path> corpus_files(const std::string& extension) {
  FAPKIT_REQUIRE_CORPUS();
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(corpus_dir()))
    if (entry.is_regular_file() && entry.path().extension() == extension) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  REQUIRE_MESSAGE(!files.empty(), "the corpus holds no " << extension << " file");
  return files;
}

TempDir::TempDir() {
  std::random_device device;
  path_ = fs::temp_directory_path() / ("fapkit-test-" + std::to_string(device()));
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

namespace {
std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') quoted += "'\\''";
    else quoted += c;
  }
  return quoted + "'";
}
}  // namespace

pugi::xml_document parse_xml(const std::string& text, const std::string& root) {
  pugi::xml_document document;
  const pugi::xml_parse_result parsed = document.load_string(text.c_str());
  REQUIRE_MESSAGE(parsed, parsed.description() << " at offset " << parsed.offset);
  REQUIRE(std::string(document.document_element().name()) == root);
  return document;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

CommandResult run_fapkit(const std::vector<std::string>& args, const fs::path& input) {
  TempDir scratch;
  std::string command = shell_quote(FAPKIT_BIN);
  // Appended piece by piece: `" " + std::string&&` makes GCC 12 report a false -Wrestrict.
  for (const auto& arg : args) command.append(" ").append(shell_quote(arg));
  command.append(" >").append(shell_quote((scratch / "out").string()));
  command.append(" 2>").append(shell_quote((scratch / "err").string())).append(" <").append(shell_quote(input.string()));
  int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(scratch / "out");
  result.err = read_text(scratch / "err");
  return result;
}

CommandResult run_fapkit_on_terminal(const std::vector<std::string>& args) {
  if (std::system("command -v script >/dev/null 2>&1") != 0) skip_test("the script command (util-linux) is not installed");
  TempDir scratch;
  std::string inner = shell_quote(FAPKIT_BIN);
  for (const auto& arg : args) inner.append(" ").append(shell_quote(arg));
  // -e: script exits with the command's status; -q: no banner; /dev/null: no typescript file.
  // The bar shows from the first frame, so that a fast machine finishing within the default
  // second still draws it.
  std::string command = "FAPKIT_PROGRESS_DELAY=0 script -qec ";
  command.append(shell_quote(inner)).append(" /dev/null >").append(shell_quote((scratch / "out").string()));
  command.append(" 2>&1 </dev/null");
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(scratch / "out");
  return result;
}

const FdtToFapConverter& default_to_fap() {
  static const FdtToFapConverter converter(default_rig());
  return converter;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace fapkit::test

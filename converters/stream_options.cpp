#include "stream_options.hpp"

#include <utility>

#include "command.hpp"
#include "enum_option.hpp"

namespace fapkit::cli {

void StreamInputOptions::add_unmasked_option(CLI::App& command, const std::string& description) {
  add_enum_option(command, "--unmasked", unmasked, description);
}

ReadOptions StreamInputOptions::read_options(WarningSink warnings) const {
  ReadOptions read;
  read.warnings = warnings ? std::move(warnings) : WarningSink(print_warning);
  read.unmasked = unmasked;
  return read;
}

void StreamOutputOptions::add_to(CLI::App& command) {
  add_enum_option(command, "--dialect", dialect, "How to write the stream");
}

WriteOptions StreamOutputOptions::write_options() const {
  WriteOptions write;
  write.dialect = dialect;
  write.warnings = print_warning;
  return write;
}

}  // namespace fapkit::cli

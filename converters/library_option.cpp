#include "library_option.hpp"


namespace fapkit::cli {

void add_library_option(CLI::App& command, std::string& folder) {
  command.add_option("--library", folder, "A folder of .fdt expression tables (default: the built-in library)");
}

}  // namespace fapkit::cli

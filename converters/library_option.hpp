#pragma once
// The option of the commands that use the expression library.
#include <CLI/CLI.hpp>
#include <string>

namespace fapkit::cli {

// --library DIR: a folder of .fdt files to use instead of the built-in expression library.
void add_library_option(CLI::App& command, std::string& folder);

}  // namespace fapkit::cli

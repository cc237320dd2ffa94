#pragma once
// What the fapkit command adds to the library's messages, which say what is wrong in the
// library's terms (the Python module shows them as they are): the commands that take a file of
// another kind, and the option that answers a warning or an error.
#include <exception>
#include <string>
#include <string_view>

#include "fapkit/core/error.hpp"
#include "fapkit/core/file_kind.hpp"

namespace fapkit::cli {

// The fapkit commands that take files of the kind ("fapkit fdt show, fdt compare, ...").
std::string_view commands_taking(const FileKind& kind);
// The error's text with the command line's advice, for "fapkit: error: <text>".
std::string error_text(const std::exception& error);
// The warning as print_warning writes it, with the command line's advice.
std::string warning_text(const Warning& warning);

}  // namespace fapkit::cli

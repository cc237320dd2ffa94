#pragma once
// A command writes what its output's name says: an extension that names another format
// (warp -o out.jpg, render -o x.png) is refused before any work, rather than a file whose
// bytes contradict its name. "-" (standard output) and names without an extension pass.
#include <initializer_list>
#include <string>
#include <string_view>

namespace fapkit::cli {

// Throws InvalidArgument naming the path when its extension (any case) is not one of
// `extensions` (".png"); `what` says what the command writes ("a PNG image").
void check_output_name(const std::string& path, std::initializer_list<std::string_view> extensions, std::string_view what);
// The output of every command that writes a FAP stream: .fap.
void check_fap_output_name(const std::string& path);

}  // namespace fapkit::cli

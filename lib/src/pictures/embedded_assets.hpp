#pragma once
#include <string_view>

namespace fapkit::detail {
// The text of a file of lib/src/pictures/player/ ("player.css", "player.js"), embedded at build
// time; empty when there is no such file.
std::string_view embedded_asset(std::string_view name);
}  // namespace fapkit::detail

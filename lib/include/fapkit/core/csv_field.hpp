#pragma once
// One field of a CSV row as RFC 4180 writes it: as it is, or in double quotes with its own
// quotes doubled when it holds a comma, a quote or a line break (an input's path, a label).
// Every CSV the library and the commands write quotes its text fields through this.
#include <string>
#include <string_view>

namespace fapkit {

std::string csv_field(std::string_view text);

}  // namespace fapkit

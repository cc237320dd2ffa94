#pragma once
// The expression a table is named after when nothing names it: the stem of the file it was made
// from ("joy" for joy.fap, joy.fdt or a folder joy/), nothing for standard input ("-").
#include <string>

namespace fapkit {

std::string expression_from_file(const std::string& path);

}  // namespace fapkit

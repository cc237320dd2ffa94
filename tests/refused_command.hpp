#pragma once
// A refused command: exit 1, its message on stderr, and nothing written.
#include <string>

#include "support.hpp"

namespace fapkit::test {

// Exit 1, the message, `output` not written and no temporary file left beside it.
inline void check_command_refused(const CommandResult& result, const std::string& message, const fs::path& output) {
  CAPTURE(result.err);
  CHECK(result.exit_code == 1);
  CHECK(result.err.find(message) != std::string::npos);
  CHECK_FALSE(fs::exists(output));
  for (const auto& entry : fs::directory_iterator(output.parent_path()))
    CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
}

}  // namespace fapkit::test

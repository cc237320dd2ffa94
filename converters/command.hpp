#pragma once
// Each subcommand lives in its own file and registers itself here at static-init time:
//   static const fapkit::cli::Registration reg{"info", "Describe a FAP stream", setup_info};
// setup() declares the options on its CLI11 subcommand and returns the action to run
// after parsing; the action returns the exit code (0 ok, 1 bad input or failed check).
#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"

namespace fapkit::cli {

using Action = std::function<int()>;
using Setup = Action (*)(CLI::App& command);

struct Command {
  std::string name;
  std::string help;
  Setup setup;
};

std::vector<Command>& commands();

struct Registration {
  Registration(std::string name, std::string help, Setup setup) {
    commands().push_back({std::move(name), std::move(help), setup});
  }
};

// Prints a warning to stderr in the one format the command line uses.
void print_warning(const Warning& warning);

// Options that parse but do not go together, found by a command's action: main prints it as
// every error ("fapkit: error: ...") and exits 2, as for CLI11's own usage errors.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The one prefix of every error the command prints.
inline constexpr const char* error_prefix = "fapkit: error: ";

}  // namespace fapkit::cli

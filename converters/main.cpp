// The fapkit command: parses options, calls the library, prints. Exit codes: 0 ok,
// 1 bad input or failed check, 2 usage.
#include <fmt/core.h>

#include <algorithm>
#include <exception>
#include <map>

#include "advice.hpp"
#include "command.hpp"
#include "fapkit/core/error.hpp"

namespace fapkit::cli {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

void print_warning(const Warning& warning) { fmt::print(stderr, "{}\n", warning_text(warning)); }

}  // namespace fapkit::cli

int main(int argc, char** argv) {
  using namespace fapkit;
  CLI::App app{"fapkit: MPEG-4 facial animation streams and quadratic Facial Deformation Tables"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "fapkit 0.1.0");
  app.failure_message([](const CLI::App* failed, const CLI::Error& error) {
    return cli::error_prefix + CLI::FailureMessage::simple(failed, error);
  });

  auto& registered = cli::commands();
  std::sort(registered.begin(), registered.end(), [](auto& a, auto& b) { return a.name < b.name; });
  std::map<CLI::App*, cli::Action> actions;
  for (const auto& command : registered) {
    CLI::App* sub = app.add_subcommand(command.name, command.help);
    actions[sub] = command.setup(*sub);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }

  try {
    // A command with subcommands of its own (fdt show, fdt mean) dispatches inside its action.
    for (CLI::App* sub : app.get_subcommands()) return actions.at(sub)();
  } catch (const cli::UsageError& error) {
    fmt::print(stderr, "{}{}\n", cli::error_prefix, error.what());
    return 2;
  } catch (const InvalidRequest& error) {
    fmt::print(stderr, "{}{}\n", cli::error_prefix, cli::error_text(error));
    return 2;
  } catch (const std::exception& error) {
    fmt::print(stderr, "{}{}\n", cli::error_prefix, cli::error_text(error));
    return 1;
  }
  return 2;
}

#pragma once
// How a command reads and writes FAP streams.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_writer.hpp"

namespace fapkit::cli {

// How a command reads a FAP stream: every command builds its reader's options here, so that
// warnings always reach stderr the one way. `unmasked` is set by the commands that resolve
// unmasked FAPs (--unmasked, or a fixed policy); unset, frames come as written.
struct StreamInputOptions {
  std::optional<UnmaskedPolicy> unmasked;

  // --unmasked hold|zero, for the commands that let the user choose.
  void add_unmasked_option(CLI::App& command, const std::string& description);
  // The reader's options; its warnings go to stderr, or to `warnings` when given (a command that
  // collects each input's output to print in order).
  ReadOptions read_options(WarningSink warnings = {}) const;
};

// --dialect mpeg4|greta: how a command that makes a FAP stream writes it.
struct StreamOutputOptions {
  FapOutputDialect dialect = FapOutputDialect::mpeg4;

  void add_to(CLI::App& command);
  // The writer's options; its warnings go to stderr.
  WriteOptions write_options() const;
};

}  // namespace fapkit::cli

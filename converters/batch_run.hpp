#pragma once
// Running a subcommand's per-file job over many files in parallel. Each job writes into its
// own buffers; they are printed in input order as files complete (stderr, then stdout), so the
// output is the same whatever the thread count. A failing file prints
// "fapkit: error: <what>" after its buffered stderr and the batch goes on.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "advice.hpp"
#include "fapkit/core/batch.hpp"
#include "fapkit/core/error.hpp"

namespace fapkit::cli {

struct FileOutput {
  std::string out;
  std::string err;

  // Warnings into err, a line each, as print_warning writes them.
  WarningSink warning_sink() {
    return [this](const Warning& warning) { err += warning_text(warning) + "\n"; };
  }
};

// item: the index into the files; worker: as for run_batch (one per thread).
using FileJob = std::function<void(std::size_t item, FileOutput& output, unsigned worker)>;

// -j, --jobs N: the threads a command works on (0: one per core), the one meaning of -j in
// every command: several files at once, or the frames of --all.
CLI::Option* add_jobs_option(CLI::App& command, unsigned& jobs);

// separator: printed on stdout between the stdout texts of successive files.
std::vector<BatchResult> run_files(const std::vector<std::string>& files, const FileJob& job, unsigned jobs,
                                   const std::string& separator = "");

std::size_t count_failed(const std::vector<BatchResult>& results);

}  // namespace fapkit::cli

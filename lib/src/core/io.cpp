#include "fapkit/core/io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <sstream>

#include "fapkit/core/error.hpp"

namespace fapkit {
namespace fs = std::filesystem;

namespace {
std::string temporary_name_for(const std::string& path) {
  std::random_device device;
  fs::path target(path);
  // Appended piece by piece: `"." + std::string&&` makes GCC 12 report a false -Wrestrict.
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp";
  name += std::to_string(device() % 1000000);
  return (target.parent_path() / name).string();
}
}  // namespace

std::string read_file(const std::string& path) {
  if (path == "-") {
    return std::string(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  }
  std::error_code code;
  if (fs::is_directory(path, code)) throw IoError({path}, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError({path}, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw IoError({path}, "read failed");
  return std::move(content).str();
}

// release_written works in steps of this many bytes: each step is sent to the disk once it is
// complete, and the steps before the last one sent leave the cache (on the disk by then, unless
// it lags).
constexpr std::streamoff release_step = 8 << 20;

struct AtomicOutput::State {
  std::string temporary;
  std::ofstream file;
  bool to_stdout = false;
  bool committed = false;
  // release_written: the temporary opened again (the stream does not give its own), the start
  // of the bytes not yet sent to the disk, and the start of the step sent last.
  int release_descriptor = -1;
  std::streamoff unsent = 0, sent_last = 0;
  ~State() {
    if (release_descriptor >= 0) ::close(release_descriptor);
  }
};

AtomicOutput::AtomicOutput(std::string path) : path_(std::move(path)), state_(std::make_unique<State>()) {
  if (path_ == "-") {
    state_->to_stdout = true;
    return;
  }
  // A device or a pipe (/dev/null, a FIFO) is written as it is: a temporary file renamed
  // onto it would replace the device with a plain file.
  std::error_code code;
  const fs::file_status status = fs::status(path_, code);
  if (!code && fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status)) {
    state_->file.open(path_, std::ios::binary);
    if (!state_->file) throw IoError({path_}, std::string("cannot open: ") + std::strerror(errno));
    state_->committed = true;  // nothing to rename, nothing to remove
    return;
  }
  state_->temporary = temporary_name_for(path_);
  state_->file.open(state_->temporary, std::ios::binary | std::ios::trunc);
  if (!state_->file) throw IoError({path_}, std::string("cannot create: ") + std::strerror(errno));
}

AtomicOutput::~AtomicOutput() {
  if (!state_->to_stdout && !state_->committed) {
    state_->file.close();
    std::error_code ignored;
    fs::remove(state_->temporary, ignored);
  }
}

const std::string& AtomicOutput::temporary_path() const { return state_->temporary; }

std::ostream& AtomicOutput::stream() { return state_->to_stdout ? std::cout : state_->file; }

void AtomicOutput::release_written() {
  State& state = *state_;
  if (state.temporary.empty() || state.committed) return;  // standard output, a device or a pipe
  if (!state.file.flush()) return;  // the failure is the stream's to report
  const std::streamoff written = state.file.tellp();
  if (written < state.unsent + release_step) return;
  if (state.release_descriptor < 0) {
    state.release_descriptor = ::open(state.temporary.c_str(), O_WRONLY | O_CLOEXEC);
    if (state.release_descriptor < 0) return;  // then the pages stay cached, as without this
  }
  // Both calls are advice: a failure changes what stays cached, never what is written.
  ::sync_file_range(state.release_descriptor, state.unsent, written - state.unsent, SYNC_FILE_RANGE_WRITE);
  if (state.sent_last > 0)  // a length of 0 would name the whole file
    ::posix_fadvise(state.release_descriptor, 0, state.sent_last, POSIX_FADV_DONTNEED);
  state.sent_last = state.unsent;
  state.unsent = written;
}

void AtomicOutput::commit() {
  if (state_->to_stdout) {
    std::cout.flush();
    state_->committed = true;
    return;
  }
  state_->file.flush();
  state_->file.close();
  if (!state_->file) throw IoError({path_}, "write failed");
  if (state_->temporary.empty()) return;  // written in place (a device or a pipe)
  std::error_code code;
  fs::rename(state_->temporary, path_, code);
  if (code) throw IoError({path_}, "cannot replace: " + code.message());
  state_->committed = true;
}

void write_file_atomic(const std::string& path, std::string_view content) {
  AtomicOutput out(path);
  out.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  out.commit();
}

}  // namespace fapkit

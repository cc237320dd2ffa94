#pragma once
// Whole-or-nothing output files and plain file reading. "-" names standard input/output.
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>

namespace fapkit {

// Reads a whole file ("-" = standard input). Throws IoError.
std::string read_file(const std::string& path);

// Writes content to path through a temporary file in the same folder and a rename, so that
// path holds either its old content or all of the new one. "-" writes to standard output.
void write_file_atomic(const std::string& path, std::string_view content);

// A stream onto a temporary file that becomes `path` on commit(); destroyed without
// commit() (an exception on the way), it removes the temporary and leaves path untouched.
// A path that is a device or a pipe (/dev/null, a FIFO) is written directly instead.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::string path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  std::ostream& stream();
  // For outputs of gigabytes that nothing reads back at once (fap2fdt --all): called after each
  // large write, it has the kernel send what went in so far to the disk and drop from the page
  // cache what is already there, so that the pages freed are the next ones written. Filling the
  // cache with fresh pages cost the kernel more than all of fap2fdt --all's parsing
  // (docs/benchmarks.md). Where the disk lags, its pages stay cached as before: nothing here
  // waits for the disk to finish. Nothing for standard output, a device or a pipe.
  void release_written();
  void commit();
  const std::string& path() const { return path_; }
  // The file being written (empty for standard output, a device or a pipe), to read back
  // what went in so far.
  const std::string& temporary_path() const;

 private:
  struct State;
  std::string path_;
  std::unique_ptr<State> state_;
};

}  // namespace fapkit

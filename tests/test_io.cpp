// Whole-or-nothing output (fapkit/core/io.hpp).
#include <sys/stat.h>

#include <fstream>
#include <sstream>
#include <thread>

#include "fapkit/core/io.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {
std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// What a reader of the named pipe `fifo` receives while `write` writes into it.
template <class Write>
std::string received_through(const fs::path& fifo, Write write) {
  std::string received;
  std::thread reader([&] {
    std::ifstream in(fifo);
    std::ostringstream text;
    text << in.rdbuf();
    received = text.str();
  });
  write();
  reader.join();
  return received;
}
}  // namespace

TEST_CASE("a file is written whole through a temporary, abandoned, nothing is left") {
  TempDir dir;
  write_file_atomic((dir / "a.txt").string(), "hello\n");
  CHECK(read_text(dir / "a.txt") == "hello\n");
  CHECK(entries(dir.path()) == 1);
  {
    AtomicOutput out((dir / "a.txt").string());
    out.stream() << "half";
  }
  CHECK(read_text(dir / "a.txt") == "hello\n");
  CHECK(entries(dir.path()) == 1);
}

// Found measuring `convert -o /dev/null` as root: the temporary was renamed onto /dev/null,
// which became a plain file. A device or a pipe is written in place.
TEST_CASE("a pipe (like /dev/null) is written in place, not replaced by a file") {
  TempDir dir;
  const fs::path fifo = dir / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(received_through(fifo, [&] { write_file_atomic(fifo.string(), "through the pipe\n"); }) == "through the pipe\n");
  CHECK(fs::is_fifo(fifo));
  CHECK(entries(dir.path()) == 1);
}

TEST_CASE("releasing what was written from the page cache keeps every byte, and the header rewritten last") {
  TempDir dir;
  const fs::path path = dir / "large.bin";
  // Past several of release_written's 8 MiB steps, in writes of uneven sizes.
  std::string expected = "header..";
  {
    AtomicOutput out(path.string());
    out.stream() << expected;
    out.release_written();
    for (int part = 0; part < 30; ++part) {
      const std::string piece(std::size_t(1 << 20) + std::size_t(part) * 4099, char('a' + part % 26));
      out.stream().write(piece.data(), static_cast<std::streamsize>(piece.size()));
      out.release_written();
      expected += piece;
    }
    out.stream().seekp(0);
    out.stream() << "HEADER!!";
    out.commit();
  }
  expected.replace(0, 8, "HEADER!!");
  CHECK(read_file(path.string()) == expected);
  CHECK(entries(dir.path()) == 1);
}

TEST_CASE("releasing what was written does nothing to standard output or a pipe") {
  TempDir dir;
  const fs::path fifo = dir / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(received_through(fifo, [&] {
          AtomicOutput out(fifo.string());
          out.stream() << "through the pipe\n";
          out.release_written();
          out.commit();
        }) == "through the pipe\n");
}

// Memory a reader asks for must follow the input, not what a header claims. This executable
// replaces the global operator new to see the largest single request.
#include <cstdlib>
#include <new>

#include "fapkit/streams/fap_reader.hpp"
#include "support.hpp"

namespace {
std::size_t largest_request = 0;
}

void* operator new(std::size_t size) {
  if (size > largest_request) largest_request = size;
  if (void* memory = std::malloc(size ? size : 1)) return memory;
  throw std::bad_alloc();
}
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }

TEST_CASE("a header claiming millions of frames does not reserve them (fuzz finding)") {
  largest_request = 0;
  // 17 bytes that once made read_fap_text reserve 2.6 GB before failing on the missing frames.
  CHECK_THROWS_AS(fapkit::read_fap_text("2.1 x 25 4194304\n", "claim.fap"), fapkit::ParseError);
  CHECK(largest_request < (1u << 20));
}

TEST_CASE("an honest header still reserves what it declares") {
  std::string text = "2.1 x 25 3\n";
  for (int frame = 0; frame < 3; ++frame) {
    text += "0 0 1";
    for (int fap = 4; fap <= 68; ++fap) text += " 0";
    text.append("\n").append(std::to_string(frame)).append(" 100\n");
  }
  fapkit::FapStream stream = fapkit::read_fap_text(text, "honest.fap");
  CHECK(stream.frames.size() == 3);
  CHECK(stream.frames.capacity() <= 6);  // reserved for 3, then one slot more for the end
  CHECK(largest_request < (1u << 20));
}

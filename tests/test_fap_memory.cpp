// Memory a reader asks for must follow the input, not what a header claims. This executable
// replaces the global operator new to see the largest single request.
#include <cstddef>
#include <cstdlib>
#include <new>

#include "fapkit/streams/fap_frame_store.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "support.hpp"

namespace {
std::size_t largest_request = 0;
long long live_bytes = 0;  // requested and not yet freed
// Each block starts with its size, so that every delete can count what it frees.
constexpr std::size_t size_room = alignof(std::max_align_t);
}

void* operator new(std::size_t size) {
  if (size > largest_request) largest_request = size;
  if (auto* memory = static_cast<char*>(std::malloc(size + size_room))) {
    *reinterpret_cast<std::size_t*>(memory) = size;
    live_bytes += static_cast<long long>(size);
    return memory + size_room;
  }
  throw std::bad_alloc();
}
void operator delete(void* memory) noexcept {
  if (!memory) return;
  char* block = static_cast<char*>(memory) - size_room;
  live_bytes -= static_cast<long long>(*reinterpret_cast<std::size_t*>(block));
  std::free(block);
}
void operator delete(void* memory, std::size_t) noexcept { operator delete(memory); }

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

// Where a whole stream must be in memory (resampling standard input): a frame masking FAPs
// 3-68 takes under 300 bytes in the compact store (a FapFrame in a FapStream: over 600).
TEST_CASE("a fully masked frame takes under 300 bytes in the compact store") {
  constexpr int frames = 20000;
  fapkit::test::TempDir dir;
  std::string text = "2.1 full 25 " + std::to_string(frames) + "\n";
  for (int frame = 0; frame < frames; ++frame) {
    text += "0 0";
    for (int fap = 3; fap <= 68; ++fap) text += " 1";
    text.append("\n").append(std::to_string(frame));
    for (int fap = 3; fap <= 68; ++fap) text.append(" ").append(std::to_string((frame * 7 + fap * 13) % 801 - 400));
    text += "\n";
  }
  fapkit::test::write_text(dir / "full.fap", text);
  text.clear();
  text.shrink_to_fit();

  const long long before = live_bytes;
  fapkit::StoredFapStream stored = fapkit::read_fap_store((dir / "full.fap").string());
  const double per_frame = static_cast<double>(live_bytes - before) / frames;
  MESSAGE("compact store: " << per_frame << " bytes per frame (FAPs 3-68), " << stored.frames.bytes() / frames
                            << " in its vectors; a FapFrame is " << sizeof(fapkit::FapFrame));
  CHECK(per_frame < 300);
  CHECK(stored.frames.size() == frames);
  fapkit::FapFrame last = stored.frames[frames - 1];
  CHECK(last.number == frames - 1);
  CHECK(last.mask.count() == 66);
  CHECK(last.value(68) == ((frames - 1) * 7 + 68 * 13) % 801 - 400);
}

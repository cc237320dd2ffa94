#include <algorithm>
#include <array>
#include <bitset>
#include <cmath>
#include <unordered_map>

#include "fap_text.hpp"
#include "fapkit/streams/fap_compare.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "support.hpp"

using namespace fapkit;
using fapkit::test::mask_line;

TEST_CASE("compare: per-FAP RMS and max over common frames, worst frames first") {
  FapStream a = read_fap_text(mask_line({3, 4}) + "\n0 10 0\n" + mask_line({3, 4}) + "\n1 10 0\n" + mask_line({3}) +
                                  "\n2 10\n",
                              "a");
  FapStream b = read_fap_text(mask_line({3, 4}) + "\n1 13 0\n" + mask_line({3, 4}) + "\n2 10 4\n" + mask_line({3}) +
                                  "\n3 0\n",
                              "b");
  FapComparison c = compare_fap_streams(a, b);
  CHECK(c.common_frames == 2);
  REQUIRE(c.faps.size() == 2);
  CHECK(c.faps[0].fap == 3);
  CHECK(c.faps[0].max == 3);
  CHECK(c.faps[0].worst_frame == 1);
  CHECK(c.faps[0].rms == doctest::Approx(std::sqrt(9.0 / 2)));
  CHECK(c.faps[1].max == 4);  // a holds 0 for FAP 4 in frame 2
  CHECK(c.max_difference == 4);
  REQUIRE(c.worst_frames.size() == 2);
  CHECK(c.worst_frames[0].number == 2);
  CHECK(c.worst_frames[0].fap == 4);
  CHECK_FALSE(c.within(3.5));
  CHECK(c.within(4));
  CHECK(compare_fap_streams(a, a).within(0));
}

namespace {

// compare_fap_streams as it was before it read the streams in step (whole streams in
// memory, frames matched through a hash of B's numbers, worst frames by partial_sort): the
// reference the streaming comparison must agree with.
FapComparison reference_comparison(const FapStream& a, const FapStream& b) {
  FapComparison result;
  result.frames_a = static_cast<long long>(a.frames.size());
  result.frames_b = static_cast<long long>(b.frames.size());
  std::unordered_map<long long, std::size_t> index_b;
  for (std::size_t i = 0; i < b.frames.size(); ++i) index_b.emplace(b.frames[i].number, i);
  FapStream held_a = a, held_b = b;
  resolve_unmasked(held_a);
  resolve_unmasked(held_b);
  std::array<double, fap_count + 1> squares{};
  std::array<FapDifference, fap_count + 1> per_fap{};
  std::bitset<fap_count + 1> set_in_either;
  std::vector<FrameDifference> frames;
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    auto match = index_b.find(a.frames[i].number);
    if (match == index_b.end()) continue;
    const FapFrame& fa = held_a.frames[i];
    const FapFrame& fb = held_b.frames[match->second];
    ++result.common_frames;
    set_in_either |= a.frames[i].mask | b.frames[match->second].mask;
    if (fa.viseme != fb.viseme || fa.expression != fb.expression) ++result.record_mismatches;
    FrameDifference worst{fa.number, 0, 0};
    for (int fap = 1; fap <= fap_count; ++fap) {
      auto n = static_cast<std::size_t>(fap);
      double d = std::abs(fa.values[n] - fb.values[n]);
      squares[n] += d * d;
      if (d > per_fap[n].max) per_fap[n].max = d, per_fap[n].worst_frame = fa.number;
      if (d > worst.difference) worst.difference = d, worst.fap = fap;
    }
    if (worst.difference > 0) frames.push_back(worst);
  }
  for (int fap = 1; fap <= fap_count; ++fap) {
    auto n = static_cast<std::size_t>(fap);
    if (!set_in_either.test(n)) continue;
    FapDifference d = per_fap[n];
    d.fap = fap;
    d.rms = result.common_frames ? std::sqrt(squares[n] / static_cast<double>(result.common_frames)) : 0;
    result.max_difference = std::max(result.max_difference, d.max);
    result.faps.push_back(d);
  }
  std::size_t keep = std::min(worst_frame_count, frames.size());
  std::partial_sort(frames.begin(), frames.begin() + static_cast<long>(keep), frames.end(),
                    [](const FrameDifference& x, const FrameDifference& y) { return x.difference > y.difference; });
  frames.resize(keep);
  result.worst_frames = std::move(frames);
  return result;
}

// Everything equal; worst frames equal up to the order of equal differences (partial_sort
// left ties in no particular order; the streaming comparison puts the earlier frame first).
bool same_comparison(const FapComparison& x, const FapComparison& y, bool& tie_reordered) {
  bool same = x.frames_a == y.frames_a && x.frames_b == y.frames_b && x.common_frames == y.common_frames &&
              x.record_mismatches == y.record_mismatches && x.max_difference == y.max_difference &&
              x.faps.size() == y.faps.size() && x.worst_frames.size() == y.worst_frames.size();
  for (std::size_t i = 0; same && i < x.faps.size(); ++i)
    same = x.faps[i].fap == y.faps[i].fap && x.faps[i].rms == y.faps[i].rms && x.faps[i].max == y.faps[i].max &&
           x.faps[i].worst_frame == y.faps[i].worst_frame;
  for (std::size_t i = 0; same && i < x.worst_frames.size(); ++i) {
    const FrameDifference &p = x.worst_frames[i], &q = y.worst_frames[i];
    same = p.difference == q.difference;
    if (p.number != q.number || p.fap != q.fap) tie_reordered = true;
  }
  return same;
}

}  // namespace

TEST_CASE("compare reads two files in step: the same results as the whole-stream comparison on the corpus") {
  FAPKIT_REQUIRE_CORPUS();
  const auto files = fapkit::test::corpus_files(".fap");
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto& a : files) {
    pairs.emplace_back(a.string(), a.string());
    if (a.string().find("xface") == std::string::npos && a.string().find("semaine") == std::string::npos) continue;
    for (const auto& b : files)
      if (b != a && b.parent_path() == a.parent_path()) pairs.emplace_back(a.string(), b.string());
  }
  REQUIRE(pairs.size() > files.size() + 50);
  std::size_t compared_frames = 0, reordered = 0;
  for (const auto& pair : pairs) {  // not a structured binding: INFO captures it, which clang 14 refuses
    const std::string &a = pair.first, &b = pair.second;
    INFO(a << " vs " << b);
    const FapComparison old = reference_comparison(read_fap_file(a), read_fap_file(b));
    const FapComparison streamed = compare_fap_files(a, b);
    bool tie_reordered = false;
    CHECK(same_comparison(old, streamed, tie_reordered));
    CHECK(same_comparison(old, compare_fap_streams(read_fap_file(a), read_fap_file(b)), tie_reordered));
    compared_frames += static_cast<std::size_t>(streamed.common_frames);
    reordered += tie_reordered;
  }
  MESSAGE(pairs.size() << " pairs, " << compared_frames << " common frames; worst frames of equal difference "
                       << "ordered differently in " << reordered << " pairs");
  CHECK(compared_frames > 5000);
}

TEST_CASE("compare in step: frames only one stream has, millisecond numbers, different lengths") {
  fapkit::test::TempDir dir;
  fapkit::test::write_text(dir / "a.fap", "2.1 a 25 3\n" + mask_line({3}) + "\n0 1\n" + mask_line({3}) + "\n2 5\n" +
                                               mask_line({3}) + "\n7 9\n");
  fapkit::test::write_text(dir / "b.fap", "2.1 b 25 4\n" + mask_line({3}) + "\n1 1\n" + mask_line({3}) + "\n2 7\n" +
                                               mask_line({3}) + "\n5 1\n" + mask_line({3}) + "\n7 9\n");
  FapComparison c = compare_fap_files((dir / "a.fap").string(), (dir / "b.fap").string());
  CHECK(c.frames_a == 3);
  CHECK(c.frames_b == 4);
  CHECK(c.common_frames == 2);
  REQUIRE(c.worst_frames.size() == 1);
  CHECK(c.worst_frames[0].number == 2);
  CHECK(c.worst_frames[0].difference == 2);
  CHECK(c.faps.at(0).rms == doctest::Approx(std::sqrt(4.0 / 2)));
}

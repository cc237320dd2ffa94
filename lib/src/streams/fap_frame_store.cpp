#include "fapkit/streams/fap_frame_store.hpp"

#include <algorithm>
#include <cmath>

namespace fapkit {
namespace {

constexpr std::uint64_t doubles_flag = 1;

bool fits_int32(double value) {
  return value >= -2147483648.0 && value <= 2147483647.0 && std::trunc(value) == value &&
         !(value == 0 && std::signbit(value));
}

template <class Record>
const Record* record_at(const std::vector<std::pair<std::size_t, Record>>& records, std::size_t i) {
  auto found = std::lower_bound(records.begin(), records.end(), i,
                                [](const std::pair<std::size_t, Record>& r, std::size_t index) { return r.first < index; });
  return found != records.end() && found->first == i ? &found->second : nullptr;
}

}  // namespace

void FapFrameStore::push_back(const FapFrame& frame) {
  const std::size_t index = numbers_.size();
  std::uint64_t low = 0, high = 0;
  bool integers = true;
  for (int fap = 1; fap <= fap_count; ++fap) {
    if (!frame.has(fap)) continue;
    (fap < 64 ? low : high) |= std::uint64_t{1} << (fap % 64);
    integers = integers && fits_int32(frame.value(fap));
  }
  if (!integers) low |= doubles_flag;
  numbers_.push_back(frame.number);
  masks_.push_back(low);
  masks_.push_back(high);
  offsets_.push_back(integers ? ints_.size() : reals_.size());
  for (int fap = 1; fap <= fap_count; ++fap) {
    if (!frame.has(fap)) continue;
    if (integers) ints_.push_back(static_cast<std::int32_t>(frame.value(fap)));
    else reals_.push_back(frame.value(fap));
  }
  if (frame.viseme) visemes_.emplace_back(index, *frame.viseme);
  if (frame.expression) expressions_.emplace_back(index, *frame.expression);
}

void FapFrameStore::get(std::size_t i, FapFrame& frame) const {
  frame.number = numbers_[i];
  frame.mask.reset();
  frame.values.fill(0);
  const std::uint64_t low = masks_[2 * i], high = masks_[2 * i + 1];
  const bool doubles = (low & doubles_flag) != 0;
  std::uint64_t at = offsets_[i];
  for (int fap = 1; fap <= fap_count; ++fap) {
    if (!((fap < 64 ? low : high) >> (fap % 64) & 1)) continue;
    frame.set(fap, doubles ? reals_[at] : static_cast<double>(ints_[at]));
    ++at;
  }
  const Viseme* viseme = record_at(visemes_, i);
  const Expression* expression = record_at(expressions_, i);
  frame.viseme = viseme ? std::optional<Viseme>(*viseme) : std::nullopt;
  frame.expression = expression ? std::optional<Expression>(*expression) : std::nullopt;
}

void FapFrameStore::shrink_to_fit() {
  numbers_.shrink_to_fit();
  masks_.shrink_to_fit();
  offsets_.shrink_to_fit();
  ints_.shrink_to_fit();
  reals_.shrink_to_fit();
  visemes_.shrink_to_fit();
  expressions_.shrink_to_fit();
}

std::size_t FapFrameStore::bytes() const {
  return numbers_.capacity() * sizeof(long long) + masks_.capacity() * sizeof(std::uint64_t) +
         offsets_.capacity() * sizeof(std::uint64_t) + ints_.capacity() * sizeof(std::int32_t) +
         reals_.capacity() * sizeof(double) + visemes_.capacity() * sizeof(visemes_[0]) +
         expressions_.capacity() * sizeof(expressions_[0]);
}

StoredFapStream read_fap_store(const std::string& path, const ReadOptions& options) {
  FapReader reader(path, options);
  StoredFapStream stored;
  stored.header = reader.header();
  FapFrame frame;
  while (reader.next(frame)) stored.frames.push_back(frame);
  stored.frames.shrink_to_fit();
  stored.dialect = reader.dialect();
  return stored;
}

}  // namespace fapkit

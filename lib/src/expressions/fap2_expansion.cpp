#include "fapkit/expressions/fap2_expansion.hpp"

#include <fmt/format.h>

#include <cmath>

namespace fapkit {

namespace {

constexpr int max_select = 6, max_intensity = 63;

bool in(int value, int low, int high) { return value >= low && value <= high; }

Expression read_record(const FapFrame& frame, const SourceLocation& where) {
  if (frame.expression) {
    const Expression& e = *frame.expression;
    if (!in(e.select1, 0, max_select) || !in(e.select2, 0, max_select) || !in(e.intensity1, 0, max_intensity) ||
        !in(e.intensity2, 0, max_intensity) || !in(e.init_face, 0, 1) || !in(e.def, 0, 1))
      throw ParseError(where, fmt::format("frame {}: FAP 2 record {} {} {} {} {} {} is out of range (expected select "
                                          "0..{}, intensity 0..{}, init_face and def 0 or 1)",
                                          frame.number, e.select1, e.intensity1, e.select2, e.intensity2, e.init_face,
                                          e.def, max_select, max_intensity));
    return e;
  }
  const double value = frame.value(2);
  if (value != std::floor(value) || !in(static_cast<int>(value), 0, max_select))
    throw ParseError(where, fmt::format("frame {}: FAP 2 as one value {} is no expression 0..{}", frame.number, value,
                                        max_select));
  return {.select1 = static_cast<int>(value), .intensity1 = max_intensity};
}

}  // namespace

Fap2Expander::Fap2Expander(const ExpressionLibrary& library, const FdtToFapConverter& converter,
                           ExpressionCombine combine)
    : library_origin_(library.origin()),
      library_names_(library.names()),
      combine_(combine),
      zero_(converter.convert(Fdt{})) {
  for (std::size_t select = 1; select < mpeg4_expressions.size(); ++select)
    if (const Fdt* table = library.find(mpeg4_expressions[select])) apex_[select] = converter.convert(*table);
}

const FapFrame& Fap2Expander::apex(int select, const SourceLocation& where) const {
  const auto& faps = apex_[std::size_t(select)];
  if (!faps)
    throw InvalidArgument(where, fmt::format("FAP 2 selects expression {} ({}), which {} has no table for (it has {})", select,
                                             mpeg4_expressions[std::size_t(select)], library_origin_, library_names_));
  return *faps;
}

FapFrame Fap2Expander::expand(const FapFrame& frame, const SourceLocation& where) const {
  if (!carries_fap2(frame)) return frame;
  const Expression record = read_record(frame, where);
  std::vector<WeightedFaps> parts;
  for (auto [select, intensity] : {std::pair{record.select1, record.intensity1}, {record.select2, record.intensity2}})
    if (select != 0) parts.push_back({double(intensity) / max_intensity, &apex(select, where)});
  FapFrame expression = weighted_faps(parts, zero_);

  // What the expression sets, combined with the frame's own values; rounded, it replaces them.
  FapFrame combined;
  for (int fap = 3; fap <= fap_count; ++fap) {
    if (!expression.has(fap) || (frame.has(fap) && combine_ == ExpressionCombine::frame)) continue;
    const bool adds = frame.has(fap) && combine_ == ExpressionCombine::add;
    combined.set(fap, expression.value(fap) + (adds ? frame.value(fap) : 0.0));
  }
  round_for_stream(combined);
  FapFrame result = frame;
  result.clear(2);
  result.expression.reset();
  for (int fap = 3; fap <= fap_count; ++fap)
    if (combined.has(fap)) result.set(fap, combined.value(fap));
  return result;
}

}  // namespace fapkit

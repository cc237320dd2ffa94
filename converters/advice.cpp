#include "advice.hpp"

#include <fmt/format.h>

#include <array>

#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/tracking/face_detector.hpp"

namespace fapkit::cli {
namespace {

struct FamilyCommands {
  FileFamily family;
  std::string_view commands;
};
constexpr std::array<FamilyCommands, 8> family_commands = {{
    {FileFamily::stream, "fapkit info, validate, convert, compare, fap2fdt, roundtrip, render, player"},
    {FileFamily::fdt, "fapkit fdt show, fdt compare, fdt mean, fdt2fap, render"},
    {FileFamily::fdt_frames, "a program that reads CSV (fapkit fap2fdt --all writes it)"},
    {FileFamily::face, "fapkit face info, render, and --face of every command"},
    {FileFamily::landmarks, "fapkit landmarks2fdt, track2fap, track2fdt, render"},
    {FileFamily::image, "fapkit landmarks, warp, and every command that takes landmarks"},
    {FileFamily::video, "fapkit track, and every command that takes a landmark track"},
    {FileFamily::script, "fapkit animate"},
}};

// Kinds that their family's commands do not take.
struct KindCommands {
  std::string_view kind;
  std::string_view commands;
};
constexpr std::array<KindCommands, 1> kind_commands = {{{"face_xface", "no fapkit command"}}};

struct WarningAdvice {
  std::string_view code;
  std::string_view advice;
};
constexpr std::array<WarningAdvice, 2> warning_advice = {{
    {"W-MEDIAPIPE-ASPECT", "--image-size WxH gives the image's size"},
    {"W-AU-RATE", "--fps sets the rate"},
}};

}  // namespace

std::string_view commands_taking(const FileKind& kind) {
  for (const KindCommands& entry : kind_commands)
    if (entry.kind == kind.name) return entry.commands;
  for (const FamilyCommands& entry : family_commands)
    if (entry.family == kind.family) return entry.commands;
  return "no fapkit command";
}

std::string error_text(const std::exception& error) {
  if (const auto* wrong = dynamic_cast<const WrongFileKind*>(&error))
    return fmt::format("{}; it is read by {}", error.what(), commands_taking(wrong->kind()));
  if (dynamic_cast<const UnknownLayout*>(&error)) return fmt::format("{}: give --layout FILE", error.what());
  if (dynamic_cast<const MissingShapeModel*>(&error))
    return fmt::format("{}; or give another with --shape-model FILE", error.what());
  return error.what();
}

std::string warning_text(const Warning& warning) {
  for (const WarningAdvice& entry : warning_advice)
    if (entry.code == warning.code) return fmt::format("{} ({})", to_string(warning), entry.advice);
  return to_string(warning);
}

}  // namespace fapkit::cli

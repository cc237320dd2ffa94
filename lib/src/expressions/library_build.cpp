#include "fapkit/expressions/library_build.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/expressions/greta_lexicon.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/model/fold.hpp"
#include "fapkit/streams/fap_reader.hpp"

namespace fapkit {

namespace {

namespace fs = std::filesystem;

enum class SourceKind { xface_stream, greta_lexicon, table_i };

struct Origin {
  std::string_view kind, origin, licence;
};

// What each kind of source is and under which terms its owners publish it (the corpus README).
Origin origin_of(SourceKind kind) {
  switch (kind) {
    case SourceKind::xface_stream:
      return {"fap-stream", "Xface 1.0 emotion streams (FBK-irst), repository bestdpf/xface-new",
              "zlib-style notice, sources MPL 1.1"};
    case SourceKind::greta_lexicon:
      return {"lexicon", "Greta's expression and AU lexicons (facelibrary.xml, aulibrary.xml), repository isir/greta",
              "GPL-3"};
    case SourceKind::table_i:
      return {"table",
              "Obaid, Mukundan, Billinghurst, Sagar: Facial Expression Representation Using A Quadratic "
              "Deformation Model, CGIV 2009, Table I (mean smile of 12 subjects)",
              "published measurements, cited; shipped by fapkit as samples/smile.fdt"};
  }
  return {};
}

struct SourceEntry {
  SourceKind kind;
  std::string_view id;          // path below the corpus (Greta: facelibrary.xml#instance)
  std::string_view label;       // what the source calls it
  std::string_view expression;  // the library expression; empty: left out
  std::string_view reason;
};

constexpr std::string_view greta_lexicons = "greta/extra/bin/BehaviorRealizer/BehaviorLexicon/";

// The label mapping. Each lexicon gives one entry per label: the entry named as the label;
// its variants (small_joy, joyStrong, *_signal_N) are the same author's intensity steps or
// parts of the same display, not further examples of it.
const std::vector<SourceEntry>& source_list() {
  static const std::vector<SourceEntry> list{
      {SourceKind::table_i, "samples/smile.fdt", "smile", "joy", "the paper's smile is its happy expression"},
      {SourceKind::xface_stream, "xface/Faps/joy.fap", "joy", "joy", "same name"},
      {SourceKind::greta_lexicon, "facelibrary.xml#joy", "joy", "joy", "same name"},
      {SourceKind::greta_lexicon, "facelibrary.xml#sadness", "sadness", "sadness", "same name"},
      {SourceKind::xface_stream, "xface/Faps/anger.fap", "anger", "anger", "same name"},
      {SourceKind::greta_lexicon, "facelibrary.xml#anger", "anger", "anger", "same name"},
      {SourceKind::xface_stream, "xface/Faps/fear.fap", "fear", "fear", "same name"},
      {SourceKind::greta_lexicon, "facelibrary.xml#fear", "fear", "fear", "same name"},
      {SourceKind::xface_stream, "xface/Faps/disgust.fap", "disgust", "disgust", "same name"},
      {SourceKind::greta_lexicon, "facelibrary.xml#disgust", "disgust", "disgust", "same name"},
      {SourceKind::greta_lexicon, "facelibrary.xml#surprise", "surprise", "surprise", "same name"},
      {SourceKind::xface_stream, "xface/Faps/happy-for.fap", "happy-for", "",
       "left out: an OCC emotion (joy about another's fortune) shown with joy's display (the same FAPs as "
       "Xface's joy); a second copy of its author's joy would let joy recognise itself in leave-one-out"},
      {SourceKind::greta_lexicon, "facelibrary.xml#happy-for", "happy-for", "",
       "left out: joy's action units AU6 + AU12 at lower intensity, a scaled copy of Greta's joy"},
      {SourceKind::xface_stream, "xface/Faps/hate.fap", "hate", "",
       "left out: an attitude, not a basic emotion; brows down and nose wrinkled, between anger and disgust"},
      {SourceKind::greta_lexicon, "facelibrary.xml#hate", "hate", "",
       "left out: AU4 + AU5 + AU7 (anger's brows and lids) with AU15 (sadness's lip corners)"},
      {SourceKind::xface_stream, "xface/Faps/pride.fap", "pride", "",
       "left out: not one of the six; its display is a small smile with the chin up"},
      {SourceKind::greta_lexicon, "facelibrary.xml#Pride", "Pride", "",
       "left out: not one of the six; AU6 + AU12, a smile"},
      {SourceKind::xface_stream, "xface/Faps/beg.fap", "beg", "", "left out: a request, not an emotion"},
  };
  return list;
}

// Parameters rounded to 6 decimals: far below what a table's displacements resolve (1e-6
// normalised units is 3e-5 mm), and what makes a rebuild give the same bytes on any build.
Fdt rounded(Fdt table) {
  auto round6 = [](double value) { return std::round(value * 1e6) / 1e6 + 0.0; };
  for (auto& map : table.regions) {
    auto p = map.parameters();
    for (double& value : p) value = round6(value);
    map = QuadraticMap::from_parameters(p);
  }
  if (table.std_dev)
    for (auto& row : *table.std_dev)
      for (double& value : row) value = round6(value);
  return table;
}

Fdt blended(const Fdt& table, double t) {
  Fdt result = table;
  for (auto& map : result.regions) map = map.blend(t);
  return result;
}

using RegionHulls = std::array<std::vector<Vec2>, region_count>;

// Per region, the hull of its owned points on the rig: where its map acts.
RegionHulls region_hulls(const FaceRig& rig) {
  RegionHulls hulls;
  for (int region = 1; region <= region_count; ++region) {
    std::vector<Vec2> points;
    for (int point : rig.owned(region)) points.push_back(rig.neutral(point));
    hulls[std::size_t(region - 1)] = convex_hull(points);
  }
  return hulls;
}

// Blends each region that folds toward identity until it keeps library_min_jacobian; says
// which regions kept how much ("" when none had to).
std::string unfold(Fdt& table, const RegionHulls& hulls) {
  std::string said;
  for (int region = 1; region <= region_count; ++region) {
    QuadraticMap& map = table.region(region);
    const double kept = fold_free_intensity(map, hulls[std::size_t(region - 1)], library_min_jacobian);
    if (kept == 1) continue;
    map = map.blend(kept);
    said += fmt::format("; region {} blended to {:.3f} of its motion, the most that does not fold", region, kept);
  }
  return said;
}

constexpr std::string_view derived_licence =
    "A derived numeric table: means and standard deviations of quadratic maps that fapkit fitted to "
    "the sources listed, on its built-in face. It holds no text, code or media of the sources, only "
    "numbers computed from them; each source's own licence is given with it. fapkit ships the table "
    "as data it made; whoever needs certainty about the terms that derived numbers carry where they "
    "live should read the sources' licences.";

}  // namespace

std::vector<LibrarySample> load_library_samples(const LibraryInputs& inputs, const FaceRig& rig,
                                                const WarningSink& warnings) {
  const fs::path corpus(inputs.corpus);
  const std::string au_path = (corpus / greta_lexicons / "aulibrary.xml").string();
  const std::string face_path = (corpus / greta_lexicons / "facelibrary.xml").string();
  std::optional<AuLexicon> units;
  std::optional<FaceLexicon> lexicon;
  ConvertOptions fold_free;
  fold_free.fit.min_jacobian = library_min_jacobian;
  const FapToFdtConverter converter(rig, fold_free);
  const RegionHulls hulls = region_hulls(rig);

  std::vector<LibrarySample> samples;
  for (const SourceEntry& entry : source_list()) {
    const Origin origin = origin_of(entry.kind);
    LibrarySample sample;
    sample.source = {.id = std::string(entry.kind == SourceKind::greta_lexicon ? std::string(greta_lexicons) + std::string(entry.id)
                                                                               : std::string(entry.id)),
                     .kind = std::string(origin.kind),
                     .label = std::string(entry.label),
                     .subjects = entry.kind == SourceKind::table_i ? 12 : 1,
                     .origin = std::string(origin.origin),
                     .licence = std::string(origin.licence),
                     .detail = {}};
    sample.expression = entry.expression;
    sample.reason = entry.reason;
    switch (entry.kind) {
      case SourceKind::table_i: {
        sample.table = read_fdt(inputs.table_i);
        sample.table.points = FittedPoints::dense;
        sample.motion = table_motion(rig, sample.table);
        sample.source.detail = "the published table (fitted on the paper's markers: dense points)";
        break;
      }
      case SourceKind::xface_stream: {
        FapReader reader((corpus / entry.id).string(), {.warnings = warnings, .unmasked = UnmaskedPolicy::zero});
        const ChosenFrame chosen = choose_frame(reader, converter, FrameChoice::plateau, 0, expression_plateau);
        sample.table = converter.convert_table(chosen.frame);
        sample.motion = frame_motion(rig, chosen.frame);
        sample.source.detail = fmt::format(
            "median of frames {}..{} around the apex, frame {} (unmasked FAPs read as 0, as Xface reads them)",
            chosen.plateau->first, chosen.plateau->last, chosen.frame.number);
        break;
      }
      case SourceKind::greta_lexicon: {
        if (!units) units = read_au_lexicon(au_path, warnings), lexicon = read_face_lexicon(face_path, warnings);
        const std::string_view instance = entry.id.substr(entry.id.find('#') + 1);
        const LexiconExpression* expression = lexicon->find(instance);
        if (!expression) throw InvalidArgument({face_path}, fmt::format("no expression \"{}\" in the lexicon", instance));
        const ChainedExpression chained = chain_expression(*expression, *units);
        sample.table = converter.convert_table(chained.frame);
        sample.motion = frame_motion(rig, chained.frame);
        std::string actions;
        for (const LexiconAction& action : expression->actions)
          actions += fmt::format("{}{} {:g}", actions.empty() ? "" : " + ", action.unit, action.intensity);
        sample.source.detail = fmt::format("{} chained through aulibrary.xml by Greta's rule", actions);
        for (const std::string& missing : chained.missing_units)
          sample.source.detail += fmt::format("; {} is not in aulibrary.xml (Greta skips it too)", missing);
        break;
      }
    }
    sample.source.detail += unfold(sample.table, hulls);
    sample.table.expression = sample.expression;
    if (entry.kind != SourceKind::table_i) sample.table.points = FittedPoints::fap;
    samples.push_back(std::move(sample));
  }
  return samples;
}

std::vector<Fdt> build_library_tables(std::span<const LibrarySample> samples, const FaceRig& rig,
                                      std::string_view left_out) {
  const auto carried = fap_carried_points(rig);
  const RegionHulls hulls = region_hulls(rig);
  std::vector<Fdt> tables;
  for (std::string_view expression : std::span(mpeg4_expressions).subspan(1)) {
    std::vector<const LibrarySample*> members;
    for (const LibrarySample& sample : samples)
      if (sample.expression == expression && sample.source.id != left_out) members.push_back(&sample);
    if (members.empty()) continue;

    std::vector<double> magnitudes;
    for (const LibrarySample* sample : members)
      magnitudes.push_back(table_motion(rig, sample->table).rms(carried));
    double mean_magnitude = 0;
    for (double m : magnitudes) mean_magnitude += m / double(magnitudes.size());

    std::vector<Fdt> scaled;
    Fdt table;
    table.points = FittedPoints::dense;
    for (std::size_t i = 0; i < members.size(); ++i) {
      const double scale = magnitudes[i] > 0 ? mean_magnitude / magnitudes[i] : 1.0;
      scaled.push_back(blended(members[i]->table, scale));
      FdtSource source = members[i]->source;
      source.detail += fmt::format("; scaled by {:.3f} to the sources' mean motion", scale);
      table.sources.push_back(std::move(source));
      if (members[i]->table.points == FittedPoints::fap) table.points = FittedPoints::fap;
    }
    Fdt mean = mean_fdt(scaled);
    const std::string unfolded = unfold(mean, hulls);
    mean = rounded(mean);
    mean.points = table.points;
    mean.sources = std::move(table.sources);
    mean.licence = derived_licence;
    mean.note = fmt::format(
        "The mean of {} source{} on fapkit's built-in face, each first blended toward identity to the "
        "sources' mean RMS motion on the FAP-carried points ({:.4f} normalised units); parameters rounded to "
        "6 decimals{}. Built by scripts/build-expressions; labels and left-out sources: docs/expressions.md.",
        members.size(), members.size() == 1 ? "" : "s", mean_magnitude, unfolded);
    tables.push_back(std::move(mean));
  }
  return tables;
}

std::vector<LibraryFile> library_files(std::span<const Fdt> tables) {
  std::vector<LibraryFile> files;
  for (const Fdt& table : tables) files.push_back({table.expression + ".fdt", format_fdt(table, FdtFormat::xml)});
  return files;
}

}  // namespace fapkit

#include "tools/library_build.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "faces/embedded_specs.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/expressions/greta_lexicon.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/model/deformation_field.hpp"
#include "fapkit/model/fit_limits.hpp"
#include "fapkit/model/fold.hpp"
#include "fapkit/pictures/pixel_field.hpp"
#include "fapkit/pictures/portrait.hpp"
#include "fapkit/streams/fap_reader.hpp"

namespace fapkit {

namespace {

namespace fs = std::filesystem;

// Table I as embedded (lib/CMakeLists.txt) and as its source is cited.
constexpr const char* table_i_name = "samples/smile.fdt";

enum class SourceKind { xface_stream, greta_lexicon, table_i, facs_description, facs_prototype };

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
    case SourceKind::facs_description:
      return {"description",
              "FACS appearance description (Ekman and Friesen 1978; Ekman, Friesen and Hager 2002) written as FAP "
              "values by fapkit, sizes after CANDIDE-3 (Ahlberg 2001) and Greta's AU lexicon",
              "facts of a published description, cited; the FAP values are fapkit's"};
    case SourceKind::facs_prototype:
      return {"prototype",
              "FACS emotion prototypes: EMFACS (Ekman and Friesen), the emotion criteria of CK+ (Lucey et al., CVPR "
              "Workshops 2010) and FACS 2002's descriptions, as action units chained by Greta's rule from fapkit's "
              "action-unit sources (docs/action-units.md)",
              "facts of published prototypes, cited; the FAP values are fapkit's and its sources'"};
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
      {SourceKind::table_i, table_i_name, "smile", "joy", "the paper's smile is its happy expression"},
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
      {SourceKind::facs_prototype, "facs#joy", "happiness", "joy",
       "EMFACS happiness 6+12; FACS 1978's pick and Du et al. 2014 add 25 (lips part)"},
      {SourceKind::facs_prototype, "facs#sadness", "sadness", "sadness", "EMFACS and CK+ sadness 1+4+15"},
      {SourceKind::facs_prototype, "facs#anger", "anger", "anger",
       "EMFACS anger 4+5+7+23; CK+ asks for 23 and 24, FACS 1978's pick has 24"},
      {SourceKind::facs_prototype, "facs#fear", "fear", "fear",
       "EMFACS fear 1+2+4+5+7+20+26 (CK+: 1+2+4); 25 for 26, as Du et al. 2014 found (1+4+20+25): the lips part "
       "while the jaw drops less than surprise's"},
      {SourceKind::facs_prototype, "facs#disgust", "disgust", "disgust",
       "FACS 2002 disgust 9 and/or 10 (CK+: 9 or 10), with 17 (Du et al. 2014: 9+10+17)"},
      {SourceKind::facs_prototype, "facs#surprise", "surprise", "surprise",
       "EMFACS surprise 1+2+5B+26 (no 4); 27 for the jaw dropped wide, past fear's"},
      {SourceKind::facs_prototype, "facs#contempt", "contempt", "contempt",
       "EMFACS contempt R12A+R14A, one side only (CK+: 14, uni- or bilateral)"},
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

// One FAP value of an action unit's source: set (Greta's value replaced, or a FACS description's).
struct FapValue {
  int fap = 0;
  int value = 0;
};

struct ActionUnitSource {
  int unit = 0;                        // the FACS number
  SourceKind kind;                     // greta_lexicon: aulibrary.xml#AU<n>; facs_description
  std::vector<FapValue> values;        // greta: corrections of its entry; facs: the whole description
  std::string_view reason;             // why (the correction, or the description's FPs and sizes)
};

// Greta's AU lexicon where it agrees with FACS; corrected where it contradicts FACS (the
// correction is named in the table's source detail); FACS's description where Greta has no
// entry. docs/action-units.md gives the same list with its reasons.
const std::vector<ActionUnitSource>& action_unit_sources() {
  static const std::vector<ActionUnitSource> list{
      {1, SourceKind::greta_lexicon, {}, "Greta's AU1"},
      {2, SourceKind::greta_lexicon, {}, "Greta's AU2"},
      {4, SourceKind::greta_lexicon, {}, "Greta's AU4"},
      {5, SourceKind::greta_lexicon, {}, "Greta's AU5"},
      {6, SourceKind::greta_lexicon, {{21, 300}, {22, 300}, {35, -80}, {36, -80}},
       "Greta's AU6 with the lower lids pushed up by 300 IRISD for its 100 and the outer brow ends lowered by 80 ENS "
       "(FACS: the cheek raiser narrows the eye from below and draws the skin around the eye in, the lateral brow "
       "with it; the lexicon's lid motion is a seventh of its lid tightener's and leaves the eye as it was on the "
       "points a tracker sees)"},
      {7, SourceKind::greta_lexicon, {}, "Greta's AU7"},
      {9, SourceKind::facs_description,
       {{63, 211}, {61, 60}, {62, 60}, {31, -150}, {32, -150}, {21, 217}, {22, 217}, {4, -150}, {8, -200}, {9, -200},
        {51, -100}, {55, -100}, {56, -100}},
       "not in Greta's AU lexicon. FACS: the nose skin wrinkles and the nostril wings and nose tip rise "
       "(raise_nose +211 and the lower lids up by 217 IRISD, CANDIDE-3's AUV8; the wings widen by 60 ENS as in "
       "Greta's AU10), the inner brows are pulled down (raise_i_eyebrow -150, three quarters of Greta's AU4) and "
       "the upper lip rises (lower_t_midlip -150, lower_t_lip_lm/rm -200, outer contour -100: a third of Greta's "
       "AU10, the lip being pulled with the nose rather than lifted)"},
      {10, SourceKind::greta_lexicon, {{51, -195}, {55, -600}, {56, -600}},
       "Greta's AU10 with the outer contour of the upper lip raised as its inner one (lower_t_midlip_o -195, "
       "lower_t_lip_lm/rm_o -600, as lower_t_midlip and lower_t_lip_lm/rm): the lexicon lifts the inner line "
       "600 MNS but the outer only 130-182, so the inner passes through the outer and the fit had to drop nine "
       "tenths of the motion to keep the lip from folding; FACS raises the upper lip as a whole"},
      {12, SourceKind::greta_lexicon, {}, "Greta's AU12"},
      {14, SourceKind::greta_lexicon, {{53, -50}, {54, -50}, {6, -50}, {7, -50}},
       "Greta's AU14 with the lip corners drawn in (FACS: the buccinator tightens the corners and pulls them in): "
       "its stretch_l/r_cornerlip_o +50 (outward) becomes -50, and the inner corners (stretch_l/r_cornerlip) follow "
       "at -50 so that the two lip contours stay together"},
      {15, SourceKind::greta_lexicon, {{53, 20}},
       "Greta's AU15 with stretch_l_cornerlip_o +20 for its -20, the mirror of its right corner's +20 (FACS: the "
       "corners go down and slightly out on both sides; the lexicon's sign slip pulled the left corner in)"},
      {16, SourceKind::greta_lexicon, {}, "Greta's AU16"},
      {17, SourceKind::greta_lexicon, {}, "Greta's AU17"},
      {20, SourceKind::greta_lexicon, {}, "Greta's AU20"},
      {23, SourceKind::greta_lexicon, {}, "Greta's AU23"},
      {24, SourceKind::greta_lexicon, {}, "Greta's AU24"},
      {25, SourceKind::greta_lexicon, {}, "Greta's AU25"},
      {26, SourceKind::greta_lexicon, {}, "Greta's AU26"},
      {27, SourceKind::greta_lexicon, {{52, -1170}, {57, -1290}, {58, -1290}},
       "Greta's AU27 with the outer contour of the lower lip lowered as its inner one (raise_b_midlip_o -1170, "
       "raise_b_lip_lm/rm_o -1290, as raise_b_midlip and raise_b_lip_lm/rm): the lexicon drops the inner line "
       "twice as far as the outer, which folds the lower lip and left a sixth of its motion; FACS stretches the "
       "mouth open with the whole lower lip"},
      {43, SourceKind::greta_lexicon, {{19, 824}, {20, 824}},
       "Greta's AU43 with the upper lids lowered by 824 IRISD for its 940, so that with the lower lids' 200 the "
       "lids meet (1024 IRISD, one iris diameter) instead of passing each other; also AU45 (a blink is AU43's "
       "closure held a few frames)"},
  };
  return list;
}

// An action unit of a FACS prototype at an intensity (1: the unit's source at full intensity) on
// one side or both.
struct PrototypeAction {
  int unit = 0;
  double intensity = 1;
  LexiconSide side = LexiconSide::both;
};

// The FACS prototype of each expression (source_list's facs_prototype entries give the reasons):
// the EMFACS units, with CK+'s criteria and FACS 2002 where they add a unit. Intensities below 1
// are FACS letters (5B: slight, about 0.4; contempt's A) or keep a unit that two prototypes
// share from making them alike: fear parts the lips (AU25) where surprise drops the jaw (AU26 and 27);
// disgust's AU9 at half, so that its nose, which the FAP fit can only raise whole, does not rise
// past the upper lip that AU10 raises.
std::span<const PrototypeAction> prototype_actions(std::string_view expression) {
  using enum LexiconSide;
  static const std::vector<std::pair<std::string_view, std::vector<PrototypeAction>>> list{
      {"joy", {{6, 1, both}, {12, 1, both}, {25, 0.5, both}}},
      {"sadness", {{1, 1, both}, {4, 1, both}, {15, 1, both}}},
      {"anger", {{4, 1, both}, {5, 0.5, both}, {7, 1, both}, {23, 1, both}, {24, 0.5, both}}},
      {"fear", {{1, 1, both}, {2, 1, both}, {4, 1, both}, {5, 1, both}, {7, 0.5, both}, {20, 1, both}, {25, 1, both}}},
      {"disgust", {{9, 0.5, both}, {10, 1, both}, {17, 0.6, both}}},
      {"surprise", {{1, 1, both}, {2, 1, both}, {5, 0.4, both}, {26, 1, both}, {27, 1, both}}},
      {"contempt", {{12, 0.3, right}, {14, 1, right}}},
  };
  for (const auto& [name, actions] : list)
    if (name == expression) return actions;
  throw InvalidArgument({}, fmt::format("no FACS prototype for \"{}\"", expression));
}

// Every action unit of action_unit_sources() as FAP values: Greta's entry with its corrections,
// or FACS's description. Throws InvalidArgument for a unit the lexicon should declare and lacks.
AuLexicon corrected_action_units(const AuLexicon& greta, const std::string& au_path) {
  AuLexicon units;
  for (const ActionUnitSource& entry : action_unit_sources()) {
    const std::string name = fmt::format("AU{}", entry.unit);
    ActionUnit unit;
    if (entry.kind == SourceKind::greta_lexicon) {
      const ActionUnit* declared = greta.find(name);
      if (!declared) throw InvalidArgument({au_path}, fmt::format("no action unit \"{}\" in the lexicon", name));
      unit = *declared;
    } else {
      unit.name = name;
    }
    for (const FapValue& value : entry.values) {
      auto it = std::find_if(unit.faps.begin(), unit.faps.end(), [&](const ActionUnitFap& f) { return f.fap == value.fap; });
      if (it == unit.faps.end()) unit.faps.push_back({value.fap, value.value});
      else it->value = value.value;
    }
    units.units.push_back(std::move(unit));
  }
  return units;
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

constexpr std::string_view expressions_built_by =
    "Built by scripts/build-expressions; labels and left-out sources: docs/expressions.md.";

constexpr std::string_view derived_licence =
    "A derived numeric table: means and standard deviations of quadratic maps that fapkit fitted to "
    "the sources listed, on its built-in face. It holds no text, code or media of the sources, only "
    "numbers computed from them; each source's own licence is given with it. fapkit ships the table "
    "as data it made; whoever needs certainty about the terms that derived numbers carry where they "
    "live should read the sources' licences.";

FdtSource source_of(SourceKind kind, std::string id, std::string_view label, int subjects) {
  const Origin origin = origin_of(kind);
  return {.id = std::move(id),
          .kind = std::string(origin.kind),
          .label = std::string(label),
          .subjects = subjects,
          .origin = std::string(origin.origin),
          .licence = std::string(origin.licence),
          .detail = {},
          .distance = {}};
}

// The warp field of a table on the built-in face's portrait (model/deformation_field.hpp) blends
// its regions' maps between their landmarks: where neighbours move against each other (the inner
// brows drawn together, a lip thinned), the turn from one map to the next can fold skin that no
// map folds alone. Until the field keeps field_min_jacobian, the regions that weigh most at its
// least determinant (a tenth or more) are blended toward identity, each round by what would lift
// the field's Jacobian there to the bound were theirs all its motion (at least a twentieth, at
// most half), so that each place costs only its own regions' motion. Says which regions kept how
// much.
std::string unfold_field(Fdt& table, const ImageFace& portrait) {
  constexpr int most_rounds = 100;  // 0.95^100 < 0.01: no motion left to fold
  // Half the warp's lattice density (pixel_field.hpp): a quarter of the cost, and the bound's
  // margin over a fold covers what the coarser lattice does not see.
  constexpr double lattice_nodes_per_unit = 16;
  const std::vector<FieldAnchor> anchors = portrait.anchors(table);  // blending keeps what the table knows
  std::array<double, region_count> kept;
  kept.fill(1);
  for (int round = 0; round < most_rounds; ++round) {
    const DeformationField field(anchors, table);
    const FieldCheck check =
        PixelField(field, portrait, portrait.pupils.scale() / lattice_nodes_per_unit).lattice_check();
    if (check.min_jacobian >= field_min_jacobian) break;
    const Vec2 q = portrait.to_normalised(check.worst);
    // det(I + t A) = 1 + t tr A + t^2 det A, A the field's derivative at q: the t where it meets the bound.
    constexpr double h = 1e-4;
    const Vec2 ax = (0.5 / h) * (field.displacement(q + Vec2{h, 0}) - field.displacement(q - Vec2{h, 0}));
    const Vec2 ay = (0.5 / h) * (field.displacement(q + Vec2{0, h}) - field.displacement(q - Vec2{0, h}));
    double t = 0.95;
    while (t > 0.5 && 1 + t * (ax.x + ay.y) + t * t * (ax.x * ay.y - ay.x * ax.y) < field_min_jacobian) t -= 0.05;
    const auto weights = field.weights(q);
    for (std::size_t k = 0; k < kept.size(); ++k)
      if (weights[k + 1] >= 0.1) table.regions[k] = table.regions[k].blend(t), kept[k] *= t;
  }
  std::string said;
  for (std::size_t k = 0; k < kept.size(); ++k)
    if (kept[k] < 1)
      said += fmt::format("; region {} blended to {:.3f} of its motion, so that the warp field on the built-in face's portrait "
                          "does not fold",
                          k + 1, kept[k]);
  return said;
}

// A source region moves when its points move this much (RMS, normalised units: 0.3 mm on the
// built-in face); below it, it neither agrees nor disagrees with FACS.
constexpr double region_still = 0.01;
// A source region agrees with the FACS prototype's when their motions' cosine is at least this
// (they point within 60 degrees of each other).
constexpr double region_agrees = 0.5;

// Where a source moves a region against its expression's FACS prototype (their motions on the
// region's points at a cosine below region_agrees, or one still where the other moves), FACS
// wins: the region becomes the prototype's. The speech track of a stream (a jaw FACS does not
// drop), a lexicon's lips pressed where FACS parts them, are left out so. Says which regions.
std::string facs_wins(Fdt& source, const Fdt& prototype, const FaceRig& rig) {
  const PointMotion u = table_motion(rig, source), v = table_motion(rig, prototype);
  std::string replaced;
  for (int region = 1; region <= region_count; ++region) {
    double uu = 0, vv = 0, uv = 0;
    int count = 0;
    for (int point : rig.owned(region))
      if (u.known[std::size_t(point)] && v.known[std::size_t(point)]) {
        const Vec2 a = u.displacement[std::size_t(point)], b = v.displacement[std::size_t(point)];
        uu += dot(a, a), vv += dot(b, b), uv += dot(a, b), ++count;
      }
    if (count == 0) continue;
    const double still = region_still * region_still * count;
    if (uu < still && vv < still) continue;
    if (uu > 0 && vv > 0 && uv / std::sqrt(uu * vv) >= region_agrees) continue;
    source.region(region) = prototype.region(region);
    replaced += fmt::format("{}{}", replaced.empty() ? "" : ", ", region);
  }
  if (replaced.empty()) return "; agrees with the FACS prototype in every region";
  return fmt::format("; regions {} taken from the FACS prototype, which this source contradicts there", replaced);
}

// The library's tables of `names` (in that order) from the samples of each name, as
// build_library_tables says; `built_by` ends each table's note. Tables `for_pictures` (the
// expressions, not the action units, which au2fap adds up) also keep their warp field from
// folding on the built-in face (unfold_field) and say how far each source lies from them.
std::vector<Fdt> build_tables(std::span<const LibrarySample> samples, const FaceRig& rig,
                              std::span<const std::string> names, std::string_view left_out, std::string_view built_by,
                              bool for_pictures) {
  const auto carried = fap_carried_points(rig);
  const RegionHulls hulls = region_hulls(rig);
  const std::optional<ImageFace> portrait =
      for_pictures ? std::optional(portrait_face(draw_portrait(rig.face(), 192))) : std::nullopt;
  std::vector<Fdt> tables;
  for (const std::string& expression : names) {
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
      // Each source is one sample of the expression, whatever it averages (Table I: 12
      // subjects): mean_fdt would weigh it by its subjects and pool its own std.
      scaled.back().subjects.reset();
      scaled.back().std_dev.reset();
      FdtSource source = members[i]->source;
      source.detail += fmt::format("; scaled by {:.3f} to the sources' mean motion", scale);
      table.sources.push_back(std::move(source));
      if (members[i]->table.points == FittedPoints::fap) table.points = FittedPoints::fap;
    }
    if (const auto prototype = std::find_if(members.begin(), members.end(),
                                            [](const LibrarySample* m) { return m->source.kind == "prototype"; });
        prototype != members.end()) {
      const std::size_t p = std::size_t(prototype - members.begin());
      for (std::size_t i = 0; i < members.size(); ++i)
        if (i != p) table.sources[i].detail += facs_wins(scaled[i], scaled[p], rig);
    }
    Fdt mean = mean_fdt(scaled);
    mean.points = table.points;
    std::string unfolded = unfold(mean, hulls);
    mean.reference = owned_reference(rig);
    if (portrait) unfolded += unfold_field(mean, *portrait);
    mean = rounded(mean);
    mean.sources = std::move(table.sources);
    if (portrait) {
      // How far each source's own display lies from the table: the spread recognition allows
      // the expression (table_spread), to 4 decimals so that a rebuild gives the same bytes.
      const PointMotion motion = table_motion(rig, mean);
      for (std::size_t i = 0; i < members.size(); ++i)
        mean.sources[i].distance = std::round(fit_intensity(rig, members[i]->motion, motion).distance * 1e4) / 1e4;
    }
    mean.licence = derived_licence;
    mean.note = fmt::format(
        "The mean of {} source{} on fapkit's built-in face, each first blended toward identity to the "
        "sources' mean RMS motion on the FAP-carried points ({:.4f} normalised units); parameters rounded to "
        "6 decimals{}. {}",
        members.size(), members.size() == 1 ? "" : "s", mean_magnitude, unfolded, built_by);
    tables.push_back(std::move(mean));
  }
  return tables;
}

}  // namespace

std::array<RegionReference, region_count> owned_reference(const FaceRig& rig) {
  std::array<RegionReference, region_count> reference;
  for (int region = 1; region <= region_count; ++region)
    for (int point : rig.owned(region))
      reference[std::size_t(region - 1)].push_back({feature_point_table()[std::size_t(point)].id, rig.neutral(point)});
  return reference;
}

std::vector<LibrarySample> load_library_samples(const LibraryInputs& inputs, const FaceRig& rig,
                                                const WarningSink& warnings) {
  const fs::path corpus(inputs.corpus);
  const std::string au_path = (corpus / greta_lexicons / "aulibrary.xml").string();
  const std::string face_path = (corpus / greta_lexicons / "facelibrary.xml").string();
  std::optional<AuLexicon> units;
  std::optional<FaceLexicon> lexicon;
  std::optional<AuLexicon> corrected;
  ConvertOptions fold_free;
  fold_free.fit.min_jacobian = library_min_jacobian;
  const FapToFdtConverter converter(rig, fold_free);
  const RegionHulls hulls = region_hulls(rig);

  std::vector<LibrarySample> samples;
  for (const SourceEntry& entry : source_list()) {
    LibrarySample sample;
    sample.source = source_of(entry.kind,
                              entry.kind == SourceKind::greta_lexicon ? std::string(greta_lexicons) + std::string(entry.id)
                                                                      : std::string(entry.id),
                              entry.label, entry.kind == SourceKind::table_i ? 12 : 1);
    sample.expression = entry.expression;
    sample.reason = entry.reason;
    switch (entry.kind) {
      case SourceKind::table_i: {
        sample.table = inputs.table_i.empty() ? parse_fdt(detail::embedded_spec(table_i_name), table_i_name)
                                              : read_fdt(inputs.table_i);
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
      case SourceKind::facs_description:
        break;  // only action units are described
      case SourceKind::facs_prototype: {
        if (!units) units = read_au_lexicon(au_path, warnings), lexicon = read_face_lexicon(face_path, warnings);
        if (!corrected) corrected = corrected_action_units(*units, au_path);
        LexiconExpression prototype{.instance = std::string(entry.label), .type = "faceexp", .actions = {}, .where = {}};
        std::string actions;
        for (const PrototypeAction& action : prototype_actions(entry.expression)) {
          prototype.actions.push_back({.unit = fmt::format("AU{}", action.unit), .intensity = action.intensity,
                                       .side = action.side, .where = {}});
          actions += fmt::format("{}{}{}{}", actions.empty() ? "" : " + ",
                                 action.side == LexiconSide::right ? "R" : action.side == LexiconSide::left ? "L" : "",
                                 action.unit, action.intensity == 1 ? "" : fmt::format(" {:g}", action.intensity));
        }
        const ChainedExpression chained = chain_expression(prototype, *corrected);
        sample.table = converter.convert_table(chained.frame);
        sample.motion = frame_motion(rig, chained.frame);
        sample.source.detail = fmt::format("action units {} chained by Greta's rule from the action-unit sources", actions);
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
  std::vector<std::string> names;
  for (std::string_view expression : std::span(library_expressions).subspan(1)) names.emplace_back(expression);
  return build_tables(samples, rig, names, left_out, expressions_built_by, true);
}

std::optional<Fdt> build_library_table(std::span<const LibrarySample> samples, const FaceRig& rig,
                                       const std::string& expression, std::string_view left_out) {
  std::vector<Fdt> tables = build_tables(samples, rig, std::span(&expression, 1), left_out, expressions_built_by, true);
  if (tables.empty()) return std::nullopt;
  return std::move(tables.front());
}

std::vector<LibrarySample> load_action_unit_samples(const LibraryInputs& inputs, const FaceRig& rig,
                                                    const WarningSink& warnings) {
  const fs::path corpus(inputs.corpus);
  const std::string au_path = (corpus / greta_lexicons / "aulibrary.xml").string();
  const AuLexicon lexicon = read_au_lexicon(au_path, warnings);
  ConvertOptions fold_free;
  fold_free.fit.min_jacobian = library_min_jacobian;
  const FapToFdtConverter converter(rig, fold_free);
  const RegionHulls hulls = region_hulls(rig);

  std::vector<LibrarySample> samples;
  const AuLexicon corrected = corrected_action_units(lexicon, au_path);
  for (std::size_t k = 0; k < action_unit_sources().size(); ++k) {
    const ActionUnitSource& entry = action_unit_sources()[k];
    const ActionUnit& unit = corrected.units[k];
    const std::string& name = unit.name;
    LibrarySample sample;
    if (entry.kind == SourceKind::greta_lexicon) {
      sample.source = source_of(entry.kind, std::string(greta_lexicons) + "aulibrary.xml#" + name, name, 1);
      sample.source.detail = fmt::format("{} alone at intensity 1, chained by Greta's rule", name);
    } else {
      sample.source = source_of(entry.kind, fmt::format("facs#AU{}", entry.unit), name, 1);
      sample.source.detail = "the description's FAP values, chained by Greta's rule";
    }
    std::string values;
    for (const ActionUnitFap& fap : unit.faps) values += fmt::format("{}{} {}", values.empty() ? "" : ", ", fap.fap, fap.value);
    sample.source.detail += fmt::format(" (FAP values {}); {}", values, entry.reason);
    const LexiconExpression alone{.instance = name, .type = "faceexp", .actions = {{.unit = name, .intensity = 1, .side = LexiconSide::both, .where = {}}}, .where = {}};
    const ChainedExpression chained = chain_expression(alone, AuLexicon{{unit}});
    sample.table = converter.convert_table(chained.frame);
    sample.motion = frame_motion(rig, chained.frame);
    sample.source.detail += unfold(sample.table, hulls);
    sample.expression = action_unit_code(entry.unit);
    sample.reason = entry.reason;
    sample.table.expression = sample.expression;
    sample.table.points = FittedPoints::fap;
    samples.push_back(std::move(sample));
  }
  return samples;
}

std::vector<Fdt> build_action_unit_tables(std::span<const LibrarySample> samples, const FaceRig& rig) {
  std::vector<std::string> names;
  for (const ActionUnitInfo& unit : library_action_units()) names.push_back(action_unit_code(unit.number));
  return build_tables(samples, rig, names, {}, "Built by scripts/build-expressions; sources: docs/action-units.md.", false);
}

std::vector<LibraryFile> library_files(std::span<const Fdt> tables) {
  std::vector<LibraryFile> files;
  for (const Fdt& table : tables) files.push_back({table.expression + ".fdt", format_fdt(table, FdtFormat::xml)});
  return files;
}

}  // namespace fapkit

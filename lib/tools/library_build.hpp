#pragma once
// How the built-in expression library (specs/expressions/*.fdt) and the action-unit library
// (specs/aus/*.fdt) are made, from data the project may redistribute tables of: the Xface
// emotion streams and Greta's expression -> AU -> FAP lexicons in the shared corpus, Table I of
// the paper (samples/smile.fdt), and for action units Greta's lexicon lacks, FACS's description
// of their appearance written as FAP values. Which source gives which table, and why some are
// left out or corrected, is a table of data in library_build.cpp, documented in
// docs/expressions.md and docs/action-units.md. scripts/build-expressions drives this through
// `fapkit expressions build` and `build-aus`; tests check that the shipped files are what it gives.
// A build tool of the project (target fapkit_tools), not part of the installed library.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/expressions/table_unfold.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit {

// Per region, its owned points on the rig, named by feature point: the reference neutral of every
// library table. Their hulls are where the library's maps were fitted and keep
// library_min_jacobian (region_hulls), so they are where the maps may act.
std::array<RegionReference, region_count> owned_reference(const FaceRig& rig);

// The built-in library's expressions: FAP 2's (mpeg4_expressions, 0 neutral) and contempt,
// which FAP 2 has no number for.
inline constexpr std::array<std::string_view, 8> library_expressions{"neutral", "joy",     "sadness",  "anger",
                                                                     "fear",    "disgust", "surprise", "contempt"};

struct LibraryInputs {
  std::string corpus;   // the folder holding xface/ and greta/ (../shared/corpus)
  std::string table_i;  // Table I of the paper; empty: samples/smile.fdt as built into the library
};

// One source, read and fitted.
struct LibrarySample {
  FdtSource source;        // provenance, as the library's tables list it
  std::string expression;  // the library expression it is an example of; empty: left out
  std::string reason;      // why it has that expression, or why it is left out
  Fdt table;               // its table on the rig (Table I as published)
  PointMotion motion;      // what it shows on the rig, for recognition
};

// Every source of the list. Xface streams are read as Xface reads them (an unmasked FAP is 0)
// and give their expression_plateau median frame; Greta entries are chained by Greta's rule
// (greta_lexicon.hpp); FAP frames are fitted with FapToFdtConverter's defaults and
// library_min_jacobian, which every table then keeps (the source's detail says where that
// cost motion). Throws what the readers throw for a missing or bad file.
std::vector<LibrarySample> load_library_samples(const LibraryInputs& inputs, const FaceRig& rig,
                                                const WarningSink& warnings = {});

// The library's tables from the samples that have an expression, without the sample whose
// source id is `left_out` (for leave-one-source-out; empty: none left out), in mpeg4 order;
// an expression with no sample left has no table. Per expression, each sample's table is first
// blended toward identity so that its RMS motion over the FAP-carried points is the mean of
// the samples' (every source gets one vote on the shape, the table keeps their typical
// intensity); then mean_fdt gives the mean and the std (none from a single sample), kept from
// folding as the samples are, its warp field kept from folding on the rig's portrait (the
// regions that weigh where it would are blended toward identity; docs/expressions.md), rounded
// to 6 decimals so that rebuilding gives the same bytes, and the provenance is filled in. Every
// table carries owned_reference(rig) as its reference neutral (format version 3): on another
// face each region is placed onto the rig's points and holds its motion beyond their hull
// (region_transfer.hpp) instead of extrapolating its map.
std::vector<Fdt> build_library_tables(std::span<const LibrarySample> samples, const FaceRig& rig,
                                      std::string_view left_out = {});
// build_library_tables' table of one expression (none when it has no sample left): a source
// left out changes only its own expression's table.
std::optional<Fdt> build_library_table(std::span<const LibrarySample> samples, const FaceRig& rig,
                                       const std::string& expression, std::string_view left_out);

// The action-unit library's sources (docs/action-units.md), one per action unit of
// library_action_units(): a unit Greta's AU lexicon declares is chained alone at full intensity
// by Greta's rule, with the corrections the list gives where the lexicon contradicts FACS (each
// named in the source's detail); the others are FACS's description of the unit's appearance,
// written as FAP values in the same form. Fitted, unfolded and described as the expression
// sources are; the sample's expression is the unit's code ("AU12").
std::vector<LibrarySample> load_action_unit_samples(const LibraryInputs& inputs, const FaceRig& rig,
                                                    const WarningSink& warnings = {});
// The action-unit library's tables (one source each), in library_action_units() order, made as
// build_library_tables makes the expressions'.
std::vector<Fdt> build_action_unit_tables(std::span<const LibrarySample> samples, const FaceRig& rig);

struct LibraryFile {
  std::string name;  // "joy.fdt"
  std::string text;
};
// The files of specs/expressions/ for the tables.
std::vector<LibraryFile> library_files(std::span<const Fdt> tables);

}  // namespace fapkit

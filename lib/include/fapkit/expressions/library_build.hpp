#pragma once
// How the built-in expression library (specs/expressions/*.fdt) is made, from data the project
// may redistribute tables of: the Xface emotion streams and Greta's expression -> AU -> FAP
// lexicons in the shared corpus, and Table I of the paper (samples/smile.fdt). Which source
// gives which expression, and why some are left out, is a table of data in
// library_build.cpp, documented in docs/expressions.md. scripts/build-expressions drives this
// through `fapkit expressions build`; a test checks that the shipped files are what it gives.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit {

// The library's tables do not fold: each region's map keeps its Jacobian determinant at or
// above this over the hull of the region's points on the built-in face (an area may shrink to
// a quarter, not turn over). Fits are damped to it (FitOptions::min_jacobian); a region whose
// source points themselves turn over is blended toward identity until it holds.
inline constexpr double library_min_jacobian = 0.25;

struct LibraryInputs {
  std::string corpus;   // the folder holding xface/ and greta/ (../shared/corpus)
  std::string table_i;  // Table I of the paper (samples/smile.fdt)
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
// folding as the samples are, rounded to 6 decimals so that rebuilding gives the same bytes,
// and the provenance is filled in.
std::vector<Fdt> build_library_tables(std::span<const LibrarySample> samples, const FaceRig& rig,
                                      std::string_view left_out = {});

struct LibraryFile {
  std::string name;  // "joy.fdt"
  std::string text;
};
// The files of specs/expressions/ for the tables.
std::vector<LibraryFile> library_files(std::span<const Fdt> tables);

}  // namespace fapkit

#pragma once
// Facial Deformation Tables: one quadratic map per face region (16 regions, numbered
// 1..16 as in the paper) for one expression, and the files that hold them
// (docs/fdt-format.md): the project's XML .fdt, CSV, and a text table like the paper's
// Table I.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/core/enum_names.hpp"
#include "fapkit/model/quadratic_map.hpp"

namespace fapkit {

// The paper's 16 face regions, each with its own quadratic map (faces/regions.hpp names them).
inline constexpr int region_count = 16;
// The newest XML version this build writes and reads. Versions 1 (expression, subjects,
// regions) and 2 (provenance) are still read; a table is written in the lowest version that
// holds what it has: 3 where it carries a reference neutral, 2 where it has provenance.
inline constexpr int fdt_format_version = 3;

using FdtParameters = std::array<double, quadratic_parameter_count>;  // a1..a6, b1..b6

// Which points a table was fitted on, so that a comparison uses the points both sides know.
//   fap:   the feature points that in-plane FAPs move, the only ones a FAP stream carries;
//          elsewhere the maps extrapolate.
//   dense: every point of every region (markers, landmarks).
enum class FittedPoints { fap, dense };
inline constexpr EnumName<FittedPoints> fitted_points_names[] = {{FittedPoints::fap, "fap"},
                                                                 {FittedPoints::dense, "dense"}};
constexpr std::span<const EnumName<FittedPoints>> enum_names(FittedPoints) { return fitted_points_names; }

// One source a table was built from (format version 2).
struct FdtSource {
  std::string id;               // unique within the table: a path below its corpus, a citation key
  std::string kind;             // what it is: "fap-stream", "lexicon", "table", "landmarks", ...
  std::string label;            // what the source calls the expression ("smile", "happy-for")
  std::optional<int> subjects;  // subjects behind the source itself (Table I: 12)
  std::string origin;           // the project, repository or publication it comes from
  std::string licence;          // the source's licence
  std::string detail;           // how it was used (which frame, which action units)
  // How far the source's own display lies from the table (recognition's distance, 0..1, on the
  // face the table was built on): the spread within which a display is the table's expression.
  std::optional<double> distance;
  friend bool operator==(const FdtSource&, const FdtSource&) = default;
};

// A point a region's map was fitted on, where it was on the neutral face the table was fitted
// on (in its pupil frame; for a table averaged over subjects, the subjects' mean). `name` says
// which point it is, so that another face's points can be matched to it: the MPEG-4 feature
// point ("8.4") where the point is one, else the layout's landmark ("ibug68:12").
struct ReferencePoint {
  std::string name;
  Vec2 position;
  friend bool operator==(const ReferencePoint&, const ReferencePoint&) = default;
};
using RegionReference = std::vector<ReferencePoint>;

struct Fdt {
  std::string expression;
  std::optional<int> subjects;  // how many per-subject tables were averaged
  // Provenance (format version 2; all empty in version 1 files).
  std::optional<FittedPoints> points;
  std::vector<FdtSource> sources;
  std::string licence;  // the table's own licence situation
  std::string note;     // how it was built
  std::array<QuadraticMap, region_count> regions;  // regions[k - 1] is region k
  // Per-parameter standard deviation over the subjects, when known; [k - 1] is region k.
  std::optional<std::array<FdtParameters, region_count>> std_dev;
  // The neutral each region was fitted on (format version 3); [k - 1] is region k. Empty for a
  // region of a table that has none (versions 1 and 2, CSV, the text table, Table I): its map
  // is then taken to be fitted on the points of whichever face it is applied to, and applies
  // to them as it is.
  std::array<RegionReference, region_count> reference;

  // Region by the paper's number 1..16; throws InvalidArgument otherwise.
  const QuadraticMap& region(int number) const;
  QuadraticMap& region(int number);

  friend bool operator==(const Fdt&, const Fdt&) = default;
};

enum class FdtFormat { xml, csv, table };
inline constexpr EnumName<FdtFormat> fdt_format_names[] = {
    {FdtFormat::xml, "xml"}, {FdtFormat::csv, "csv"}, {FdtFormat::table, "table"}};
constexpr std::span<const EnumName<FdtFormat>> enum_names(FdtFormat) { return fdt_format_names; }
// By extension: .fdt and .xml are XML, .csv CSV, .txt the text table; nullopt otherwise.
std::optional<FdtFormat> fdt_format_for_path(std::string_view path);

// Parses a table held in memory; `source_name` names it in error messages (and, for CSV,
// which carries no metadata, gives the expression name: its file stem). When format is
// not given it is told as read_fdt tells it. Throws ParseError with file, line and column.
Fdt parse_fdt(std::string_view text, const std::string& source_name = {}, std::optional<FdtFormat> format = {});
// Reads a file ("-" = standard input) in the format its content shows (detect_file_kind), or
// its extension's when the content says nothing. A file of another kind (a FAP stream, a
// face) is refused with a message that names it. Throws IoError or ParseError.
Fdt read_fdt(const std::string& path);

// The most fixed decimals a table's numbers are written with, by any writer: twelve keep every
// parameter of a fitted table (values of order 1) to double precision's last useful digits.
inline constexpr int max_fdt_decimals = 12;

// The text of the table. Numbers are lossless: every group (parameters, std) is written
// with the fewest fixed decimals, at most 12, that give back each value exactly (Table I
// comes out with its three decimals), or else each number in its shortest exact form.
std::string format_fdt(const Fdt& table, FdtFormat format);
// For display: every number rounded to `decimals` (0..max_fdt_decimals) first, so a fitted
// table prints as compactly as Table I. Not lossless. Throws InvalidArgument outside that.
std::string format_fdt(const Fdt& table, FdtFormat format, int decimals);
// Writes whole or not at all; the format defaults to the extension's, XML for "-" (stdout)
// or a path without an extension. Throws InvalidArgument, writing nothing, for an extension
// that names no table format (x.json) or another format than the one asked for (format csv,
// x.fdt): a file holds what its name says.
void write_fdt(const Fdt& table, const std::string& path, std::optional<FdtFormat> format = {});
// What write_fdt would refuse of `path` (and `format`), and a folder that does not exist
// (core/output_path.hpp): the commands call it before any work.
void check_fdt_output_path(const std::string& path, std::optional<FdtFormat> format = {});

// True when the table carries provenance, which needs format version 2.
bool has_provenance(const Fdt& table);
// True when some region carries its reference neutral, which needs format version 3.
bool has_reference(const Fdt& table);

// The mean table over the subjects of all the tables: a table of n subjects (its `subjects`,
// 1 when unstated) weighs n, so that the mean of a 3-subject and a 1-subject table is the mean
// of 4 subjects. The std is the pooled sample standard deviation (divided by N - 1) of those
// N subjects: each table's own std (0 when it has none) plus the spread of the tables' means;
// absent when N is 1. subjects = N. Each region's reference is the tables' weighted mean where
// all of them have the same points there (by name, in order), and none otherwise; `points` is
// kept where every table states the same. Provenance is not carried. Throws InvalidArgument on
// an empty list or tables of different expressions.
Fdt mean_fdt(const std::vector<Fdt>& tables);

}  // namespace fapkit

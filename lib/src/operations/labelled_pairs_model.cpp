#include "fapkit/operations/labelled_pairs_model.hpp"

#include "fapkit/faces/regions.hpp"
#include "fapkit/core/output_path.hpp"

namespace fapkit {
namespace {

std::vector<LabelledPairFiles> pair_files(const LabelledPairsRequest& request) {
  switch (request.kind) {
    case LabelledSource::csv: return read_labelled_pairs(request.source);
    case LabelledSource::ckplus: return ckplus_pairs(request.source);
    case LabelledSource::detect: break;
  }
  return labelled_pair_files(request.source);
}

}  // namespace

LabelledPairsRead read_labelled_pairs_of(const LabelledPairsRequest& request, const WarningSink& warnings) {
  LabelledPairsRead read;
  read.pairs = read_labelled_pair_sets(pair_files(request), request.landmarks.input(default_regions(), warnings));
  read.tables = labelled_pair_tables(read.pairs, request.landmarks.fit);
  return read;
}

ExpressionModel train_labelled_model(const LabelledPairsRequest& request, const std::string& origin,
                                     const WarningSink& warnings) {
  const LabelledPairsRead read = read_labelled_pairs_of(request, warnings);
  return train_expression_model(read.pairs, read.tables, origin, request.landmarks.fit);
}

WrittenModel write_labelled_model(const LabelledPairsRequest& request, const std::string& folder,
                                  const WarningSink& warnings) {
  check_output_folder_target(folder);
  WrittenModel written{train_labelled_model(request, folder, warnings), {}};
  written.files = write_expression_model(written.model, folder);
  return written;
}

PairEvaluation evaluate_labelled_pairs(const LabelledPairsRequest& request, const WarningSink& warnings) {
  const LabelledPairsRead read = read_labelled_pairs_of(request, warnings);
  const PairClassifyOptions classify{.classify = {},
                                     .pupils = request.landmarks.fit.pupils.value_or(default_pair_pupils)};
  return request.nearest_table
             ? evaluate_leave_one_subject_out(read.pairs, read.tables, classify, request.landmarks.fit)
             : evaluate_model_leave_one_subject_out(read.pairs, read.tables, classify, request.landmarks.fit);
}

}  // namespace fapkit

#include "fapkit/expressions/expression_discriminant.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <pugixml.hpp>

#include "core/text_input.hpp"
#include "core/xml_text.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_set.hpp"

namespace fapkit {

namespace {

Eigen::VectorXd features_of(const ExpressionDiscriminant& discriminant, const LandmarkLayout& layout, const Fdt& table) {
  // Each landmark's motion where the table was fitted: at its reference neutral's point of that
  // name, as the fit saw it. A map evaluated on another face's points extrapolates, and with
  // noisy fits that swamps what tells the expressions apart. Landmarks the reference lacks move
  // as the table moves the mean neutral.
  std::optional<std::vector<std::optional<Vec2>>> at_mean;
  Eigen::VectorXd x(Eigen::Index(2 * discriminant.landmarks.size()));
  for (std::size_t k = 0; k < discriminant.landmarks.size(); ++k) {
    const std::size_t landmark = discriminant.landmarks[k];
    const std::size_t region = std::size_t(layout.landmarks[landmark].region - 1);
    const std::string name = landmark_name(layout, landmark);
    const RegionReference& reference = table.reference[region];
    const auto own = std::find_if(reference.begin(), reference.end(), [&](const ReferencePoint& p) { return p.name == name; });
    Vec2 d;
    if (own != reference.end()) {
      d = table.regions[region].displacement(own->position);
    } else {
      if (!at_mean) at_mean = fdt_landmark_displacements(table, discriminant.neutral, layout);
      d = (*at_mean)[landmark].value_or(Vec2{});
    }
    x[Eigen::Index(2 * k)] = discriminant.weights[k] * d.x;
    x[Eigen::Index(2 * k + 1)] = discriminant.weights[k] * d.y;
  }
  return x;
}

// recognition.hpp's distance of the features x from a label's mean m.
double unexplained_share(const Eigen::VectorXd& x, const Eigen::Ref<const Eigen::VectorXd>& mean) {
  return scaled_match({x.data(), std::size_t(x.size())}, {mean.data(), std::size_t(mean.size())}).distance;
}

}  // namespace

ExpressionDiscriminant train_expression_discriminant(std::span<const LabelledPair> pairs, std::span<const Fdt> tables) {
  if (pairs.empty()) throw InvalidArgument({}, "a discriminant needs labelled pairs");
  if (pairs.size() != tables.size()) throw InvalidArgument({}, fmt::format("{} pairs but {} tables", pairs.size(), tables.size()));
  const LandmarkLayout& layout = pairs.front().layout;
  ExpressionDiscriminant discriminant;
  discriminant.layout = layout.name;
  discriminant.pairs = pairs.size();
  discriminant.neutral = mean_neutral(pairs);
  const std::size_t count = discriminant.neutral.points.size();
  std::vector<int> regions;
  for (std::size_t i = 0; i < count; ++i)
    if (discriminant.neutral.points[i] && i < layout.landmarks.size() && layout.landmarks[i].region > 0) {
      discriminant.landmarks.push_back(i);
      regions.push_back(layout.landmarks[i].region);
    }
  // Square roots: the features are weighted, and their squares are what the distances sum.
  for (double weight : region_weights(regions)) discriminant.weights.push_back(std::sqrt(weight));

  std::map<std::string, std::vector<std::size_t>> by_label;
  for (std::size_t p = 0; p < pairs.size(); ++p) by_label[tables[p].expression].push_back(p);
  if (by_label.size() < 2) throw InvalidArgument({}, "a discriminant needs two labels or more");
  const Eigen::Index d = Eigen::Index(2 * discriminant.landmarks.size());
  const auto n = double(pairs.size());
  Eigen::MatrixXd centred(d, Eigen::Index(pairs.size()));
  std::vector<Eigen::VectorXd> means;
  Eigen::Index column = 0;
  for (const auto& [label, members] : by_label) {
    Eigen::MatrixXd x(d, Eigen::Index(members.size()));
    for (std::size_t m = 0; m < members.size(); ++m) x.col(Eigen::Index(m)) = features_of(discriminant, layout, tables[members[m]]);
    const Eigen::VectorXd mean = x.rowwise().mean();
    double worst = 0;
    for (Eigen::Index m = 0; m < x.cols(); ++m) {
      centred.col(column++) = x.col(m) - mean;
      worst = std::max(worst, unexplained_share(x.col(m), mean));
    }
    discriminant.worst_unexplained.push_back(worst);
    discriminant.labels.push_back(label);
    discriminant.label_pairs.push_back(members.size());
    discriminant.means.emplace_back(mean.data(), mean.data() + mean.size());
    means.push_back(mean);
  }
  // Ledoit-Wolf: the pooled covariance S (divided by n) shrunk toward nu I, nu = tr(S) / d, by
  // the share that minimises the expected squared error, estimated from the centred samples.
  const Eigen::MatrixXd s = centred * centred.transpose() / n;
  const double nu = s.trace() / double(d);
  const double target_distance = (s - nu * Eigen::MatrixXd::Identity(d, d)).squaredNorm();
  double spread = 0;
  for (Eigen::Index m = 0; m < centred.cols(); ++m) {
    const Eigen::VectorXd c = centred.col(m);
    // |c c^T - S|_F^2 = |c|^4 - 2 c^T S c + |S|_F^2
    spread += c.squaredNorm() * c.squaredNorm() - 2 * c.dot(s * c) + s.squaredNorm();
  }
  spread /= n * n;
  discriminant.shrinkage = target_distance > 0 ? std::clamp(spread / target_distance, 0.0, 1.0) : 1.0;
  Eigen::MatrixXd sigma = (1 - discriminant.shrinkage) * s;
  sigma.diagonal().array() += discriminant.shrinkage * nu;
  if (!(nu > 0)) sigma += Eigen::MatrixXd::Identity(d, d);  // no spread at all: Euclidean distance to the means
  const Eigen::LDLT<Eigen::MatrixXd> solve(sigma);
  for (std::size_t k = 0; k < means.size(); ++k) {
    const Eigen::VectorXd a = solve.solve(means[k]);
    discriminant.coefficients.emplace_back(a.data(), a.data() + a.size());
    discriminant.offsets.push_back(-0.5 * means[k].dot(a) + std::log(double(discriminant.label_pairs[k]) / n));
  }
  return discriminant;
}

std::vector<double> discriminant_features(const ExpressionDiscriminant& discriminant, const LandmarkLayout& layout,
                                          const Fdt& table) {
  const Eigen::VectorXd x = features_of(discriminant, layout, table);
  return {x.data(), x.data() + x.size()};
}

std::vector<double> discriminant_scores(const ExpressionDiscriminant& discriminant, const LandmarkLayout& layout,
                                        const Fdt& table) {
  if (layout.name != discriminant.layout)
    throw InvalidArgument({}, fmt::format("the discriminant is of layout {}, the input of {}", discriminant.layout, layout.name));
  const Eigen::VectorXd x = features_of(discriminant, layout, table);
  std::vector<double> scores;
  for (std::size_t k = 0; k < discriminant.labels.size(); ++k)
    scores.push_back(Eigen::Map<const Eigen::VectorXd>(discriminant.coefficients[k].data(), x.size()).dot(x) +
                     discriminant.offsets[k]);
  return scores;
}

std::vector<double> discriminant_posteriors(const ExpressionDiscriminant& discriminant, const LandmarkLayout& layout,
                                            const Fdt& table) {
  std::vector<double> scores = discriminant_scores(discriminant, layout, table);
  const double top = *std::max_element(scores.begin(), scores.end());
  double total = 0;
  for (double& score : scores) total += (score = std::exp(score - top));
  for (double& score : scores) score /= total;
  return scores;
}

std::vector<double> discriminant_unexplained(const ExpressionDiscriminant& discriminant, const LandmarkLayout& layout,
                                             const Fdt& table) {
  if (discriminant.means.empty()) return {};
  if (layout.name != discriminant.layout)
    throw InvalidArgument({}, fmt::format("the discriminant is of layout {}, the input of {}", discriminant.layout, layout.name));
  const Eigen::VectorXd x = features_of(discriminant, layout, table);
  std::vector<double> unexplained;
  for (const std::vector<double>& values : discriminant.means)
    unexplained.push_back(unexplained_share(x, Eigen::Map<const Eigen::VectorXd>(values.data(), x.size())));
  return unexplained;
}

std::string format_discriminant_xml(const ExpressionDiscriminant& discriminant) {
  std::string text = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!-- Shrinkage linear discriminant over labelled pairs' table motions (fapkit docs/recognition.md).\n"
      "     Features: each table's displacement of the region landmarks where it was fitted (pupil units), x then y,\n"
      "     times the landmark's weight. Score of a label: coefficients . features + offset; mean: its pairs'\n"
      "     mean features, worst_unexplained: the most of one of its pairs' motion the mean leaves unexplained. -->\n"
      "<discriminant version=\"2\" layout=\"{}\" pairs=\"{}\" shrinkage=\"{}\">\n",
      detail::xml_escape(discriminant.layout), discriminant.pairs, discriminant.shrinkage);
  for (std::size_t i = 0; i < discriminant.neutral.points.size(); ++i)
    if (const auto& p = discriminant.neutral.points[i]) {
      const auto used = std::find(discriminant.landmarks.begin(), discriminant.landmarks.end(), i);
      if (used != discriminant.landmarks.end())
        text += fmt::format("  <landmark index=\"{}\" x=\"{}\" y=\"{}\" weight=\"{}\"/>\n", i, p->x, p->y,
                            discriminant.weights[std::size_t(used - discriminant.landmarks.begin())]);
      else
        text += fmt::format("  <landmark index=\"{}\" x=\"{}\" y=\"{}\"/>\n", i, p->x, p->y);
    }
  const auto numbers = [](const std::vector<double>& values) {
    std::string text;
    for (std::size_t j = 0; j < values.size(); ++j) text += fmt::format("{}{}", j ? " " : "", values[j]);
    return text;
  };
  for (std::size_t k = 0; k < discriminant.labels.size(); ++k) {
    text += fmt::format("  <label name=\"{}\" pairs=\"{}\" offset=\"{}\">\n    <coefficients>{}</coefficients>\n",
                        detail::xml_escape(discriminant.labels[k]), discriminant.label_pairs[k], discriminant.offsets[k],
                        numbers(discriminant.coefficients[k]));
    if (k < discriminant.means.size())
      text += fmt::format("    <mean worst_unexplained=\"{}\">{}</mean>\n", discriminant.worst_unexplained[k],
                          numbers(discriminant.means[k]));
    text += "  </label>\n";
  }
  return text + "</discriminant>\n";
}

ExpressionDiscriminant parse_discriminant_xml(std::string_view text, const std::string& source) {
  const detail::XmlInput xml(text, source);
  const pugi::xml_node root = xml.root();
  if (std::string_view(root.name()) != "discriminant") xml.fail(root, "the root element must be <discriminant>");
  const auto count = [&](pugi::xml_node node, const char* attribute) {
    const int value = xml.integer(node, attribute);
    if (value < 0) xml.fail(node, fmt::format("{} must not be negative", attribute));
    return std::size_t(value);
  };
  ExpressionDiscriminant discriminant;
  discriminant.layout = std::string(xml.text(root, "layout"));
  discriminant.pairs = count(root, "pairs");
  discriminant.shrinkage = xml.number(root, "shrinkage");
  for (pugi::xml_node node : root.children("landmark")) {
    const int index = xml.integer(node, "index");
    if (index < 0 || index > 100000) xml.fail(node, "index out of range");
    if (discriminant.neutral.points.size() <= std::size_t(index)) discriminant.neutral.points.resize(std::size_t(index) + 1);
    if (discriminant.neutral.points[std::size_t(index)]) xml.fail(node, fmt::format("landmark {} is given twice", index));
    discriminant.neutral.points[std::size_t(index)] = Vec2{xml.number(node, "x"), xml.number(node, "y")};
    if (node.attribute("weight")) {
      discriminant.landmarks.push_back(std::size_t(index));
      discriminant.weights.push_back(xml.number(node, "weight"));
    }
  }
  const auto numbers_of = [&](pugi::xml_node node) {
    std::vector<double> numbers;
    for (const detail::Token& token : detail::tokenize(node.child_value(), " \t\r\n")) {
      const std::optional<double> value = detail::parse_double(token.text);
      if (!value) xml.fail(node, fmt::format("{} is not a number", detail::shown(token.text)));
      numbers.push_back(*value);
    }
    if (numbers.size() != 2 * discriminant.landmarks.size())
      xml.fail(node, fmt::format("{} numbers, expected {} (2 per weighted landmark)", numbers.size(),
                                 2 * discriminant.landmarks.size()));
    return numbers;
  };
  for (pugi::xml_node node : root.children("label")) {
    discriminant.labels.emplace_back(xml.text(node, "name"));
    discriminant.label_pairs.push_back(count(node, "pairs"));
    discriminant.offsets.push_back(xml.number(node, "offset"));
    // Version 1 holds the coefficients as the label's text; version 2 in <coefficients>, beside <mean>.
    const pugi::xml_node coefficients = node.child("coefficients");
    discriminant.coefficients.push_back(numbers_of(coefficients ? coefficients : node));
    if (const pugi::xml_node mean = node.child("mean")) {
      discriminant.means.push_back(numbers_of(mean));
      discriminant.worst_unexplained.push_back(xml.number(mean, "worst_unexplained"));
    }
  }
  if (!discriminant.means.empty() && discriminant.means.size() != discriminant.labels.size())
    xml.fail(root, "some labels have a <mean> and some do not");
  if (discriminant.labels.empty()) xml.fail(root, "no <label>");
  return discriminant;
}

}  // namespace fapkit

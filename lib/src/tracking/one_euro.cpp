#include "fapkit/tracking/one_euro.hpp"

#include <cmath>
#include <numbers>

namespace fapkit {
namespace {

// The smoothing factor of an exponential filter with this cutoff, sampled every dt seconds.
double smoothing(double cutoff, double dt) {
  const double tau = 1 / (2 * std::numbers::pi * cutoff);
  return 1 / (1 + tau / dt);
}

}  // namespace

double OneEuroFilter::operator()(double x, double t) {
  if (!previous_ || !(t > previous_->t)) {
    previous_ = State{x, 0, t};
    return x;
  }
  const double dt = t - previous_->t;
  const double a_d = smoothing(parameters_.derivative_cutoff, dt);
  const double derivative = previous_->derivative + a_d * ((x - previous_->x) / dt - previous_->derivative);
  const double a = smoothing(parameters_.min_cutoff + parameters_.beta * std::abs(derivative), dt);
  const double filtered = previous_->x + a * (x - previous_->x);
  previous_ = State{filtered, derivative, t};
  return filtered;
}

}  // namespace fapkit

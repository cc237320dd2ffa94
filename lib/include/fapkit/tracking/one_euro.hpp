#pragma once
// The One Euro filter (Casiez, Roussel and Vogel, CHI 2012): a first-order low-pass filter whose
// cutoff rises with the signal's speed, so that a still landmark stops jittering and a moving
// one does not lag. cutoff = min_cutoff + beta * |filtered derivative|; the derivative itself is
// low-passed at derivative_cutoff. Frequencies in hertz, times in seconds.
#include <optional>

namespace fapkit {

struct OneEuroParameters {
  double min_cutoff = 1.0;
  double beta = 0.0;
  double derivative_cutoff = 1.0;
};

class OneEuroFilter {
 public:
  explicit OneEuroFilter(OneEuroParameters parameters = {}) : parameters_(parameters) {}
  // The filtered value of x at time t. The first sample, a time not after the previous one, or a
  // reset() give x itself.
  double operator()(double x, double t);
  void reset() { previous_.reset(); }

 private:
  struct State {
    double x, derivative, t;
  };
  OneEuroParameters parameters_;
  std::optional<State> previous_;
};

}  // namespace fapkit

#include "fapkit/model/intensity.hpp"

#include <fmt/core.h>

#include <cmath>

#include "fapkit/core/error.hpp"

namespace fapkit {

void check_intensity(double intensity) {
  if (!std::isfinite(intensity)) throw InvalidArgument({}, fmt::format("intensity {} is not a finite number", intensity));
  if (intensity < 0)
    throw InvalidArgument({}, fmt::format("intensity {:g} is below 0: 0 is neutral, 1 the table, above 1 an "
                                          "exaggeration; a negative one would run the expression backwards "
                                          "through neutral",
                                          intensity));
}

}  // namespace fapkit

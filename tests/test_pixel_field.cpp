// pixel_field.hpp: the fold check's words, which the command line and the Python module share.
#include <limits>

#include "fapkit/pictures/pixel_field.hpp"
#include "support.hpp"

using namespace fapkit;

TEST_CASE("the fold-free range is said at the warp's intensity, or \"at any intensity\"") {
  FieldCheck check;
  check.fold_free_scale = std::numeric_limits<double>::infinity();
  CHECK(fold_free_range(check, 0.5) == "at any intensity");
  check.fold_free_scale = 0.917;
  CHECK(fold_free_range(check, 1) == "up to intensity 0.917");
  CHECK(fold_free_range(check, 0.5) == "up to intensity 0.459");
}

TEST_CASE("the fold refusal says where the field folds and how far it is fold-free") {
  FieldCheck check;
  check.min_jacobian = -0.25;
  check.worst = {120.4, 301.6};
  check.fold_free_scale = 0.917;
  CHECK(fold_refusal(check, 1) ==
        "the field folds the image (Jacobian determinant -0.250 at pixel 120, 302); this table on this face is "
        "fold-free up to intensity 0.917");
}

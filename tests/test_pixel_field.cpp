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
  // Just below the intensity the bound keeps the digits that show it below.
  check.fold_free_scale = 0.99977;
  CHECK(fold_free_range(check, 1) == "up to intensity 0.9998");
  CHECK(fold_free_range(check, 2) == "up to intensity 1.9995");
  check.fold_free_scale = 0.9999999;
  CHECK(fold_free_range(check, 1) == "up to intensity 0.9999999");
}

TEST_CASE("the fold refusal says where the field folds, why, and how far it is fold-free") {
  FieldCheck check;
  check.min_jacobian = -0.25;
  check.worst = {120.4, 301.6};
  check.resolution = 1.26;
  check.jump = 1.313;
  check.lattice_jacobian = -0.25;
  check.fold_free_scale = 0.917;
  CHECK(fold_refusal(check, 1) ==
        "the field folds the image (Jacobian determinant -0.250 at pixel 120, 302: the displacement changes by 1.31 px "
        "between samples 1.26 px apart); this table on this face is fold-free up to intensity 0.917");
  // Found between pixels where the lattice saw a squeeze, not a fold: the refusal says what it saw.
  check.resolution = 0.63;
  check.lattice_jacobian = 0.175;
  CHECK(fold_refusal(check, 1) ==
        "the field folds the image (Jacobian determinant -0.250 at pixel 120, 302: the displacement changes by 1.31 px "
        "between samples 0.63 px apart, a step the warp's lattice smooths to a determinant of 0.175); this table on "
        "this face is fold-free up to intensity 0.917");
}

TEST_CASE("a determinant just below 0 is said with its digits, never as -0.000") {
  // Seen on contempt on samples/face.png: "Jacobian determinant -0.000" for a field that folds.
  CHECK(determinant_text(0.41) == "0.410");
  CHECK(determinant_text(-0.25) == "-0.250");
  CHECK(determinant_text(0) == "0.000");
  CHECK(determinant_text(-0.000231) == "-0.00023");
  CHECK(determinant_text(0.0004) == "0.0004");
  FieldCheck check;
  check.min_jacobian = -0.000231;
  check.lattice_jacobian = 0.175;
  check.fold_free_scale = 0.99977;
  CHECK(fold_refusal(check, 1).starts_with("the field folds the image (Jacobian determinant -0.00023 at pixel"));
}

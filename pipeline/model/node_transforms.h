// Rest transforms of a model's node hierarchy as 4x4 matrices (column vectors: p' = M p), for
// the importers and the optimiser (bounds, a part's pivot in its node's frame).
#pragma once

#include <array>
#include <vector>

#include "pipeline/model/source_model.h"

namespace fvss::pipeline {

using Matrix4 = std::array<double, 16>;  // row-major

Matrix4 identity_matrix();
Matrix4 multiply(const Matrix4& a, const Matrix4& b);
// T(translation) * R(rotation) * S(scale), as formats/model.h composes a node.
Matrix4 node_matrix(const Vec3f& translation, const std::array<float, 4>& rotation, const Vec3f& scale);
std::array<double, 3> transform_point(const Matrix4& m, const std::array<double, 3>& p);
std::array<double, 3> transform_direction(const Matrix4& m, const std::array<double, 3>& d);
// Inverse of an affine matrix (precondition: invertible).
Matrix4 inverse_affine(const Matrix4& m);
// The largest factor by which the matrix stretches a length.
double max_scale(const Matrix4& m);

// Each node's transform to the model frame (parents before children, as the model orders them).
std::vector<Matrix4> world_matrices(const SourceModel& model);

// Centre and radius of a sphere around every vertex of the model in its frame.
struct Bounds {
  std::array<double, 3> centre{};
  double radius_m = 0;
};
Bounds model_bounds(const SourceModel& model);

}  // namespace fvss::pipeline

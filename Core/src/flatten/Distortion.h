#pragma once
/// @file Distortion.h
/// The quality measures of a flattening (private to Core): per triangle the singular values
/// σ₁ ≥ σ₂ of the Jacobian of its map f: 3D → 2D, per vertex the realized log scale factor.

#include "developability/flatten/Flatten.h"

namespace developability
{
namespace flatten
{

/// The map of one triangle from 3D to the layout.
struct TriangleMap
{
  double areaRatio = 1.0;      ///< area₂D / area₃D = σ₁σ₂, signed (≤ 0: flipped or degenerate)
  double quasiConformal = 1.0; ///< σ₁/σ₂; +∞ when flipped or degenerate
};

/// The map of face @p f of @p mesh to @p layout (per vertex).
TriangleMap measureTriangleMap(const TriangleMesh& mesh, const Eigen::MatrixX2d& layout, Index f);

/// Sets the distortion fields of @p result (quasiConformalDistortion, areaDistortion,
/// flippedTriangles, maxQuasiConformalDistortion, logConformalFactor and its mean and maximum)
/// from result.mesh and result.layout.
void measureDistortion(FlattenResult& result);

} // namespace flatten
} // namespace developability

#pragma once
/// @file Distortion.h
/// The quality measures of a flattening (private to Core): per triangle the singular values
/// σ₁ ≥ σ₂ of the Jacobian of its map f: 3D → 2D, per vertex the realized log scale factor.

#include "developability/flatten/Flatten.h"

namespace developability
{
namespace flatten
{

/// Sets the distortion fields of @p result (quasiConformalDistortion, areaDistortion,
/// flippedTriangles, maxQuasiConformalDistortion, logConformalFactor and its mean and maximum)
/// from result.mesh and result.layout.
void measureDistortion(FlattenResult& result);

} // namespace flatten
} // namespace developability

#pragma once
/// @file TrialLayout.h
/// The flattening of a mesh that should be one disk, with the counts that decide whether it is
/// usable (private to Core): crack gluing and the re-gluing of overlap splits try such meshes.

#include "developability/flatten/Flatten.h"
#include "developability/mesh/HalfedgeMesh.h"

#include <vector>

namespace developability
{
namespace flatten
{

/// The flattening of a mesh that should be one disk, with what decides whether it is usable.
struct TrialLayout
{
  Eigen::MatrixX2d positions;
  std::vector<Index> boundary; ///< counter-clockwise loop
  Index flippedTriangles = 0;
  Index boundaryCrossings = 0;
  double closingCorrection = 0.0;
  /// BoundaryMode::BoundaryLengths: the log scale factor u per vertex (0 on the boundary);
  /// otherwise empty.
  Eigen::VectorXd logScale;
};

/// Flattens @p mesh, whose connectivity is @p connectivity, as one piece. False when it is not one
/// disk or the solve fails (the mesh is then unusable, not an error: trials of gluing produce
/// such meshes).
bool flattenAsOnePiece(const TriangleMesh& mesh, const HalfedgeMesh& connectivity,
  BoundaryMode mode, TrialLayout& trial);

/// flattenAsOnePiece of a mesh whose connectivity is still to be built (false when it is not
/// manifold).
bool flattenAsOnePiece(const TriangleMesh& mesh, BoundaryMode mode, TrialLayout& trial);

} // namespace flatten
} // namespace developability

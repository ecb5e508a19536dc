#pragma once
/// @file LayoutChecks.h
/// Tests of a flat layout for Flatten (private to Core): flipped triangles and crossing boundary
/// segments (a piece overlapping itself).

#include "developability/mesh/TriangleMesh.h"

#include <utility>
#include <vector>

namespace developability
{
namespace flatten
{

/// Twice the signed area of (a, b, c).
double orientation(
  const Eigen::RowVector2d& a, const Eigen::RowVector2d& b, const Eigen::RowVector2d& c);

/// The pairs (s < t) of non-consecutive boundary segments of a piece (segment m runs from loop[m]
/// to loop[m+1]) that cross in the layout. None: the boundary is a simple curve up to closed-up
/// slits, so a flip-free layout does not overlap itself.
/// Segments are bucketed in a uniform grid of about one segment per cell.
std::vector<std::pair<Index, Index>> boundaryCrossings(
  const std::vector<Index>& loop, const Eigen::MatrixX2d& layout);

/// The faces of @p mesh whose triangle in @p positions (per vertex) does not have a positive
/// signed area.
Index countFlippedTriangles(const TriangleMesh& mesh, const Eigen::MatrixX2d& positions);

} // namespace flatten
} // namespace developability

#pragma once
/// @file PolygonTriangulation.h
/// Triangulation of mesh polygons that never drops one: every simple polygon of n corners becomes
/// n - 2 triangles in its own corner order, planar or not, convex or not.

#include "developability/mesh/TriangleMesh.h"

#include <array>
#include <vector>

namespace developability
{

/// How polygonTriangles() triangulated a polygon.
enum class PolygonTriangulationMethod
{
  Triangle, ///< it was one already
  EarClipping, ///< ear clipping on the polygon's best-fit plane
  Fan, ///< the plane's projection was no simple polygon: a fan from the corner whose diagonals
       ///< are shortest
};

/// The triangles of the polygon @p corners (indices into the rows of @p points, in order; at
/// least 3, no corner twice) as corners.size() - 2 triples of point indices, each in the order of
/// the polygon (so a consistently oriented polygon mesh gives a consistently oriented triangle
/// mesh). Ear clipping projects the polygon onto its best-fit plane (Newell's normal) and cuts
/// off, of the ears (convex corners whose triangle holds no other corner), the one with the
/// largest smallest angle; when no ear is left (a projection that crosses itself, or collinear
/// corners) the rest becomes a fan from the corner with the shortest total diagonal length.
/// @p method (may be null) receives how. Throws InvalidInputError for fewer than 3 corners, a
/// corner out of range or used twice.
std::vector<std::array<Index, 3>> polygonTriangles(const Eigen::MatrixX3d& points,
  const std::vector<Index>& corners, PolygonTriangulationMethod* method = nullptr);

} // namespace developability

#pragma once
/// @file BoundaryLoops.h
/// The outlines of the cutting pattern: the boundary edges of the layout's triangles, chained into
/// loops.

#include "developability/pattern/CuttingPattern.h"

#include <vector>

namespace developability
{
namespace pattern
{

/// A boundary edge of the layout: a triangle's directed edge tail → head whose reverse belongs
/// to no triangle.
struct BoundaryEdge
{
  long long tail = 0;
  long long head = 0;
  long long opposite = 0; ///< the third point of its triangle (the piece's side)
  int piece = 0;
  int loop = -1;
  int positionInLoop = -1;
  int partner = -1; ///< the boundary edge on the other side of the same 3D edge, or −1
  int run = -1;     ///< its seam run, or −1
};

/// The boundary edges of the layout, chained into loops (each loop: its edges in order).
std::vector<BoundaryEdge> boundaryEdges(
  const CuttingPatternInput& input, std::vector<std::vector<int>>& loops);

} // namespace pattern
} // namespace developability

#pragma once
/// @file SeamRuns.h
/// The seams of the cutting pattern: the two sides of every 3D edge cut open, grouped into runs
/// (maximal chains of paired boundary edges).

#include "pattern/BoundaryLoops.h"

#include "developability/pattern/CuttingPattern.h"

#include <vector>

namespace developability
{
namespace pattern
{

/// Pairs every boundary edge with the other side of its 3D edge (when exactly two boundary edges
/// join the same two original points) and groups paired edges into seam runs. Returns, per run,
/// its edges in loop order.
std::vector<std::vector<int>> seamRuns(const CuttingPatternInput& input,
  std::vector<BoundaryEdge>& edges, const std::vector<std::vector<int>>& loops);

} // namespace pattern
} // namespace developability

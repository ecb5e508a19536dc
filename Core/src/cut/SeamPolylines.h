#pragma once
/// @file SeamPolylines.h
/// The seam cut (§4.4) as polylines: its maximal paths between branch points, end points and
/// boundary vertices, and its closed loops without such points.

#include "cut/VertexAdjacency.h"

#include "developability/cut/SeamCut.h"
#include "developability/mesh/HalfedgeMesh.h"

#include <vector>

namespace developability
{
namespace cut
{

/// Sets result.cutEdges, seamLength, seams and seamLengths from the cut edges @p onCut of
/// @p connectivity, whose lengths are @p edgeLength (§4.4).
void extractSeamPolylines(const HalfedgeMesh& connectivity, const VertexAdjacency& adjacency,
  const std::vector<char>& onCut, const std::vector<double>& edgeLength,
  const std::vector<char>& isBoundary, SeamCutResult& result);

} // namespace cut
} // namespace developability

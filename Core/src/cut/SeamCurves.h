#pragma once
/// @file SeamCurves.h
/// Step 0 of the seam cut in Seams mode (SeamCut.h, CutMode::Seams): the one-edge-wide curves
/// along which the flow has gathered the curvature, between regions of at least a given area.

#include "cut/Punctures.h"

#include "developability/cut/SeamCut.h"
#include "developability/mesh/HalfedgeMesh.h"

#include <functional>
#include <vector>

namespace developability
{
namespace cut
{

/// Per edge of @p connectivity: on a seam curve. Candidates are the interior edges whose ends are
/// both curved (interior, |Ω| > options.angleDefectThreshold) or one curved and one on the
/// boundary. Their regions (faces joined across the other interior edges) smaller than
/// options.minimumPieceAreaFraction of their component's area are merged, smallest first, into
/// their largest neighbour (across the weakest candidate edge shared with it; strength: the
/// smaller |Ω| of its curved ends; ties by edge index), until none is left or it has no neighbour; candidates with the same region
/// on both sides are then dropped. Every kept edge separates two regions, so the kept edges form
/// closed curves or curves from boundary to boundary: each interior vertex on them has at least
/// two (SeamCut.h, step 0). @p shouldAbort (optional) is polled every few thousand merges; when
/// it returns true, OperationAborted is thrown.
std::vector<char> extractSeamCurves(const HalfedgeMesh& connectivity,
  const Eigen::VectorXd& faceArea, const Eigen::VectorXd& angleDefect,
  const MeshComponents& components, const SeamCutOptions& options,
  const std::function<bool()>& shouldAbort = {});

} // namespace cut
} // namespace developability

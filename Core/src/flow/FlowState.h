#pragma once
/// @file FlowState.h
/// The mesh the flow moves, on normalized coordinates, with the per-vertex and per-face data that
/// travel with it through subdivision and remeshing (private to Core).

#include "developability/flow/Remeshing.h"
#include "developability/mesh/TriangleMesh.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace developability
{

/// The mesh being flowed (normalized coordinates) with everything carried along with it.
struct FlowState
{
  TriangleMesh mesh;
  std::vector<char> fixed; ///< per vertex
  Eigen::MatrixX3d anchor; ///< fidelity targets f⁰ per vertex
  /// The start positions of the vertices remeshing collapsed away, each held by the displacement
  /// limit to the vertex it merged into (inheritedOwner, one per row).
  Eigen::MatrixX3d inheritedAnchor = Eigen::MatrixX3d(0, 3);
  std::vector<Index> inheritedOwner;
  std::vector<Index> vertexOrigin;
  std::vector<Index> faceOrigin;
  bool connectivityChanged = false;
};

/// One 4-1 subdivision of the state: midpoints get the midpoint of their parents' anchors, are
/// fixed when both parents are, and descend from their first parent; children from their parent
/// (old vertices keep their numbers, and so their inherited anchors).
void subdivideState(FlowState& state);

/// Applies remeshSmallAngles() to the state: vertices follow their source; a collapsed-away
/// vertex's anchor (and its inherited ones) pass to the vertex it merged into. Returns the
/// remeshing result's counts. @p shouldAbort (optional) is polled during the remeshing; an abort
/// throws OperationAborted and leaves the state unchanged.
RemeshingResult remeshState(FlowState& state, double minimumAngle,
  const std::function<bool()>& shouldAbort = {});

} // namespace developability

#pragma once
/// @file FlowState.h
/// The mesh the flow moves, on normalized coordinates, with the per-vertex and per-face data that
/// travel with it through subdivision and remeshing (private to Core).

#include "developability/flow/Remeshing.h"
#include "developability/mesh/TriangleMesh.h"

#include <Eigen/Core>

#include <vector>

namespace developability
{

/// The mesh being flowed (normalized coordinates) with everything carried along with it.
struct FlowState
{
  TriangleMesh mesh;
  std::vector<char> fixed; ///< per vertex
  Eigen::MatrixX3d anchor; ///< fidelity targets f⁰ per vertex
  std::vector<Index> vertexOrigin;
  std::vector<Index> faceOrigin;
  bool connectivityChanged = false;
};

/// One 4-1 subdivision of the state: midpoints get the midpoint of their parents' anchors, are
/// fixed when both parents are, and descend from their first parent; children from their parent.
void subdivideState(FlowState& state);

/// Applies remeshSmallAngles() to the state. Returns the remeshing result's counts.
RemeshingResult remeshState(FlowState& state, double minimumAngle);

} // namespace developability

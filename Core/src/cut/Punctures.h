#pragma once
/// @file Punctures.h
/// Where the seam cut (§4.4) starts: the connected components of the mesh and their boundaries,
/// the punctures (interior vertices of high energy or angle defect) and the sources of the
/// shortest-path forest (punctures, boundary vertices, one root per closed component without a
/// puncture).

#include "developability/cut/SeamCut.h"
#include "developability/mesh/HalfedgeMesh.h"

#include <cmath>
#include <vector>

namespace developability
{
namespace cut
{

/// The face-connected components, each named by its root face.
struct MeshComponents
{
  std::vector<Index> vertexComponent;     ///< per vertex its component, −1 if isolated
  std::vector<char> isBoundary;           ///< per vertex: on a boundary loop
  std::vector<char> componentHasBoundary; ///< indexed by face root
};

/// The vertices the cut graph grows from.
struct CutSources
{
  std::vector<char> isSource;   ///< per vertex: puncture, boundary vertex or root
  std::vector<Index> punctures; ///< ascending (SeamCutResult::punctures)
};

/// A curved vertex: in a component, not on its boundary, |Ω| (@p angleDefect) above
/// @p threshold (SeamCutOptions::angleDefectThreshold). Curved vertices are punctures, and the
/// seam curves run through them.
inline bool isCurvedVertex(const MeshComponents& components, const Eigen::VectorXd& angleDefect,
  double threshold, Index v)
{
  return components.vertexComponent[v] >= 0 && !components.isBoundary[v] &&
    std::abs(angleDefect[v]) > threshold;
}

/// The components of @p connectivity and which of their vertices lie on a boundary (§4.4).
MeshComponents findComponents(const HalfedgeMesh& connectivity);

/// The punctures (E_i > ε or |Ω_i| above the angle defect threshold, interior vertices only) and
/// the sources of the shortest-path forest (§4.4); @p angleDefect: Ω per vertex.
CutSources selectSources(const HalfedgeMesh& connectivity, const MeshComponents& components,
  const Eigen::VectorXd& vertexEnergy, const Eigen::VectorXd& angleDefect,
  const SeamCutOptions& options);

} // namespace cut
} // namespace developability

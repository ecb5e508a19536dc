#include "flatten/TrialLayout.h"
#include "flatten/Bff.h"
#include "flatten/LayoutChecks.h"
#include "flatten/Pieces.h"

#include "developability/Errors.h"
#include "developability/mesh/MeshGeometry.h"

#include <vector>

namespace developability
{
namespace flatten
{

bool flattenAsOnePiece(
  const TriangleMesh& mesh, const HalfedgeMesh& connectivity, BoundaryMode mode, TrialLayout& trial)
{
  try
  {
    const PieceSet set = findPieces(mesh, connectivity);
    if (set.pieces.size() != 1)
    {
      return false;
    }
    const FaceGeometry geometry = computeFaceGeometry(mesh.vertices, mesh.faces);
    trial.positions = Eigen::MatrixX2d::Zero(mesh.numberOfVertices(), 2);
    std::vector<Index> local(static_cast<size_t>(mesh.numberOfVertices()), -1);
    const bool lengths = mode == BoundaryMode::BoundaryLengths;
    trial.logScale = lengths ? Eigen::VectorXd::Zero(mesh.numberOfVertices()) : Eigen::VectorXd();
    trial.closingCorrection = flattenPiece(mesh, geometry, set.pieces[0], mode, local,
      trial.positions, lengths ? &trial.logScale : nullptr);
    if (!trial.positions.allFinite())
    {
      return false;
    }
    trial.boundary = set.pieces[0].boundary;
    trial.boundaryCrossings =
      static_cast<Index>(boundaryCrossings(trial.boundary, trial.positions).size());
    trial.flippedTriangles = countFlippedTriangles(mesh, trial.positions);
    return true;
  }
  catch (const InvalidInputError&)
  {
    return false; // not a disk
  }
  catch (const TopologyError&)
  {
    return false; // a broken piece
  }
  catch (const SolverError&)
  {
    return false;
  }
}

bool flattenAsOnePiece(const TriangleMesh& mesh, BoundaryMode mode, TrialLayout& trial)
{
  try
  {
    const HalfedgeMesh connectivity(mesh.faces, mesh.numberOfVertices());
    return flattenAsOnePiece(mesh, connectivity, mode, trial);
  }
  catch (const InvalidInputError&)
  {
    return false; // repeated index
  }
  catch (const TopologyError&)
  {
    return false; // non-manifold
  }
}

} // namespace flatten
} // namespace developability

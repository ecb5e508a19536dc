#include "developability/cut/SeamCut.h"
#include "cut/CutGraph.h"
#include "cut/CutPieces.h"
#include "cut/Punctures.h"
#include "cut/SeamPolylines.h"
#include "cut/VertexAdjacency.h"

#include "developability/Errors.h"
#include "developability/cut/MeshCut.h"
#include "developability/mesh/HalfedgeMesh.h"

#include <cmath>
#include <numeric>
#include <string>
#include <utility>

namespace developability
{
namespace
{

/// Throws InvalidInputError or TopologyError for input cutAlongSeams() rejects (§4.4).
void validateInput(const TriangleMesh& mesh, const Eigen::VectorXd& vertexEnergy,
  const Eigen::MatrixX3d& rulingDirection, const SeamCutOptions& options)
{
  MeshValidationReport report = validateTriangleMesh(mesh);
  report.zeroAreaFaces = 0; // a flowed mesh may carry a collapsed sliver; the cut does not care
  if (!report.isValid())
  {
    const std::string message = "invalid triangle mesh: " + report.describe();
    if (report.outOfRangeIndices || report.nonFiniteVertices || report.repeatedIndexFaces ||
      report.outOfScaleFaces)
    {
      throw InvalidInputError(message);
    }
    throw TopologyError(message);
  }
  if (vertexEnergy.size() != mesh.numberOfVertices())
  {
    throw InvalidInputError("vertexEnergy has " + std::to_string(vertexEnergy.size()) +
      " entries for " + std::to_string(mesh.numberOfVertices()) + " vertices");
  }
  if (!vertexEnergy.allFinite())
  {
    throw InvalidInputError("vertexEnergy has NaN or Inf entries");
  }
  if (rulingDirection.rows() != 0 && rulingDirection.rows() != mesh.numberOfVertices())
  {
    throw InvalidInputError("rulingDirection has " + std::to_string(rulingDirection.rows()) +
      " rows for " + std::to_string(mesh.numberOfVertices()) + " vertices");
  }
  if (!rulingDirection.allFinite())
  {
    throw InvalidInputError("rulingDirection has NaN or Inf entries");
  }
  if (!std::isfinite(options.energyThreshold) || options.energyThreshold < 0.0)
  {
    throw InvalidInputError("energyThreshold must be finite and non-negative");
  }
  if (std::isnan(options.angleDefectThreshold) || options.angleDefectThreshold < 0.0)
  {
    throw InvalidInputError("angleDefectThreshold must be non-negative");
  }
  if (!std::isfinite(options.lengthWeight) || !std::isfinite(options.rulingWeight) ||
    options.lengthWeight < 0.0 || options.rulingWeight < 0.0 ||
    options.lengthWeight + options.rulingWeight <= 0.0)
  {
    throw InvalidInputError(
      "lengthWeight and rulingWeight must be finite, non-negative and not both zero");
  }
}

} // namespace

SeamCutResult cutAlongSeams(const TriangleMesh& mesh, const Eigen::VectorXd& vertexEnergy,
  const Eigen::MatrixX3d& rulingDirection, const SeamCutOptions& options)
{
  validateInput(mesh, vertexEnergy, rulingDirection, options);
  SeamCutResult result;
  const Index nV = mesh.numberOfVertices();
  const Index nF = mesh.numberOfFaces();
  if (nF == 0)
  {
    result.mesh = mesh;
    result.originalVertex.resize(static_cast<size_t>(nV));
    std::iota(result.originalVertex.begin(), result.originalVertex.end(), 0);
    return result;
  }
  const HalfedgeMesh connectivity(mesh.faces, nV);
  const cut::VertexAdjacency adjacency = cut::buildVertexAdjacency(connectivity);

  // Steps 1–4 (SeamCut.h): the cut graph through the punctures, the boundaries and the handles.
  const cut::EdgeWeights weights =
    cut::computeEdgeWeights(mesh, connectivity, rulingDirection, options);
  const cut::MeshComponents components = cut::findComponents(connectivity);
  cut::CutSources sources =
    cut::selectSources(mesh, connectivity, components, vertexEnergy, options);
  result.punctures = std::move(sources.punctures);
  const cut::ShortestPathForest forest =
    cut::shortestPathForest(connectivity, adjacency, weights.weight, sources.isSource);
  std::vector<char> onCut = cut::treeCotreeCut(connectivity, forest, weights.weight);
  cut::completeSmallCuts(
    connectivity, adjacency, weights.weight, components, sources.isSource, onCut);

  // Step 5: the cut vertices duplicated once per wedge, the pieces numbered and checked.
  EdgeCutResult edgeCut = cutAlongEdges(mesh, connectivity, onCut);
  result.mesh = std::move(edgeCut.mesh);
  result.originalVertex = std::move(edgeCut.originalVertex);
  cut::numberPieces(connectivity, onCut, result);
  cut::checkPiecesAreDisks(result);

  // The cut as polylines.
  cut::extractSeamPolylines(
    connectivity, adjacency, onCut, weights.length, components.isBoundary, result);
  return result;
}

} // namespace developability

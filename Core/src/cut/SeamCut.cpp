#include "developability/cut/SeamCut.h"
#include "cut/CutGraph.h"
#include "cut/CutPieces.h"
#include "cut/Punctures.h"
#include "cut/SeamCurves.h"
#include "cut/SeamPolylines.h"
#include "cut/VertexAdjacency.h"

#include "developability/Errors.h"
#include "developability/cut/MeshCut.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"

#include <algorithm>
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
  if (options.cutMode != CutMode::Seams && options.cutMode != CutMode::Punctures)
  {
    throw InvalidInputError("cutMode must be Seams or Punctures");
  }
  if (!(options.minimumPieceAreaFraction >= 0.0 && options.minimumPieceAreaFraction <= 1.0))
  {
    throw InvalidInputError("minimumPieceAreaFraction must lie in [0, 1]");
  }
  if (!std::isfinite(options.lengthWeight) || !std::isfinite(options.rulingWeight) ||
    options.lengthWeight < 0.0 || options.rulingWeight < 0.0 ||
    options.lengthWeight + options.rulingWeight <= 0.0)
  {
    throw InvalidInputError(
      "lengthWeight and rulingWeight must be finite, non-negative and not both zero");
  }
}

/// Σ|Ω_v| per piece over the input vertices on neither the cut nor the boundary.
std::vector<double> computePieceCurvature(const HalfedgeMesh& connectivity,
  const std::vector<char>& onCut, const Eigen::VectorXd& angleDefect, const SeamCutResult& result)
{
  const Index nV = connectivity.numberOfVertices();
  std::vector<char> onCutOrBoundary(static_cast<size_t>(nV), 0);
  for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
  {
    if (onCut[e] || connectivity.isBoundaryEdge(e))
    {
      onCutOrBoundary[connectivity.tail(2 * e)] = 1;
      onCutOrBoundary[connectivity.head(2 * e)] = 1;
    }
  }
  std::vector<double> curvature(static_cast<size_t>(result.numberOfPieces), 0.0);
  for (Index v = 0; v < nV; ++v)
  {
    const Index h = connectivity.vertexHalfedge(v);
    if (h >= 0 && !onCutOrBoundary[v])
    {
      curvature[result.patchId[connectivity.face(h)]] += std::abs(angleDefect[v]);
    }
  }
  return curvature;
}

} // namespace

SeamCutResult cutAlongSeams(const TriangleMesh& mesh, const Eigen::VectorXd& vertexEnergy,
  const Eigen::MatrixX3d& rulingDirection, const SeamCutOptions& options, const Progress& progress)
{
  // Between the stages: the progress, then the abort.
  const auto checkpoint = [&progress](double fraction)
  {
    progress.reportFraction(fraction);
    if (progress.abortRequested())
    {
      throw OperationAborted("aborted while cutting");
    }
  };
  checkpoint(0.0);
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
  checkpoint(0.05);
  const HalfedgeMesh connectivity(mesh.faces, nV);
  const cut::VertexAdjacency adjacency = cut::buildVertexAdjacency(connectivity);
  checkpoint(0.15);

  const FaceGeometry geometry = computeFaceGeometry(mesh.vertices, mesh.faces);
  const Eigen::VectorXd angleDefect = computeAngleDefects(geometry, buildVertexStars(connectivity));
  const cut::MeshComponents components = cut::findComponents(connectivity);
  checkpoint(0.25);

  // Step 0 (Seams mode): the seam curves, cut in full.
  std::vector<char> seamCurves(static_cast<size_t>(connectivity.numberOfEdges()), 0);
  if (options.cutMode == CutMode::Seams)
  {
    seamCurves =
      cut::extractSeamCurves(
        connectivity, geometry.areas, angleDefect, components, options, progress.shouldAbort);
    for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
    {
      if (seamCurves[e])
      {
        const Index a = connectivity.tail(2 * e), b = connectivity.head(2 * e);
        result.seamCurveEdges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
    // Folds: an interior edge across which the surface folds back onto itself is cut as well (a
    // fold no sheet can make inside a piece); like a seam curve, in full with both ends sources.
    for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
    {
      if (!seamCurves[e] && !connectivity.isBoundaryEdge(e) &&
        geometry.normals.row(connectivity.face(2 * e))
            .dot(geometry.normals.row(connectivity.face(2 * e + 1))) < foldNormalCosine)
      {
        seamCurves[e] = 1;
        ++result.foldEdges;
      }
    }
  }

  checkpoint(0.4);
  // Steps 1–4 (SeamCut.h): the cut graph through the punctures, the seam curves, the boundaries
  // and the handles. Every vertex of a seam curve is curved or on the boundary, so a source.
  const cut::EdgeWeights weights =
    cut::computeEdgeWeights(mesh, connectivity, rulingDirection, options);
  cut::CutSources sources =
    cut::selectSources(connectivity, components, vertexEnergy, angleDefect, options);
  for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
  {
    if (seamCurves[e]) // a seam curve's ends are sources already (curved or boundary), a fold's not
    {
      sources.isSource[connectivity.tail(2 * e)] = 1;
      sources.isSource[connectivity.head(2 * e)] = 1;
    }
  }
  result.punctures = std::move(sources.punctures);
  checkpoint(0.5);
  const cut::ShortestPathForest forest =
    cut::shortestPathForest(connectivity, adjacency, weights.weight, sources.isSource);
  checkpoint(0.6);
  std::vector<char> onCut = cut::treeCotreeCut(connectivity, forest, weights.weight, seamCurves);
  checkpoint(0.7);
  cut::completeSmallCuts(
    connectivity, adjacency, weights.weight, components, sources.isSource, onCut);
  checkpoint(0.75);

  // Step 5: the cut vertices duplicated once per wedge, the pieces numbered and checked.
  EdgeCutResult edgeCut = cutAlongEdges(mesh, connectivity, onCut);
  result.mesh = std::move(edgeCut.mesh);
  result.originalVertex = std::move(edgeCut.originalVertex);
  checkpoint(0.85);
  cut::numberPieces(connectivity, onCut, result);
  cut::checkPiecesAreDisks(result);
  result.pieceCurvature = computePieceCurvature(connectivity, onCut, angleDefect, result);

  checkpoint(0.95);
  // The cut as polylines.
  cut::extractSeamPolylines(
    connectivity, adjacency, onCut, weights.length, components.isBoundary, result);
  progress.reportFraction(1.0);
  return result;
}

} // namespace developability

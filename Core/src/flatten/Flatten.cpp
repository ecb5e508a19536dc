#include "developability/flatten/Flatten.h"
#include "flatten/CrackGluing.h"
#include "flatten/Distortion.h"
#include "flatten/OverlapSplitting.h"
#include "flatten/Packing.h"
#include "flatten/PieceMerging.h"
#include "flatten/Pieces.h"

#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"

#ifdef _OPENMP
#include <omp.h>
#else
inline int omp_get_thread_num() { return 0; }
#endif

#include <algorithm>
#include <atomic>
#include <functional>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

namespace developability
{
namespace flatten
{
namespace
{

/// Throws InvalidInputError (or TopologyError) for an invalid @p input, invalid @p options or a
/// @p pointIdentity of the wrong size.
void checkInput(
  const TriangleMesh& input, const FlattenOptions& options, const std::vector<Index>& pointIdentity)
{
  requireValidTriangleMesh(input);
  if (!std::isfinite(options.pieceMargin) || options.pieceMargin < 0.0)
  {
    throw InvalidInputError("pieceMargin must be finite and non-negative");
  }
  if (options.maximumOverlapSplits < 0)
  {
    throw InvalidInputError("maximumOverlapSplits must be non-negative");
  }
  if (!std::isfinite(options.crackTolerance) || options.crackTolerance < 0.0)
  {
    throw InvalidInputError("crackTolerance must be finite and non-negative");
  }
  if (!std::isfinite(options.distortionTolerance) || options.distortionTolerance < 0.0)
  {
    throw InvalidInputError("distortionTolerance must be finite and non-negative");
  }
  if (!std::isfinite(options.mergeDistortionBudget) || options.mergeDistortionBudget < 0.0)
  {
    throw InvalidInputError("mergeDistortionBudget must be finite and non-negative");
  }
  if (options.maximumDistortionSlits < 0)
  {
    throw InvalidInputError("maximumDistortionSlits must be non-negative");
  }
  if (options.boundaryMode != BoundaryMode::BoundaryLengths &&
    options.boundaryMode != BoundaryMode::BoundaryAngles)
  {
    throw InvalidInputError("unknown boundaryMode");
  }
  if (!pointIdentity.empty() &&
    static_cast<Index>(pointIdentity.size()) != input.numberOfVertices())
  {
    throw InvalidInputError("pointIdentity has " + std::to_string(pointIdentity.size()) +
      " entries for " + std::to_string(input.numberOfVertices()) + " vertices");
  }
}

/// The input with its cracks glued (§4.4, FlattenOptions::glueCracks; @p identity: per input
/// vertex, the 3D point it is a copy of), or as it is; the glued edges and their length into
/// @p result.
GluedMesh glueInput(const TriangleMesh& input, const FlattenOptions& options,
  const std::vector<Index>& identity, FlattenResult& result)
{
  GluedMesh gluedInput;
  if (options.glueCracks)
  {
    gluedInput = glueCracks(input, identity, options);
    result.gluedCrackEdges = gluedInput.edges;
    result.gluedCrackLength = gluedInput.length;
  }
  else
  {
    gluedInput.mesh = input;
    gluedInput.inputVertex = result.originalVertex;
  }
  return gluedInput;
}

/// Every piece of @p inputSet as a mesh of its own (into @p parts), flattened by BFF, split where
/// it overlaps itself and re-glued (steps 1–5).
std::vector<PieceOutcome> flattenEachPiece(const TriangleMesh& mesh, const PieceSet& inputSet,
  const GluedMesh& gluedInput, const FlattenOptions& options, std::vector<Submesh>& parts,
  const Progress& progress)
{
  const Index numberOfInputPieces = static_cast<Index>(inputSet.pieces.size());
  parts.resize(static_cast<size_t>(numberOfInputPieces));
  std::vector<PieceOutcome> outcomes(static_cast<size_t>(numberOfInputPieces));
  // The caller's callbacks run on its own thread only (the first of a parallel region); the
  // other threads see their answer through this flag.
  std::atomic<bool> abortRequested{ false };
  std::atomic<Index> done{ 0 };
  const std::function<bool()> aborted = [&]()
  {
    if (omp_get_thread_num() == 0 && progress.abortRequested())
    {
      abortRequested = true;
    }
    return abortRequested.load();
  };
  forEachPiece(inputSet,
    [&](Index p)
    {
      if (aborted())
      {
        throw OperationAborted("aborted while flattening");
      }
      parts[p] = extractSubmesh(mesh, inputSet.pieces[p].faces);
      const bool known =
        options.glueCracks && p < static_cast<Index>(gluedInput.cornerLayouts.size());
      outcomes[p] = splitAndFlatten(parts[p].mesh, options,
        known ? gluedInput.cornerLayouts[p] : Eigen::MatrixX2d(),
        known ? gluedInput.closingCorrections[p] : 0.0, aborted);
      const Index finished = ++done;
      if (omp_get_thread_num() == 0)
      {
        progress.reportFraction(0.1 + 0.8 * finished / std::max<Index>(1, numberOfInputPieces));
      }
    });
  progress.reportFraction(0.9);
  return outcomes;
}

/// The vertices of @p result: the copies made by every piece's outcome, ordered by the (glued)
/// vertex they copy, then by their order in the piece (isolated vertices kept), with their
/// layout; returns per piece and vertex of its outcome the vertex of @p result.
std::vector<std::vector<Index>> assembleVertices(const TriangleMesh& mesh,
  const HalfedgeMesh& gluedConnectivity, const std::vector<Submesh>& parts,
  const std::vector<PieceOutcome>& outcomes, FlattenResult& result)
{
  const Index numberOfInputPieces = static_cast<Index>(outcomes.size());
  struct VertexKey
  {
    Index copied, piece, local;
  };
  std::vector<VertexKey> keys;
  for (Index p = 0; p < numberOfInputPieces; ++p)
  {
    for (Index w = 0; w < outcomes[p].mesh.numberOfVertices(); ++w)
    {
      keys.push_back({ parts[p].vertexOf[outcomes[p].originalVertex[w]], p, w });
    }
  }
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    if (gluedConnectivity.isIsolatedVertex(v))
    {
      keys.push_back({ v, -1, 0 });
    }
  }
  std::sort(keys.begin(), keys.end(),
    [](const VertexKey& a, const VertexKey& b)
    { return a.copied != b.copied ? a.copied < b.copied : a.local < b.local; });
  const Index nVertices = static_cast<Index>(keys.size());
  result.mesh.vertices.resize(nVertices, 3);
  result.mesh.faces.resize(mesh.numberOfFaces(), 3);
  result.originalVertex.resize(static_cast<size_t>(nVertices));
  result.layout = Eigen::MatrixX2d::Zero(nVertices, 2);
  std::vector<std::vector<Index>> globalOf(static_cast<size_t>(numberOfInputPieces));
  for (Index p = 0; p < numberOfInputPieces; ++p)
  {
    globalOf[p].resize(static_cast<size_t>(outcomes[p].mesh.numberOfVertices()));
  }
  for (Index k = 0; k < nVertices; ++k)
  {
    result.mesh.vertices.row(k) = mesh.vertices.row(keys[k].copied);
    result.originalVertex[k] = keys[k].copied;
    if (keys[k].piece >= 0)
    {
      globalOf[keys[k].piece][keys[k].local] = k;
      result.layout.row(k) = outcomes[keys[k].piece].layout.row(keys[k].local);
    }
  }
  return globalOf;
}

/// The faces of @p result (face f = face f) and its pieces: the parts of all outcomes, numbered
/// by their smallest face, with their closing corrections, crossings and the split counts;
/// returns per piece and part of its outcome the piece of @p result.
std::vector<std::vector<Index>> assembleParts(const PieceSet& inputSet,
  const std::vector<PieceOutcome>& outcomes, const std::vector<std::vector<Index>>& globalOf,
  FlattenResult& result)
{
  const Index numberOfInputPieces = static_cast<Index>(outcomes.size());
  struct PartKey
  {
    Index smallestFace, piece, part;
  };
  std::vector<PartKey> partKeys;
  for (Index p = 0; p < numberOfInputPieces; ++p)
  {
    const PieceOutcome& outcome = outcomes[p];
    for (Index i = 0; i < outcome.mesh.numberOfFaces(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        result.mesh.faces(inputSet.pieces[p].faces[i], c) = globalOf[p][outcome.mesh.faces(i, c)];
      }
    }
    for (Index q = 0; q < static_cast<Index>(outcome.set.pieces.size()); ++q)
    {
      partKeys.push_back({ inputSet.pieces[p].faces[outcome.set.pieces[q].faces.front()], p, q });
    }
    result.overlapSplits += outcome.overlapSplits;
    result.regluedSplits += outcome.regluedSplits;
    result.distortionSlits += outcome.distortionSlits;
  }
  std::sort(partKeys.begin(), partKeys.end(),
    [](const PartKey& a, const PartKey& b) { return a.smallestFace < b.smallestFace; });
  std::vector<std::vector<Index>> numberOf(static_cast<size_t>(numberOfInputPieces));
  for (Index p = 0; p < numberOfInputPieces; ++p)
  {
    numberOf[p].resize(outcomes[p].set.pieces.size());
  }
  result.numberOfPieces = static_cast<Index>(partKeys.size());
  result.closingCorrection.resize(partKeys.size());
  result.boundaryCrossings.resize(partKeys.size());
  for (Index k = 0; k < result.numberOfPieces; ++k)
  {
    const PieceOutcome& outcome = outcomes[partKeys[k].piece];
    numberOf[partKeys[k].piece][partKeys[k].part] = k;
    result.closingCorrection[k] = outcome.closingCorrection[partKeys[k].part];
    result.boundaryCrossings[k] = static_cast<Index>(outcome.crossings[partKeys[k].part].size());
    result.overlappingPieces += result.boundaryCrossings[k] > 0 ? 1 : 0;
  }
  return numberOf;
}

/// result.patchId from the parts' numbers @p numberOf.
void assignPatches(const PieceSet& inputSet, const std::vector<PieceOutcome>& outcomes,
  const std::vector<std::vector<Index>>& numberOf, Index numberOfFaces, FlattenResult& result)
{
  const Index numberOfInputPieces = static_cast<Index>(outcomes.size());
  result.patchId.resize(static_cast<size_t>(numberOfFaces));
  for (Index p = 0; p < numberOfInputPieces; ++p)
  {
    for (Index i = 0; i < outcomes[p].mesh.numberOfFaces(); ++i)
    {
      result.patchId[inputSet.pieces[p].faces[i]] = numberOf[p][outcomes[p].set.patchId[i]];
    }
  }
}

/// Per vertex of @p result its piece (−1: isolated).
std::vector<Index> pieceOfEachVertex(const FlattenResult& result)
{
  std::vector<Index> pieceOfVertex(static_cast<size_t>(result.mesh.numberOfVertices()), -1);
  for (Index f = 0; f < result.mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      pieceOfVertex[result.mesh.faces(f, c)] = result.patchId[f];
    }
  }
  return pieceOfVertex;
}

} // namespace
} // namespace flatten

FlattenResult flattenPieces(const TriangleMesh& input, const FlattenOptions& options,
  const std::vector<Index>& pointIdentity, const Progress& progress)
{
  const auto stopIfAborted = [&progress]()
  {
    if (progress.abortRequested())
    {
      throw OperationAborted("aborted while flattening");
    }
  };
  using namespace flatten;
  checkInput(input, options, pointIdentity);
  FlattenResult result;
  result.mesh = input;
  result.originalVertex.resize(static_cast<size_t>(input.numberOfVertices()));
  std::iota(result.originalVertex.begin(), result.originalVertex.end(), 0);
  if (input.numberOfFaces() == 0)
  {
    result.layout = Eigen::MatrixX2d::Zero(input.numberOfVertices(), 2);
    result.logConformalFactor = Eigen::VectorXd::Zero(input.numberOfVertices());
    return result;
  }

  // Per input vertex, the 3D point it is a copy of.
  const std::vector<Index> identity =
    pointIdentity.empty() ? mergeCoincidentVertices(input).inputToOutput : pointIdentity;
  // Crack gluing first; everything after works on the glued mesh.
  stopIfAborted();
  const GluedMesh gluedInput = glueInput(input, options, identity, result);
  stopIfAborted();
  const TriangleMesh& mesh = gluedInput.mesh;
  result.mesh = mesh;
  result.originalVertex.resize(static_cast<size_t>(mesh.numberOfVertices()));
  std::iota(result.originalVertex.begin(), result.originalVertex.end(), 0);

  // Every piece on its own: flattening, overlap splitting and re-gluing.
  const HalfedgeMesh gluedConnectivity(mesh.faces, mesh.numberOfVertices());
  const PieceSet inputSet = findPieces(mesh, gluedConnectivity);
  std::vector<Submesh> parts;
  const std::vector<PieceOutcome> outcomes =
    flattenEachPiece(mesh, inputSet, gluedInput, options, parts, progress);
  stopIfAborted();

  // Assembled: vertices ordered by the (glued) vertex they copy, then by their order in the
  // piece (isolated vertices kept); face f = face f; parts numbered by their smallest face.
  const std::vector<std::vector<Index>> globalOf =
    assembleVertices(mesh, gluedConnectivity, parts, outcomes, result);
  const std::vector<std::vector<Index>> numberOf =
    assembleParts(inputSet, outcomes, globalOf, result);
  assignPatches(inputSet, outcomes, numberOf, mesh.numberOfFaces(), result);

  for (Index& v : result.originalVertex)
  {
    v = gluedInput.inputVertex[v];
  }
  stopIfAborted();
  if (options.mergePieces)
  {
    result.mergedPieces = mergeNeighbouringPieces(identity, options.distortionTolerance,
      options.mergeDistortionBudget, options.boundaryMode, result);
  }

  measureDistortion(result);
  packPieces(pieceOfEachVertex(result), result.numberOfPieces, options.pieceMargin, result.layout);
  return result;
}

} // namespace developability

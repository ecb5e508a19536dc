#include "developability/Errors.h"
#include "flatten/OverlapSplitting.h"
#include "flatten/Bff.h"
#include "flatten/DistortionSlits.h"
#include "flatten/InteriorPaths.h"
#include "flatten/LayoutChecks.h"
#include "flatten/TrialLayout.h"
#include "mesh/DisjointSets.h"

#include "developability/cut/MeshCut.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

namespace developability
{
namespace flatten
{
namespace
{

/// The halfedges (into @p path) of a path that splits @p piece so that boundary segments @p
/// crossing.first and @p crossing.second end up in different pieces: the shortest interior path
/// from the middle vertex of the shorter boundary arc between the two segments (or, failing that,
/// the nearest vertex of that arc with such a path) to the other arc. Returns false when there is
/// none.
bool findSeparatingPath(const TriangleMesh& mesh, const HalfedgeMesh& connectivity,
  const Piece& piece, std::pair<Index, Index> crossing, std::vector<Index>& loopPosition,
  std::vector<Index>& path)
{
  const std::vector<Index>& loop = piece.boundary;
  const Index n = static_cast<Index>(loop.size());
  const Index s = crossing.first, t = crossing.second;
  for (Index m = 0; m < n; ++m)
  {
    loopPosition[loop[m]] = m;
  }
  // Arc A: positions s+1 … t; arc B: t+1 … s (cyclically).
  const Index lengthA = t - s, lengthB = n - lengthA;
  const bool fromA = lengthA <= lengthB;
  const Index first = fromA ? s + 1 : t + 1, count = fromA ? lengthA : lengthB;
  const auto inOtherArc = [&](Index position)
  {
    const bool inA = position > s && position <= t;
    return fromA ? !inA : inA;
  };
  bool found = false;
  const Index middle = (count - 1) / 2;
  for (Index k = 0; k < count && !found; ++k)
  {
    // middle, middle+1, middle−1, middle+2, …
    const Index offset = middle + ((k % 2 == 1) ? (k + 1) / 2 : -(k / 2));
    if (offset < 0 || offset >= count)
    {
      continue;
    }
    // Shortest in 3D length, ending on the other arc.
    found = cheapestPathToBoundary(
      connectivity, loop[(first + offset) % n],
      [&](Index v, Index u) { return (mesh.vertices.row(u) - mesh.vertices.row(v)).norm(); },
      [&](Index u) { return inOtherArc(loopPosition[u]); }, path);
  }
  for (Index m = 0; m < n; ++m)
  {
    loopPosition[loop[m]] = -1;
  }
  return found;
}

/// The crossing to resolve first: the one whose shorter boundary arc is longest (it separates
/// the largest overlapping regions).
std::pair<Index, Index> widestCrossing(
  const std::vector<std::pair<Index, Index>>& crossings, Index loopLength)
{
  std::pair<Index, Index> best = crossings.front();
  Index bestArc = -1;
  for (const auto& crossing : crossings)
  {
    const Index gap = crossing.second - crossing.first;
    const Index arc = std::min(gap, loopLength - gap);
    if (arc > bestArc)
    {
      bestArc = arc;
      best = crossing;
    }
  }
  return best;
}

/// Overlap splitting of one piece in progress: the piece (mesh), the splits so far as edges of
/// it, and the current mesh, cut along all of them, with the layout of its parts (result).
struct PieceSplitter
{
  PieceSplitter(const TriangleMesh& piece, const FlattenOptions& flattenOptions,
    const Eigen::MatrixX2d& initialCornerLayout, double initialClosingCorrection);

  /// The connectivity of result.mesh.
  const HalfedgeMesh& currentConnectivity() const
  {
    return cutConnectivity ? *cutConnectivity : inputConnectivity;
  }
  /// The input edge that halfedge h of the cut mesh copies (the faces are numbered alike).
  Index inputEdgeOf(const HalfedgeMesh& cut, Index h) const;
  /// result.mesh := the input cut along splitEdges.
  void recut();
  /// Flattens every part of result.mesh into result.layout. A part none of whose faces changed
  /// (changedFace) since the last call keeps its layout, kept per face corner (the vertex numbers
  /// change with every cut).
  void flattenAll();
  /// While the piece (one part, before any split) flattens with a mean |log scale| above
  /// options.distortionTolerance, slit it from its interior vertex of largest |log scale| to the
  /// boundary along the most curved path and flatten it again, in rounds of 1, 2, 4, … slits
  /// (one flattening per round); a round that does not lower the mean, or flips a triangle, is
  /// undone, tried again as a single slit, and a single slit that fails ends the slitting.
  void relieveDistortion();
  /// Cuts up to @p wanted slits for the layout's @p scale (3D areas from @p geometry), one after
  /// the other into result.mesh: the first from the interior vertex of largest |log scale|, each
  /// next from the worst vertex outside the regions the slits before it relieve
  /// (markRelievedRegion) while it is at least half as bad as the first. Returns how many.
  Index cutDistortionSlits(const FaceGeometry& geometry, const PieceScale& scale, Index wanted);
  /// While a piece overlaps itself, split it between two crossing boundary segments.
  void splitOverlaps();
  /// Re-glue: undo each split, smallest pieces first, whose merged piece flattens without a
  /// crossing or a flipped triangle (splits are found greedily and some turn out unnecessary once
  /// the pieces around them are separate). Each trial flattens only the merged piece.
  void reglueSplits();

  /// Asked before every slit and split; true throws OperationAborted.
  std::function<bool()> aborted;
  void stopIfAborted() const
  {
    if (aborted && aborted())
    {
      throw OperationAborted("aborted while flattening");
    }
  }

  const TriangleMesh& mesh;
  const FlattenOptions& options;
  PieceOutcome result;
  // The splits are kept as edges of the input, and the current mesh is always the input cut
  // along all of them (cutting along paths one after the other or all at once is the same).
  const HalfedgeMesh inputConnectivity;
  std::optional<HalfedgeMesh> cutConnectivity; // of result.mesh once it has been cut
  std::vector<char> splitEdges;
  std::vector<std::vector<Index>> paths; // the input edges of each split
  const Index nF;
  std::vector<char> changedFace;
  Eigen::MatrixX2d cornerLayout;
  std::vector<double> closingOfFace;
};

PieceSplitter::PieceSplitter(const TriangleMesh& piece, const FlattenOptions& flattenOptions,
  const Eigen::MatrixX2d& initialCornerLayout, double initialClosingCorrection)
  : mesh(piece)
  , options(flattenOptions)
  , inputConnectivity(piece.faces, piece.numberOfVertices())
  , splitEdges(static_cast<size_t>(inputConnectivity.numberOfEdges()), 0)
  , nF(piece.numberOfFaces())
  , changedFace(static_cast<size_t>(nF), 1)
  , cornerLayout(3 * nF, 2)
  , closingOfFace(static_cast<size_t>(nF), 0.0)
{
  result.mesh = mesh;
  result.originalVertex.resize(static_cast<size_t>(mesh.numberOfVertices()));
  std::iota(result.originalVertex.begin(), result.originalVertex.end(), 0);
  if (initialCornerLayout.rows() == 3 * nF && nF > 0)
  {
    cornerLayout = initialCornerLayout;
    std::fill(changedFace.begin(), changedFace.end(), 0);
    std::fill(closingOfFace.begin(), closingOfFace.end(), initialClosingCorrection);
  }
}

Index PieceSplitter::inputEdgeOf(const HalfedgeMesh& cut, Index h) const
{
  const Index inside = cut.isBoundaryHalfedge(h) ? cut.twin(h) : h;
  const Index tail = result.originalVertex[cut.tail(inside)];
  Index g = inputConnectivity.faceHalfedge(cut.face(inside));
  while (inputConnectivity.tail(g) != tail)
  {
    g = inputConnectivity.next(g);
  }
  return inputConnectivity.edge(g);
}

void PieceSplitter::recut()
{
  EdgeCutResult cut = cutAlongEdges(mesh, inputConnectivity, splitEdges);
  result.mesh = std::move(cut.mesh);
  result.originalVertex = std::move(cut.originalVertex);
  cutConnectivity.emplace(result.mesh.faces, result.mesh.numberOfVertices());
}

void PieceSplitter::flattenAll()
{
  PieceSet& set = result.set;
  std::vector<std::vector<std::pair<Index, Index>>>& crossings = result.crossings;
  const TriangleMesh& current = result.mesh;
  const Index nV = current.numberOfVertices();
  set = findPieces(current, currentConnectivity());
  std::optional<FaceGeometry> geometry; // computed for the first piece that changed
  const Index numberOfPieces = static_cast<Index>(set.pieces.size());
  result.layout = Eigen::MatrixX2d::Zero(nV, 2);
  result.closingCorrection.assign(static_cast<size_t>(numberOfPieces), 0.0);
  std::vector<Index> local(static_cast<size_t>(nV), -1);
  crossings.assign(static_cast<size_t>(numberOfPieces), {});
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    const std::vector<Index>& faces = set.pieces[p].faces;
    const bool changed =
      std::any_of(faces.begin(), faces.end(), [&](Index f) { return changedFace[f] != 0; });
    if (changed)
    {
      if (!geometry)
      {
        geometry = computeFaceGeometry(current.vertices, current.faces);
      }
      result.closingCorrection[p] =
        flattenPiece(current, *geometry, set.pieces[p], options.boundaryMode, local, result.layout);
    }
    else
    {
      for (const Index f : faces)
      {
        for (int c = 0; c < 3; ++c)
        {
          result.layout.row(current.faces(f, c)) = cornerLayout.row(3 * f + c);
        }
      }
      result.closingCorrection[p] = closingOfFace[faces.front()];
    }
    crossings[p] = boundaryCrossings(set.pieces[p].boundary, result.layout);
    for (const Index f : faces)
    {
      for (int c = 0; c < 3; ++c)
      {
        cornerLayout.row(3 * f + c) = result.layout.row(current.faces(f, c));
      }
      closingOfFace[f] = result.closingCorrection[p];
      changedFace[f] = 0;
    }
  }
}

Index PieceSplitter::cutDistortionSlits(
  const FaceGeometry& geometry, const PieceScale& scale, Index wanted)
{
  // The scale and the relieved regions by vertex of the unslit piece: every slit renumbers.
  const Index nV = mesh.numberOfVertices();
  std::vector<double> absLogScale(static_cast<size_t>(nV), 0.0);
  for (Index v = 0; v < result.mesh.numberOfVertices(); ++v)
  {
    double& value = absLogScale[result.originalVertex[v]];
    value = std::max(value, std::abs(scale.logScale[v]));
  }
  std::vector<char> relieved(static_cast<size_t>(nV), 0);
  double firstWorst = 0.0;
  Index cut = 0;
  while (cut < wanted)
  {
    const HalfedgeMesh& connectivity = currentConnectivity();
    const Index source =
      worstScaleVertex(connectivity, result.originalVertex, absLogScale, relieved);
    if (source < 0)
    {
      break;
    }
    const double worst = absLogScale[result.originalVertex[source]];
    if (cut == 0)
    {
      firstWorst = worst;
    }
    else if (worst < 0.5 * firstWorst)
    {
      break; // the rest is mild: let the next flattening decide
    }
    const Eigen::VectorXd angleDefect =
      computeAngleDefects(geometry, buildVertexStars(connectivity));
    std::vector<Index> path;
    if (!findDistortionSlit(result.mesh, connectivity, source, angleDefect, path))
    {
      break;
    }
    if (cut + 1 < wanted)
    {
      markRelievedRegion(result.mesh, connectivity, path, result.originalVertex, relieved);
    }
    for (const Index h : path)
    {
      splitEdges[inputEdgeOf(connectivity, h)] = 1;
    }
    recut(); // the next slit may end on this one
    ++cut;
  }
  return cut;
}

void PieceSplitter::relieveDistortion()
{
  if (!(options.distortionTolerance > 0.0))
  {
    return;
  }
  // Slits duplicate vertices but move none: face f keeps its 3D geometry throughout.
  const FaceGeometry geometry = computeFaceGeometry(mesh.vertices, mesh.faces);
  // Rounds of 1, 2, 4, … slits, each round one flattening; a round of several slits that does
  // not help is tried again with one slit.
  Index slitsPerRound = 1;
  while (result.distortionSlits < options.maximumDistortionSlits && result.set.pieces.size() == 1)
  {
    stopIfAborted();
    const PieceScale before =
      measurePieceScale(result.mesh, geometry, result.set.pieces.front(), result.layout);
    if (before.meanAbs <= options.distortionTolerance)
    {
      return;
    }
    // The state to return to when the round does not help.
    const PieceOutcome savedResult = result;
    const std::optional<HalfedgeMesh> savedConnectivity = cutConnectivity;
    const std::vector<char> savedSplitEdges = splitEdges;
    const Eigen::MatrixX2d savedCornerLayout = cornerLayout;
    const std::vector<double> savedClosing = closingOfFace;
    const Index slits = cutDistortionSlits(geometry, before,
      std::min<Index>(slitsPerRound, options.maximumDistortionSlits - result.distortionSlits));
    bool better = slits > 0;
    if (better)
    {
      std::fill(changedFace.begin(), changedFace.end(), 1);
      flattenAll();
      better = result.set.pieces.size() == 1;
    }
    if (better)
    {
      const PieceScale after =
        measurePieceScale(result.mesh, geometry, result.set.pieces.front(), result.layout);
      better = after.meanAbs < before.meanAbs &&
        countFlippedTriangles(result.mesh, result.layout) == 0;
    }
    if (!better)
    {
      result = savedResult;
      cutConnectivity = savedConnectivity;
      splitEdges = savedSplitEdges;
      cornerLayout = savedCornerLayout;
      closingOfFace = savedClosing;
      std::fill(changedFace.begin(), changedFace.end(), 0);
      if (slits > 1)
      {
        slitsPerRound = 1;
        continue;
      }
      return;
    }
    result.distortionSlits += slits;
    slitsPerRound *= 2;
  }
}

void PieceSplitter::splitOverlaps()
{
  const PieceSet& set = result.set;
  const std::vector<std::vector<std::pair<Index, Index>>>& crossings = result.crossings;
  while (options.resolveOverlaps && result.overlapSplits < options.maximumOverlapSplits)
  {
    stopIfAborted();
    const TriangleMesh& current = result.mesh;
    const HalfedgeMesh& connectivity = currentConnectivity();
    std::vector<Index> loopPosition(static_cast<size_t>(current.numberOfVertices()), -1);
    Index splits = 0;
    for (Index p = 0; p < static_cast<Index>(set.pieces.size()) &&
         result.overlapSplits + splits < options.maximumOverlapSplits;
         ++p)
    {
      std::vector<Index> path;
      if (crossings[p].empty() ||
        !findSeparatingPath(current, connectivity, set.pieces[p],
          widestCrossing(crossings[p], static_cast<Index>(set.pieces[p].boundary.size())),
          loopPosition, path))
      {
        continue;
      }
      for (const Index f : set.pieces[p].faces)
      {
        changedFace[f] = 1;
      }
      std::vector<Index> edges;
      for (const Index h : path)
      {
        const Index e = inputEdgeOf(connectivity, h);
        splitEdges[e] = 1;
        edges.push_back(e);
      }
      paths.push_back(std::move(edges));
      ++splits;
    }
    if (splits == 0)
    {
      break;
    }
    result.overlapSplits += splits;
    recut();
    flattenAll();
  }
}

void PieceSplitter::reglueSplits()
{
  if (paths.empty())
  {
    return;
  }
  const PieceSet& set = result.set;
  const Index numberOfPieces = static_cast<Index>(set.pieces.size());
  DisjointSets groups(numberOfPieces);
  std::vector<std::vector<Index>> groupFaces(static_cast<size_t>(numberOfPieces));
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    groupFaces[p] = set.pieces[p].faces;
  }
  const std::vector<Index> patchAtSplit = set.patchId;
  // The pieces (groups) along both sides of a split: removing it glues all of them together.
  const auto sides = [&](const std::vector<Index>& edges)
  {
    std::vector<Index> found;
    for (const Index e : edges)
    {
      found.push_back(groups.find(patchAtSplit[inputConnectivity.face(2 * e)]));
      found.push_back(groups.find(patchAtSplit[inputConnectivity.face(2 * e + 1)]));
    }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    return found;
  };
  std::vector<size_t> order(paths.size());
  std::iota(order.begin(), order.end(), 0);
  const auto smallestSide = [&](size_t k)
  {
    size_t smallest = std::numeric_limits<size_t>::max();
    for (const Index g : sides(paths[k]))
    {
      smallest = std::min(smallest, groupFaces[g].size());
    }
    return smallest;
  };
  std::stable_sort(order.begin(), order.end(),
    [&](size_t a, size_t b) { return smallestSide(a) < smallestSide(b); });
  for (const size_t k : order)
  {
    const std::vector<Index> glued = sides(paths[k]);
    if (glued.size() < 2)
    {
      continue; // already one piece: gluing would not give a disk
    }
    for (const Index e : paths[k])
    {
      splitEdges[e] = 0;
    }
    const EdgeCutResult trial = cutAlongEdges(mesh, inputConnectivity, splitEdges);
    // The merged piece on its own.
    std::vector<Index> mergedFaces;
    for (const Index g : glued)
    {
      mergedFaces.insert(mergedFaces.end(), groupFaces[g].begin(), groupFaces[g].end());
    }
    TrialLayout layout;
    const bool accepted = flattenAsOnePiece(extractSubmesh(trial.mesh, mergedFaces).mesh,
                            options.boundaryMode, layout) &&
      layout.boundaryCrossings == 0 && layout.flippedTriangles == 0;
    if (accepted)
    {
      ++result.regluedSplits;
      for (const Index f : mergedFaces)
      {
        changedFace[f] = 1;
      }
      for (const Index g : glued)
      {
        groups.unite(glued.front(), g);
        groupFaces[g].clear();
      }
      groupFaces[groups.find(glued.front())] = std::move(mergedFaces);
    }
    else
    {
      for (const Index e : paths[k])
      {
        splitEdges[e] = 1;
      }
    }
  }
  if (result.regluedSplits > 0)
  {
    result.overlapSplits -= result.regluedSplits; // the splits kept
    recut();
    flattenAll();
  }
}

} // namespace

PieceOutcome splitAndFlatten(const TriangleMesh& mesh, const FlattenOptions& options,
  const Eigen::MatrixX2d& initialCornerLayout, double initialClosingCorrection,
  const std::function<bool()>& aborted)
{
  PieceSplitter splitter(mesh, options, initialCornerLayout, initialClosingCorrection);
  splitter.aborted = aborted;
  splitter.flattenAll();
  splitter.relieveDistortion();
  splitter.splitOverlaps();
  splitter.reglueSplits();
  return std::move(splitter.result);
}

} // namespace flatten
} // namespace developability

#include "flatten/OverlapSplitting.h"
#include "developability/Errors.h"
#include "flatten/Bff.h"
#include "flatten/DistortionSlits.h"
#include "flatten/InteriorPaths.h"
#include "flatten/LayoutChecks.h"
#include "flatten/OrderedHash.h"
#include "flatten/TrialLayout.h"
#include "mesh/DisjointSets.h"

#include "developability/cut/MeshCut.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

namespace developability
{
namespace flatten
{
namespace
{

/// The shorter of the two boundary arcs between crossing boundary segments s < t of a loop of
/// n vertices: arc A holds the positions s+1 … t, arc B t+1 … s (cyclically).
struct ShortArc
{
  ShortArc(std::pair<Index, Index> crossing, Index loopLength)
    : s(crossing.first)
    , t(crossing.second)
    , fromA(t - s <= loopLength - (t - s))
    , first(fromA ? s + 1 : t + 1)
    , count(fromA ? t - s : loopLength - (t - s))
  {
  }
  bool contains(Index position) const
  {
    const bool inA = position > s && position <= t;
    return fromA ? inA : !inA;
  }
  Index s, t;
  bool fromA;
  Index first, count;
};

/// The halfedges (into @p path) of a path that splits @p piece so that the two boundary segments
/// around @p arc end up in different pieces: the shortest interior path from the middle vertex
/// of the arc (or, failing that, the nearest vertex of it with such a path) to the rest of the
/// boundary or to an interior vertex @p onEarlierPath marks (a split found before it in the same
/// pass, which it must not cross). @p loopPosition: each boundary vertex's position in the
/// piece's loop. Returns false when there is none.
bool findSeparatingPath(const TriangleMesh& mesh, const HalfedgeMesh& connectivity,
  const Piece& piece, const ShortArc& arc, const std::vector<Index>& loopPosition,
  const std::vector<char>& onEarlierPath, std::vector<Index>& path)
{
  const std::vector<Index>& loop = piece.boundary;
  const Index n = static_cast<Index>(loop.size());
  bool found = false;
  const Index middle = (arc.count - 1) / 2;
  for (Index k = 0; k < arc.count && !found; ++k)
  {
    // middle, middle+1, middle−1, middle+2, …
    const Index offset = middle + ((k % 2 == 1) ? (k + 1) / 2 : -(k / 2));
    if (offset < 0 || offset >= arc.count)
    {
      continue;
    }
    // Shortest in 3D length.
    found = cheapestPathToEnd(
      connectivity, loop[(arc.first + offset) % n],
      [&](Index v, Index u) { return (mesh.vertices.row(u) - mesh.vertices.row(v)).norm(); },
      [&](Index u) { return !arc.contains(loopPosition[u]); },
      [&](Index u) { return onEarlierPath[u] != 0; }, path);
  }
  return found;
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
  /// boundary along the most curved path and flatten it again, in rounds of 1, 3, 9, … slits
  /// (one flattening per round); a round that does not lower the mean, or flips a triangle, is
  /// undone, tried again as a single slit, and a single slit that fails ends the slitting.
  void relieveDistortion();
  /// Cuts up to @p wanted slits for the layout's @p scale (3D areas from @p geometry) into
  /// result.mesh: the first from the interior vertex of largest |log scale|, each next from the
  /// worst vertex outside the regions the slits before it relieve (markRelievedRegion) while it
  /// is at least half as bad as the first, and ending on the boundary or on a slit before it.
  /// Returns how many.
  Index cutDistortionSlits(const FaceGeometry& geometry, const PieceScale& scale, Index wanted);
  /// While a piece overlaps itself, split it between its crossing boundary segments: every
  /// crossing of every piece in one pass, then one flattening of the parts.
  void splitOverlaps();
  /// Re-glue: undo each split, smallest pieces first, whose merged piece flattens without a
  /// crossing or a flipped triangle (splits are found greedily and some turn out unnecessary once
  /// the pieces around them are separate). Each trial flattens only the merged piece; a merged
  /// piece (with the cuts inside it) already found overlapping, by a split pass or a trial, is
  /// not tried.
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
  /// A piece of the input cut along splitEdges, by its faces (@p ascendingFaces), the cut edges
  /// inside it and a hash of both (a collision could only keep a split that re-gluing would have
  /// undone).
  using PieceKey = std::tuple<size_t, size_t, std::uint64_t>;
  PieceKey pieceKey(const std::vector<Index>& ascendingFaces);

  std::vector<std::vector<Index>> paths; // the input edges of each split
  // The pieces the split passes found overlapping themselves and the merged pieces re-gluing
  // rejected (sorted from the end of the passes on).
  std::vector<PieceKey> overlappingPieces;
  std::vector<char> inPiece; // per face, scratch of pieceKey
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

PieceSplitter::PieceKey PieceSplitter::pieceKey(const std::vector<Index>& ascendingFaces)
{
  inPiece.resize(static_cast<size_t>(nF), 0);
  OrderedHash hash;
  for (const Index f : ascendingFaces)
  {
    inPiece[f] = 1;
    hash.add(static_cast<std::uint64_t>(f));
  }
  std::vector<Index> cutInside;
  for (const Index f : ascendingFaces)
  {
    Index h = inputConnectivity.faceHalfedge(f);
    for (int c = 0; c < 3; ++c, h = inputConnectivity.next(h))
    {
      const Index e = inputConnectivity.edge(h);
      const Index other = inputConnectivity.face(inputConnectivity.twin(h));
      if (splitEdges[e] != 0 && other > f && inPiece[other] != 0)
      {
        cutInside.push_back(e);
      }
    }
  }
  for (const Index f : ascendingFaces)
  {
    inPiece[f] = 0;
  }
  std::sort(cutInside.begin(), cutInside.end());
  for (const Index e : cutInside)
  {
    hash.add(static_cast<std::uint64_t>(e));
  }
  return { ascendingFaces.size(), cutInside.size(), hash.value() };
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
  // The round's slits are found on the mesh as it is and cut at the end: each next one may end
  // on one before it (onEarlierSlit) but not cross it.
  const HalfedgeMesh& connectivity = currentConnectivity();
  const Eigen::VectorXd angleDefect = computeAngleDefects(geometry, buildVertexStars(connectivity));
  // The scale and the relieved regions by vertex of the unslit piece.
  const Index nV = mesh.numberOfVertices();
  std::vector<double> absLogScale(static_cast<size_t>(nV), 0.0);
  for (Index v = 0; v < result.mesh.numberOfVertices(); ++v)
  {
    double& value = absLogScale[result.originalVertex[v]];
    value = std::max(value, std::abs(scale.logScale[v]));
  }
  std::vector<char> relieved(static_cast<size_t>(nV), 0);
  std::vector<char> onEarlierSlit(static_cast<size_t>(result.mesh.numberOfVertices()), 0);
  double firstWorst = 0.0;
  Index cut = 0;
  while (cut < wanted)
  {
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
    std::vector<Index> path;
    if (!findDistortionSlit(result.mesh, connectivity, source, angleDefect, onEarlierSlit, path))
    {
      break;
    }
    if (cut + 1 < wanted)
    {
      markRelievedRegion(
        result.mesh, connectivity, path, onEarlierSlit, result.originalVertex, relieved);
    }
    for (const Index h : path)
    {
      splitEdges[inputEdgeOf(connectivity, h)] = 1;
      for (const Index v : { connectivity.tail(h), connectivity.head(h) })
      {
        onEarlierSlit[v] = connectivity.isBoundaryVertex(v) ? 0 : 1;
      }
    }
    ++cut;
  }
  if (cut > 0)
  {
    recut();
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
  // Rounds of 1, 3, 9, … slits, each round one flattening; a round of several slits that does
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
    slitsPerRound *= 3;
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
    std::vector<char> onEarlierPath(static_cast<size_t>(current.numberOfVertices()), 0);
    Index splits = 0;
    for (Index p = 0; p < static_cast<Index>(set.pieces.size()); ++p)
    {
      if (!crossings[p].empty())
      {
        overlappingPieces.push_back(pieceKey(set.pieces[p].faces));
      }
    }
    for (Index p = 0; p < static_cast<Index>(set.pieces.size()) &&
         result.overlapSplits + splits < options.maximumOverlapSplits;
         ++p)
    {
      if (crossings[p].empty())
      {
        continue;
      }
      const std::vector<Index>& loop = set.pieces[p].boundary;
      const Index n = static_cast<Index>(loop.size());
      for (Index m = 0; m < n; ++m)
      {
        loopPosition[loop[m]] = m;
      }
      // Every crossing of the piece in one pass, the widest (longest shorter arc: it separates
      // the largest overlapping regions) first. A split ends on the boundary or on a split before
      // it and crosses none, so each one separates the two sides of its arc; a crossing whose
      // arc holds an end of a split before it is separated already.
      std::vector<ShortArc> arcs;
      for (const auto& crossing : crossings[p])
      {
        arcs.emplace_back(crossing, n);
      }
      std::stable_sort(arcs.begin(), arcs.end(),
        [](const ShortArc& a, const ShortArc& b) { return a.count > b.count; });
      std::vector<Index> endPositions; // on the loop, of the splits so far
      std::vector<Index> marked;       // interior vertices of the splits so far
      for (const ShortArc& arc : arcs)
      {
        if (result.overlapSplits + splits >= options.maximumOverlapSplits)
        {
          break;
        }
        if (std::any_of(endPositions.begin(), endPositions.end(),
              [&](Index position) { return arc.contains(position); }))
        {
          continue;
        }
        std::vector<Index> path;
        if (!findSeparatingPath(
              current, connectivity, set.pieces[p], arc, loopPosition, onEarlierPath, path))
        {
          continue;
        }
        std::vector<Index> edges;
        for (const Index h : path)
        {
          const Index e = inputEdgeOf(connectivity, h);
          splitEdges[e] = 1;
          edges.push_back(e);
          for (const Index v : { connectivity.tail(h), connectivity.head(h) })
          {
            if (connectivity.isBoundaryVertex(v))
            {
              endPositions.push_back(loopPosition[v]);
            }
            else if (onEarlierPath[v] == 0)
            {
              onEarlierPath[v] = 1;
              marked.push_back(v);
            }
          }
        }
        paths.push_back(std::move(edges));
        ++splits;
      }
      if (!endPositions.empty())
      {
        for (const Index f : set.pieces[p].faces)
        {
          changedFace[f] = 1;
        }
      }
      for (const Index v : marked)
      {
        onEarlierPath[v] = 0;
      }
      for (Index m = 0; m < n; ++m)
      {
        loopPosition[loop[m]] = -1;
      }
    }
    if (splits == 0)
    {
      break;
    }
    result.overlapSplits += splits;
    recut();
    flattenAll();
  }
  std::sort(overlappingPieces.begin(), overlappingPieces.end());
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
    // The merged piece on its own; not tried when it is a piece the split passes found
    // overlapping itself, or one a trial before found overlapping or flipped.
    std::vector<Index> mergedFaces;
    for (const Index g : glued)
    {
      mergedFaces.insert(mergedFaces.end(), groupFaces[g].begin(), groupFaces[g].end());
    }
    for (const Index e : paths[k])
    {
      splitEdges[e] = 0;
    }
    std::vector<Index> sortedFaces = mergedFaces;
    std::sort(sortedFaces.begin(), sortedFaces.end());
    const PieceKey key = pieceKey(sortedFaces);
    const auto known = std::lower_bound(overlappingPieces.begin(), overlappingPieces.end(), key);
    bool accepted = false;
    if (known == overlappingPieces.end() || *known != key)
    {
      const EdgeCutResult trial = cutAlongEdges(mesh, inputConnectivity, splitEdges);
      TrialLayout layout;
      accepted = flattenAsOnePiece(
                   extractSubmesh(trial.mesh, mergedFaces).mesh, options.boundaryMode, layout) &&
        layout.boundaryCrossings == 0 && layout.flippedTriangles == 0;
      if (!accepted)
      {
        overlappingPieces.insert(known, key);
      }
    }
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

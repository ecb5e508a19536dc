#include "flatten/CrackGluing.h"
#include "flatten/CrackZipper.h"
#include "flatten/Pieces.h"
#include "flatten/TrialLayout.h"
#include "mesh/DisjointSets.h"

#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <exception>
#include <numeric>
#include <utility>
#include <vector>

namespace developability
{
namespace flatten
{
namespace
{

/// What crack gluing did to one piece.
struct PieceGluing
{
  std::vector<Index> mergedInto; ///< per submesh vertex: the submesh vertex it became
  Index edges = 0;
  double length = 0.0;
  /// The layout of the glued piece per face corner (row 3f + c), when it was flattened (no
  /// crack tip at all: not flattened, 0 rows), and its closing correction.
  Eigen::MatrixX2d cornerLayout;
  double closingCorrection = 0.0;
};

/// Whether the boundary of @p piece has a crack tip: a vertex whose two boundary neighbours are
/// different copies of one point (no flattening is needed to know there is nothing to glue).
bool hasCrackTip(const HalfedgeMesh& connectivity, const std::vector<Index>& identity)
{
  for (Index h = 0; h < connectivity.numberOfHalfedges(); ++h)
  {
    if (connectivity.isBoundaryHalfedge(h))
    {
      const Index before = connectivity.tail(h);
      const Index after = connectivity.head(connectivity.next(h));
      if (before != after && identity[before] == identity[after])
      {
        return true;
      }
    }
  }
  return false;
}

/// Crack gluing of one piece so far: the piece with the cracks zipped until now (current), its
/// layout and the copies merged.
struct ZippedPiece
{
  explicit ZippedPiece(const TriangleMesh& piece)
    : merged(piece.numberOfVertices())
    , current(piece)
  {
  }
  PieceGluing gluing;
  DisjointSets merged; ///< the smaller vertex represents
  TriangleMesh current;
  TrialLayout layout;
};

/// The mesh with the pairs of @p cracks merged into the current one.
TriangleMesh zipCracks(const TriangleMesh& current, const std::vector<Crack>& cracks, Index nV)
{
  std::vector<Index> into(static_cast<size_t>(nV));
  std::iota(into.begin(), into.end(), 0);
  for (const Crack& crack : cracks)
  {
    for (const auto& [kept, gone] : crack.pairs)
    {
      into[gone] = kept;
    }
  }
  TriangleMesh glued = current;
  for (Index f = 0; f < glued.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      glued.faces(f, c) = into[glued.faces(f, c)];
    }
  }
  return glued;
}

/// Accepts @p cracks when the zipped mesh is a disk that flattens with no more flips and
/// crossings than now.
bool tryToGlue(ZippedPiece& state, const std::vector<Crack>& cracks, Index nV, BoundaryMode mode)
{
  TriangleMesh glued = zipCracks(state.current, cracks, nV);
  TrialLayout trial;
  if (!flattenAsOnePiece(glued, mode, trial) ||
    trial.flippedTriangles > state.layout.flippedTriangles ||
    trial.boundaryCrossings > state.layout.boundaryCrossings)
  {
    return false;
  }
  state.current = std::move(glued);
  state.layout = std::move(trial);
  for (const Crack& crack : cracks)
  {
    for (const auto& [kept, gone] : crack.pairs)
    {
      state.merged.unite(kept, gone);
    }
    state.gluing.edges += static_cast<Index>(crack.pairs.size());
    state.gluing.length += crack.length;
  }
  return true;
}

/// Glues @p cracks when the whole piece, zipped, flattens with no more flips and crossings than
/// now; else each half in turn, down to single cracks. Marks every crack left open in
/// @p failedTip; returns whether any was glued.
bool glueVerified(ZippedPiece& state, const std::vector<Crack>& cracks, Index nV,
  BoundaryMode mode, std::vector<char>& failedTip)
{
  if (cracks.empty())
  {
    return false;
  }
  if (tryToGlue(state, cracks, nV, mode))
  {
    return true;
  }
  if (cracks.size() == 1)
  {
    failedTip[cracks.front().tip] = 1;
    return false;
  }
  const auto middle = cracks.begin() + static_cast<std::ptrdiff_t>(cracks.size() / 2);
  const bool first =
    glueVerified(state, std::vector<Crack>(cracks.begin(), middle), nV, mode, failedTip);
  const bool second =
    glueVerified(state, std::vector<Crack>(middle, cracks.end()), nV, mode, failedTip);
  return first || second;
}

/// The unit normal of the face on the boundary edge between @p u and @p v of @p current (whose
/// connectivity is @p connectivity); zero when there is none.
Eigen::Vector3d boundaryEdgeNormal(
  const TriangleMesh& current, const HalfedgeMesh& connectivity, Index u, Index v)
{
  const Index start = connectivity.vertexHalfedge(u);
  if (start < 0)
  {
    return Eigen::Vector3d::Zero();
  }
  Index h = start;
  do
  {
    for (const Index g : { h, connectivity.twin(h) })
    {
      if (!connectivity.isBoundaryHalfedge(g) &&
        ((connectivity.tail(g) == u && connectivity.head(g) == v) ||
          (connectivity.tail(g) == v && connectivity.head(g) == u)))
      {
        const Eigen::Vector3i t = current.faces.row(connectivity.face(g));
        const Eigen::Vector3d p0 = current.vertices.row(t[0]);
        const Eigen::Vector3d n =
          (Eigen::Vector3d(current.vertices.row(t[1])) - p0)
            .cross(Eigen::Vector3d(current.vertices.row(t[2])) - p0);
        return n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
      }
    }
    if (connectivity.isBoundaryHalfedge(h))
    {
      break;
    }
    h = connectivity.rotateCounterClockwise(h);
  } while (h != start);
  return Eigen::Vector3d::Zero();
}

/// The cracks of the current boundary loop, each zipped from its tip while the two copies of a
/// pair lie within crackTolerance × the 3D length of the seam edge they end of each other, and
/// the two faces the glued edge would join do not fold onto each other (unit normals with
/// N·N < −0.9, more than about 154°: a fold no sheet can make inside a piece).
std::vector<Crack> findCracks(const ZippedPiece& state, const std::vector<Index>& identity,
  const std::vector<char>& failedTip, std::vector<char>& claimed, double crackTolerance)
{
  const TriangleMesh& current = state.current;
  const TrialLayout& layout = state.layout;
  const HalfedgeMesh connectivity(current.faces, current.numberOfVertices());
  // Find the cracks: tips of the boundary loop whose two neighbours are copies of one point,
  // zipped outwards while the copies lie on each other in the layout.
  const std::vector<Index>& loop = layout.boundary;
  const Index n = static_cast<Index>(loop.size());
  std::fill(claimed.begin(), claimed.end(), 0);
  std::vector<Crack> cracks;
  Index remaining = n; // boundary length left after zipping the cracks found so far
  for (Index t = 0; t < n; ++t)
  {
    const Index tip = loop[t];
    if (failedTip[tip] || claimed[tip])
    {
      continue;
    }
    Crack crack;
    crack.tip = tip;
    Index previous = tip;
    for (Index k = 1; remaining - 2 * (k) >= 3; ++k)
    {
      const Index a = loop[(t + n - k) % n], b = loop[(t + k) % n];
      if (a == b || identity[a] != identity[b] || claimed[a] || claimed[b])
      {
        break;
      }
      const double edge = (current.vertices.row(a) - current.vertices.row(previous)).norm();
      if ((layout.positions.row(a) - layout.positions.row(b)).norm() > crackTolerance * edge)
      {
        break;
      }
      if (boundaryEdgeNormal(current, connectivity, previous, a)
            .dot(boundaryEdgeNormal(current, connectivity, previous, b)) < foldNormalCosine)
      {
        break; // gluing would make a fold inside the piece
      }
      crack.pairs.emplace_back(std::min(a, b), std::max(a, b));
      crack.length += edge;
      previous = a;
    }
    if (crack.pairs.empty())
    {
      continue;
    }
    claimed[tip] = 1;
    for (const auto& [kept, gone] : crack.pairs)
    {
      claimed[kept] = claimed[gone] = 1;
    }
    remaining -= 2 * static_cast<Index>(crack.pairs.size());
    cracks.push_back(std::move(crack));
  }
  return cracks;
}

/// What gluing made of the piece: per vertex the vertex it became, and the last layout per face
/// corner with its closing correction.
PieceGluing finishGluing(ZippedPiece& state, Index nV)
{
  PieceGluing& gluing = state.gluing;
  const TriangleMesh& current = state.current;
  const TrialLayout& layout = state.layout;
  gluing.mergedInto.resize(static_cast<size_t>(nV));
  for (Index v = 0; v < nV; ++v)
  {
    gluing.mergedInto[v] = state.merged.find(v);
  }
  gluing.cornerLayout.resize(3 * current.numberOfFaces(), 2);
  for (Index f = 0; f < current.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      gluing.cornerLayout.row(3 * f + c) = layout.positions.row(current.faces(f, c));
    }
  }
  gluing.closingCorrection = layout.closingCorrection;
  return std::move(gluing);
}

/// Crack gluing of one disk (FlattenOptions::glueCracks). @p identity: per vertex, the 3D point
/// it is a copy of.
PieceGluing glueCracksOfPiece(
  const TriangleMesh& piece, const std::vector<Index>& identity, const FlattenOptions& options)
{
  const Index nV = piece.numberOfVertices();
  ZippedPiece state(piece);
  bool flattened = false;
  try
  {
    const HalfedgeMesh connectivity(piece.faces, nV);
    flattened = hasCrackTip(connectivity, identity) &&
      flattenAsOnePiece(state.current, connectivity, options.boundaryMode, state.layout);
  }
  catch (const std::exception&)
  {
    // not a manifold piece: nothing to glue (findPieces has reported it already)
  }
  if (!flattened)
  {
    state.gluing.mergedInto.resize(static_cast<size_t>(nV));
    std::iota(state.gluing.mergedInto.begin(), state.gluing.mergedInto.end(), 0);
    return std::move(state.gluing);
  }
  std::vector<char> failedTip(static_cast<size_t>(nV), 0);
  if (options.boundaryMode == BoundaryMode::BoundaryLengths)
  {
    // Zipped on patches (CrackZipper.h), verified on the whole piece. One pass: a second one,
    // from the verified layout, glued 5–20 % more edges and left as many or more pieces (the
    // bunny: 16–18 pieces, 8–10 under 1 % of the largest, instead of 13 and 2; measured on five
    // meshes after the default flow and cut).
    glueVerified(state,
      zipCracksOnPatches(state.current, identity, state.layout.boundary, state.layout.logScale,
        failedTip, options.crackTolerance),
      nV, options.boundaryMode, failedTip);
    return finishGluing(state, nV);
  }
  // BoundaryMode::BoundaryAngles: the test of a pair needs the boundary's new lengths, which come
  // from the whole piece's Neumann problem: zipped on the whole piece, round by round.
  std::vector<char> claimed(static_cast<size_t>(nV), 0);
  for (;;)
  {
    const std::vector<Crack> cracks =
      findCracks(state, identity, failedTip, claimed, options.crackTolerance);
    if (cracks.empty())
    {
      break;
    }
    if (!tryToGlue(state, cracks, nV, options.boundaryMode))
    {
      // One crack at a time; a crack that fails on its own is not tried again.
      bool any = false;
      for (const Crack& crack : cracks)
      {
        if (cracks.size() > 1 && tryToGlue(state, { crack }, nV, options.boundaryMode))
        {
          any = true;
        }
        else
        {
          failedTip[crack.tip] = 1;
        }
      }
      if (!any)
      {
        continue; // the failed tips are out; others may remain
      }
    }
  }
  return finishGluing(state, nV);
}

} // namespace

GluedMesh glueCracks(
  const TriangleMesh& mesh, const std::vector<Index>& identity, const FlattenOptions& options)
{
  const Index nV = mesh.numberOfVertices();
  const HalfedgeMesh connectivity(mesh.faces, nV);
  const PieceSet set = findPieces(mesh, connectivity); // names the first piece that is no disk
  const Index numberOfPieces = static_cast<Index>(set.pieces.size());
  std::vector<Index> into(static_cast<size_t>(nV));
  std::iota(into.begin(), into.end(), 0);
  std::vector<Index> edges(static_cast<size_t>(numberOfPieces), 0);
  std::vector<double> length(static_cast<size_t>(numberOfPieces), 0.0);
  GluedMesh glued;
  glued.cornerLayouts.resize(static_cast<size_t>(numberOfPieces));
  glued.closingCorrections.resize(static_cast<size_t>(numberOfPieces), 0.0);
  const auto gluePiece = [&](Index p)
  {
    const Submesh part = extractSubmesh(mesh, set.pieces[p].faces);
    std::vector<Index> localIdentity(part.vertexOf.size());
    for (size_t i = 0; i < part.vertexOf.size(); ++i)
    {
      localIdentity[i] = identity[part.vertexOf[i]];
    }
    const PieceGluing gluing = glueCracksOfPiece(part.mesh, localIdentity, options);
    for (size_t i = 0; i < part.vertexOf.size(); ++i)
    {
      into[part.vertexOf[i]] = part.vertexOf[gluing.mergedInto[i]]; // pieces share no vertex
    }
    edges[p] = gluing.edges;
    length[p] = gluing.length;
    glued.cornerLayouts[p] = gluing.cornerLayout;
    glued.closingCorrections[p] = gluing.closingCorrection;
  };
  forEachPiece(set, gluePiece);

  std::vector<Index> newIndex(static_cast<size_t>(nV), -1);
  for (Index v = 0; v < nV; ++v)
  {
    if (into[v] == v)
    {
      newIndex[v] = static_cast<Index>(glued.inputVertex.size());
      glued.inputVertex.push_back(v);
    }
  }
  glued.mesh.vertices.resize(static_cast<Index>(glued.inputVertex.size()), 3);
  for (size_t i = 0; i < glued.inputVertex.size(); ++i)
  {
    glued.mesh.vertices.row(static_cast<Index>(i)) = mesh.vertices.row(glued.inputVertex[i]);
  }
  glued.mesh.faces.resize(mesh.numberOfFaces(), 3);
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      glued.mesh.faces(f, c) = newIndex[into[mesh.faces(f, c)]];
    }
  }
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    glued.edges += edges[p];
    glued.length += length[p];
  }
  return glued;
}

} // namespace flatten
} // namespace developability

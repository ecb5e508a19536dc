#include "flatten/Pieces.h"
#include "mesh/DisjointSets.h"

#include "developability/Errors.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace developability
{
namespace flatten
{

PieceSet findPieces(const TriangleMesh& mesh, const HalfedgeMesh& connectivity)
{
  const Index nV = mesh.numberOfVertices();
  const Index nF = mesh.numberOfFaces();
  PieceSet set;
  DisjointSets vertexSets(nV);
  for (Index f = 0; f < nF; ++f)
  {
    vertexSets.unite(mesh.faces(f, 0), mesh.faces(f, 1));
    vertexSets.unite(mesh.faces(f, 0), mesh.faces(f, 2));
  }
  std::vector<Index> pieceOfRoot(static_cast<size_t>(nV), -1);
  set.patchId.resize(static_cast<size_t>(nF));
  for (Index f = 0; f < nF; ++f)
  {
    const Index root = vertexSets.find(mesh.faces(f, 0));
    if (pieceOfRoot[root] < 0)
    {
      pieceOfRoot[root] = static_cast<Index>(set.pieces.size());
      set.pieces.emplace_back();
    }
    set.patchId[f] = pieceOfRoot[root];
    set.pieces[pieceOfRoot[root]].faces.push_back(f);
  }
  set.pieceOfVertex.assign(static_cast<size_t>(nV), -1);
  for (Index v = 0; v < nV; ++v)
  {
    if (!connectivity.isIsolatedVertex(v))
    {
      set.pieceOfVertex[v] = pieceOfRoot[vertexSets.find(v)];
    }
  }
  const Index numberOfPieces = static_cast<Index>(set.pieces.size());
  std::vector<Index> euler(static_cast<size_t>(numberOfPieces), 0);
  std::vector<Index> loops(static_cast<size_t>(numberOfPieces), 0);
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    euler[p] += static_cast<Index>(set.pieces[p].faces.size());
  }
  for (Index v = 0; v < nV; ++v)
  {
    if (set.pieceOfVertex[v] >= 0)
    {
      ++euler[set.pieceOfVertex[v]];
    }
  }
  for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
  {
    --euler[set.pieceOfVertex[connectivity.tail(2 * e)]];
  }
  std::vector<char> seen(static_cast<size_t>(connectivity.numberOfHalfedges()), 0);
  for (Index h = 0; h < connectivity.numberOfHalfedges(); ++h)
  {
    if (!connectivity.isBoundaryHalfedge(h) || seen[h])
    {
      continue;
    }
    const Index p = set.pieceOfVertex[connectivity.tail(h)];
    ++loops[p];
    // Boundary halfedges run clockwise around the piece: collect, then reverse.
    std::vector<Index> loop;
    for (Index b = h; !seen[b]; b = connectivity.next(b))
    {
      seen[b] = 1;
      loop.push_back(connectivity.tail(b));
    }
    std::reverse(loop.begin(), loop.end());
    set.pieces[p].boundary = std::move(loop);
  }
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    if (euler[p] != 1 || loops[p] != 1)
    {
      throw InvalidInputError("piece " + std::to_string(p) + " (" +
        std::to_string(set.pieces[p].faces.size()) + " triangles, first triangle " +
        std::to_string(set.pieces[p].faces.front()) +
        ") is not a topological disk: Euler characteristic " + std::to_string(euler[p]) + ", " +
        std::to_string(loops[p]) +
        " boundary loops (expected 1 and 1; cut it open first, e.g. with Developability Seam Cut)");
    }
  }
  for (Index v = 0; v < nV; ++v)
  {
    if (set.pieceOfVertex[v] >= 0 && !connectivity.isBoundaryVertex(v))
    {
      set.pieces[set.pieceOfVertex[v]].interior.push_back(v);
    }
  }
  return set;
}

Submesh extractSubmesh(const TriangleMesh& mesh, const std::vector<Index>& faces)
{
  Submesh part;
  part.mesh.faces.resize(static_cast<Index>(faces.size()), 3);
  const Index nV = mesh.numberOfVertices();
  if (static_cast<Index>(faces.size()) >= nV / 16)
  {
    // A large part: the used vertices marked in a table over all vertices (linear time).
    std::vector<Index> localOf(static_cast<size_t>(nV), -1);
    for (const Index f : faces)
    {
      for (int c = 0; c < 3; ++c)
      {
        localOf[mesh.faces(f, c)] = 0;
      }
    }
    for (Index v = 0; v < nV; ++v)
    {
      if (localOf[v] == 0)
      {
        localOf[v] = static_cast<Index>(part.vertexOf.size());
        part.vertexOf.push_back(v);
      }
    }
    for (size_t i = 0; i < faces.size(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        part.mesh.faces(static_cast<Index>(i), c) = localOf[mesh.faces(faces[i], c)];
      }
    }
  }
  else
  {
    // A small one (one of many pieces: a table per piece would cost pieces × vertices).
    for (const Index f : faces)
    {
      for (int c = 0; c < 3; ++c)
      {
        part.vertexOf.push_back(mesh.faces(f, c));
      }
    }
    std::sort(part.vertexOf.begin(), part.vertexOf.end());
    part.vertexOf.erase(
      std::unique(part.vertexOf.begin(), part.vertexOf.end()), part.vertexOf.end());
    for (size_t i = 0; i < faces.size(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        part.mesh.faces(static_cast<Index>(i), c) = static_cast<Index>(
          std::lower_bound(part.vertexOf.begin(), part.vertexOf.end(), mesh.faces(faces[i], c)) -
          part.vertexOf.begin());
      }
    }
  }
  part.mesh.vertices.resize(static_cast<Index>(part.vertexOf.size()), 3);
  for (size_t i = 0; i < part.vertexOf.size(); ++i)
  {
    part.mesh.vertices.row(static_cast<Index>(i)) = mesh.vertices.row(part.vertexOf[i]);
  }
  return part;
}

} // namespace flatten
} // namespace developability

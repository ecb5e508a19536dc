#include "developability/cut/MeshCut.h"

#include "developability/Errors.h"

#include <algorithm>
#include <string>

namespace developability
{
namespace
{

/// Outgoing halfedges of @p v in counter-clockwise order that have a face to their left: for a
/// boundary vertex from the one after the boundary to the last one before it.
std::vector<Index> outgoingFaceHalfedges(const HalfedgeMesh& connectivity, Index v)
{
  std::vector<Index> halfedges;
  const Index start = connectivity.vertexHalfedge(v);
  if (start < 0)
  {
    return halfedges;
  }
  Index h = start;
  do
  {
    if (connectivity.isBoundaryHalfedge(h))
    {
      break;
    }
    halfedges.push_back(h);
    h = connectivity.rotateCounterClockwise(h);
  } while (h != start);
  return halfedges;
}

/// Corner (0..2) of vertex @p v in face @p f.
int cornerOf(const Eigen::MatrixX3i& faces, Index f, Index v)
{
  return faces(f, 0) == v ? 0 : (faces(f, 1) == v ? 1 : 2);
}

} // namespace

EdgeCutResult cutAlongEdges(
  const TriangleMesh& mesh, const HalfedgeMesh& connectivity, const std::vector<char>& cutEdges)
{
  if (static_cast<Index>(cutEdges.size()) != connectivity.numberOfEdges())
  {
    throw InvalidInputError("cutAlongEdges: " + std::to_string(cutEdges.size()) +
      " edge marks for " + std::to_string(connectivity.numberOfEdges()) + " edges");
  }
  const Index nV = mesh.numberOfVertices();
  EdgeCutResult result;
  result.mesh.faces = mesh.faces;
  std::vector<Index>& originalVertex = result.originalVertex;
  originalVertex.reserve(static_cast<size_t>(nV));
  for (Index v = 0; v < nV; ++v)
  {
    const std::vector<Index> around = outgoingFaceHalfedges(connectivity, v);
    if (around.empty())
    {
      originalVertex.push_back(v); // isolated
      continue;
    }
    const Index n = static_cast<Index>(around.size());
    // Face around[k] follows face around[k−1] across edge(around[k]); a boundary vertex's first
    // face follows the boundary, an interior vertex starts at its first marked edge.
    Index start = 0;
    if (!connectivity.isBoundaryVertex(v))
    {
      for (Index k = 0; k < n; ++k)
      {
        if (cutEdges[connectivity.edge(around[k])])
        {
          start = k;
          break;
        }
      }
    }
    Index copy = static_cast<Index>(originalVertex.size());
    originalVertex.push_back(v);
    for (Index i = 0; i < n; ++i)
    {
      const Index k = (start + i) % n;
      if (i > 0 && cutEdges[connectivity.edge(around[k])])
      {
        copy = static_cast<Index>(originalVertex.size());
        originalVertex.push_back(v);
      }
      const Index f = connectivity.face(around[k]);
      result.mesh.faces(f, cornerOf(mesh.faces, f, v)) = copy;
    }
  }
  result.mesh.vertices.resize(static_cast<Index>(originalVertex.size()), 3);
  for (Index w = 0; w < result.mesh.numberOfVertices(); ++w)
  {
    result.mesh.vertices.row(w) = mesh.vertices.row(originalVertex[w]);
  }
  return result;
}

} // namespace developability

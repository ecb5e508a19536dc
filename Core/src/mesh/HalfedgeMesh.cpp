#include "developability/mesh/HalfedgeMesh.h"

#include "developability/Errors.h"

#include "mesh/EdgeGrouping.h"

#include <algorithm>
#include <string>
#include <tuple>

namespace developability
{

namespace
{

/// Throws InvalidInputError for a face index outside [0, nV) or a face that repeats a vertex.
void checkFaceIndices(const Eigen::MatrixX3i& faces, Index nV)
{
  const Index nF = static_cast<Index>(faces.rows());
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (faces(f, c) < 0 || faces(f, c) >= nV)
      {
        throw InvalidInputError("HalfedgeMesh: face " + std::to_string(f) + " references vertex " +
          std::to_string(faces(f, c)) + " outside [0, " + std::to_string(nV) + ")");
      }
    }
    if (faces(f, 0) == faces(f, 1) || faces(f, 1) == faces(f, 2) || faces(f, 2) == faces(f, 0))
    {
      throw InvalidInputError("HalfedgeMesh: face " + std::to_string(f) + " repeats a vertex");
    }
  }
}

/// One corner's halfedge as the undirected edge (low, high) it lies on.
struct Corner
{
  Index low, high, face;
  int corner;
};

/// The 3F face halfedges of @p faces as corners sorted by (low, high, face, corner).
std::vector<Corner> sortedEdgeCorners(const Eigen::MatrixX3i& faces, Index nV)
{
  const Index nF = static_cast<Index>(faces.rows());
  // Pair the 3F face halfedges into undirected edges in the order (low, high, face, corner): a
  // counting sort by low (corners enter in (face, corner) order), then a stable insertion sort by
  // high within each low vertex's few corners (measured: the plain std::sort was 18 % of a
  // flattening, which builds many small meshes).
  std::vector<Index> bucketStart(static_cast<size_t>(nV) + 1, 0);
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++bucketStart[std::min(faces(f, c), faces(f, (c + 1) % 3)) + 1];
    }
  }
  for (Index v = 0; v < nV; ++v)
  {
    bucketStart[v + 1] += bucketStart[v];
  }
  std::vector<Corner> corners(static_cast<size_t>(3 * nF));
  {
    std::vector<Index> fill(bucketStart.begin(), bucketStart.end() - 1);
    for (Index f = 0; f < nF; ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const Index a = faces(f, c);
        const Index b = faces(f, (c + 1) % 3);
        corners[fill[std::min(a, b)]++] = { std::min(a, b), std::max(a, b), f, c };
      }
    }
  }
  sortBucketsByHigh(corners, bucketStart);
  return corners;
}

/// Throws TopologyError unless rotating around every vertex of @p mesh visits all its faces.
void checkOneFanPerVertex(const HalfedgeMesh& mesh, const Eigen::MatrixX3i& faces, Index nV)
{
  const Index nF = static_cast<Index>(faces.rows());
  // Every vertex must be one fan: rotating around it must visit all its faces.
  std::vector<Index> facesAtVertex(static_cast<size_t>(nV), 0);
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++facesAtVertex[faces(f, c)];
    }
  }
  for (Index v = 0; v < nV; ++v)
  {
    if (facesAtVertex[v] > 0 && mesh.faceDegree(v) != facesAtVertex[v])
    {
      throw TopologyError("HalfedgeMesh: non-manifold vertex " + std::to_string(v) + " (" +
        std::to_string(facesAtVertex[v]) + " faces in more than one fan)");
    }
  }
}

} // namespace

HalfedgeMesh::HalfedgeMesh(const Eigen::MatrixX3i& faces, Index numberOfVertices)
{
  const Index nF = static_cast<Index>(faces.rows());
  const Index nV = numberOfVertices;
  checkFaceIndices(faces, nV);

  const std::vector<Corner> corners = sortedEdgeCorners(faces, nV);

  std::vector<Index> faceCornerHalfedge(static_cast<size_t>(3 * nF), -1);
  halfedgeTail_.reserve(corners.size() + corners.size() / 2 + 2);
  halfedgeFace_.reserve(halfedgeTail_.capacity());
  for (size_t k = 0; k < corners.size();)
  {
    size_t end = k + 1;
    while (end < corners.size() && corners[end].low == corners[k].low &&
      corners[end].high == corners[k].high)
    {
      ++end;
    }
    if (end - k > 2)
    {
      throw TopologyError("HalfedgeMesh: non-manifold edge (" + std::to_string(corners[k].low) +
        ", " + std::to_string(corners[k].high) + ") has " + std::to_string(end - k) + " faces");
    }
    const Index e = static_cast<Index>(halfedgeTail_.size() / 2);
    // Halfedge 2e runs low -> high, 2e+1 high -> low.
    halfedgeTail_.push_back(corners[k].low);
    halfedgeTail_.push_back(corners[k].high);
    halfedgeFace_.push_back(-1);
    halfedgeFace_.push_back(-1);
    for (size_t m = k; m < end; ++m)
    {
      const Corner& cr = corners[m];
      const bool forward = faces(cr.face, cr.corner) == cr.low;
      const Index h = 2 * e + (forward ? 0 : 1);
      if (halfedgeFace_[h] >= 0)
      {
        throw TopologyError("HalfedgeMesh: inconsistent orientation across edge (" +
          std::to_string(cr.low) + ", " + std::to_string(cr.high) + ")");
      }
      halfedgeFace_[h] = cr.face;
      faceCornerHalfedge[3 * cr.face + cr.corner] = h;
    }
    k = end;
  }

  const Index nH = static_cast<Index>(halfedgeTail_.size());
  halfedgeNext_.assign(static_cast<size_t>(nH), -1);
  faceHalfedge_.resize(static_cast<size_t>(nF));
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      halfedgeNext_[faceCornerHalfedge[3 * f + c]] = faceCornerHalfedge[3 * f + (c + 1) % 3];
    }
    faceHalfedge_[f] = faceCornerHalfedge[3 * f];
  }

  // Boundary halfedges: exactly one outgoing boundary halfedge per boundary vertex (checked), and
  // next(b) is the boundary halfedge leaving head(b).
  std::vector<Index> outgoingBoundary(static_cast<size_t>(nV), -1);
  for (Index h = 0; h < nH; ++h)
  {
    if (halfedgeFace_[h] < 0)
    {
      Index& slot = outgoingBoundary[halfedgeTail_[h]];
      if (slot >= 0)
      {
        throw TopologyError("HalfedgeMesh: non-manifold vertex " +
          std::to_string(halfedgeTail_[h]) + " (several boundary fans)");
      }
      slot = h;
    }
  }
  for (Index h = 0; h < nH; ++h)
  {
    if (halfedgeFace_[h] < 0)
    {
      halfedgeNext_[h] = outgoingBoundary[halfedgeTail_[h ^ 1]];
    }
  }

  // Vertex halfedges: interior outgoing halfedge whose twin is boundary, else any outgoing one.
  vertexHalfedge_.assign(static_cast<size_t>(nV), -1);
  for (Index h = 0; h < nH; ++h)
  {
    const Index v = halfedgeTail_[h];
    if (halfedgeFace_[h] < 0)
    {
      continue;
    }
    if (halfedgeFace_[h ^ 1] < 0 || vertexHalfedge_[v] < 0)
    {
      vertexHalfedge_[v] = h;
    }
  }
  // A boundary vertex keeps the interior halfedge whose twin is boundary: for the boundary
  // halfedge b ending at v, that is twin(b).
  for (Index h = 0; h < nH; ++h)
  {
    if (halfedgeFace_[h] < 0)
    {
      vertexHalfedge_[halfedgeTail_[h ^ 1]] = h ^ 1;
    }
  }

  checkOneFanPerVertex(*this, faces, nV);
}

Index HalfedgeMesh::previous(Index h) const
{
  Index p = h;
  Index guard = 0;
  while (halfedgeNext_[p] != h)
  {
    p = halfedgeNext_[p];
    if (++guard > numberOfHalfedges())
    {
      throw TopologyError(
        "HalfedgeMesh: next() does not cycle back to halfedge " + std::to_string(h));
    }
  }
  return p;
}

bool HalfedgeMesh::isBoundaryVertex(Index v) const
{
  const Index h = vertexHalfedge_[v];
  return h >= 0 && isBoundaryHalfedge(twin(h));
}

Index HalfedgeMesh::faceDegree(Index v) const
{
  const Index start = vertexHalfedge_[v];
  if (start < 0)
  {
    return 0;
  }
  Index count = 0;
  Index h = start;
  do
  {
    if (isBoundaryHalfedge(h))
    {
      break;
    }
    ++count;
    h = rotateCounterClockwise(h);
    if (count > numberOfFaces())
    {
      throw TopologyError("HalfedgeMesh: vertex fan of " + std::to_string(v) + " does not close");
    }
  } while (h != start);
  return count;
}

Index HalfedgeMesh::valence(Index v) const
{
  const Index faces = faceDegree(v);
  return isBoundaryVertex(v) ? faces + 1 : faces;
}

std::vector<Index> HalfedgeMesh::vertexStarFaces(Index v) const
{
  std::vector<Index> star;
  const Index start = vertexHalfedge_[v];
  if (start < 0)
  {
    return star;
  }
  Index h = start;
  do
  {
    if (isBoundaryHalfedge(h))
    {
      break;
    }
    star.push_back(face(h));
    h = rotateCounterClockwise(h);
  } while (h != start && static_cast<Index>(star.size()) <= numberOfFaces());
  return star;
}

Eigen::Vector3i HalfedgeMesh::faceVertices(Index f) const
{
  const Index h = faceHalfedge_[f];
  const Index hn = next(h);
  return Eigen::Vector3i(tail(h), tail(hn), tail(next(hn)));
}

Eigen::MatrixX3i HalfedgeMesh::faceMatrix() const
{
  Eigen::MatrixX3i faces(numberOfFaces(), 3);
  for (Index f = 0; f < numberOfFaces(); ++f)
  {
    faces.row(f) = faceVertices(f).transpose();
  }
  return faces;
}

Index HalfedgeMesh::numberOfBoundaryLoops() const
{
  std::vector<char> seen(static_cast<size_t>(numberOfHalfedges()), 0);
  Index loops = 0;
  for (Index h = 0; h < numberOfHalfedges(); ++h)
  {
    if (!isBoundaryHalfedge(h) || seen[h])
    {
      continue;
    }
    ++loops;
    Index b = h;
    do
    {
      seen[b] = 1;
      b = next(b);
    } while (b != h);
  }
  return loops;
}

Index HalfedgeMesh::eulerCharacteristic() const
{
  Index vertices = 0;
  for (Index v = 0; v < numberOfVertices(); ++v)
  {
    vertices += isIsolatedVertex(v) ? 0 : 1;
  }
  return vertices - numberOfEdges() + numberOfFaces();
}

void HalfedgeMesh::validate() const
{
  auto fail = [](const std::string& what)
  { throw TopologyError("HalfedgeMesh::validate: " + what); };
  const Index nH = numberOfHalfedges();
  const Index nV = numberOfVertices();
  const Index nF = numberOfFaces();
  if (nH % 2 != 0 || halfedgeNext_.size() != halfedgeTail_.size() ||
    halfedgeFace_.size() != halfedgeTail_.size())
  {
    fail("halfedge arrays have inconsistent sizes");
  }
  std::vector<Index> predecessorCount(static_cast<size_t>(nH), 0);
  for (Index h = 0; h < nH; ++h)
  {
    const Index n = halfedgeNext_[h];
    if (n < 0 || n >= nH)
    {
      fail("next of halfedge " + std::to_string(h) + " out of range");
    }
    ++predecessorCount[n];
    if (halfedgeTail_[h] < 0 || halfedgeTail_[h] >= nV)
    {
      fail("tail of halfedge " + std::to_string(h) + " out of range");
    }
    if (tail(n) != head(h))
    {
      fail("next of halfedge " + std::to_string(h) + " does not start at its head");
    }
    if (face(n) != face(h))
    {
      fail("halfedge " + std::to_string(h) + " and its next lie in different faces");
    }
    if (tail(h) == head(h))
    {
      fail("halfedge " + std::to_string(h) + " is a loop");
    }
    if (isBoundaryHalfedge(h) && isBoundaryHalfedge(twin(h)))
    {
      fail("edge " + std::to_string(edge(h)) + " has no face on either side");
    }
    if (face(h) >= nF)
    {
      fail("face of halfedge " + std::to_string(h) + " out of range");
    }
  }
  for (Index h = 0; h < nH; ++h)
  {
    if (predecessorCount[h] != 1)
    {
      fail("halfedge " + std::to_string(h) + " is the next of " +
        std::to_string(predecessorCount[h]) + " halfedges");
    }
  }
  for (Index f = 0; f < nF; ++f)
  {
    const Index h = faceHalfedge_[f];
    if (h < 0 || h >= nH || face(h) != f)
    {
      fail("face halfedge of face " + std::to_string(f) + " is not in that face");
    }
    if (next(next(next(h))) != h)
    {
      fail("face " + std::to_string(f) + " is not a triangle");
    }
  }
  std::vector<Index> faceCorners(static_cast<size_t>(nV), 0);
  for (Index h = 0; h < nH; ++h)
  {
    if (!isBoundaryHalfedge(h))
    {
      ++faceCorners[tail(h)];
    }
  }
  for (Index v = 0; v < nV; ++v)
  {
    const Index h = vertexHalfedge_[v];
    if (h < 0)
    {
      if (faceCorners[v] != 0)
      {
        fail("vertex " + std::to_string(v) + " has faces but no halfedge");
      }
      continue;
    }
    if (h >= nH || tail(h) != v || isBoundaryHalfedge(h))
    {
      fail("vertex halfedge of vertex " + std::to_string(v) + " is not an interior outgoing one");
    }
    if (faceDegree(v) != faceCorners[v])
    {
      fail("faces around vertex " + std::to_string(v) + " do not form a single fan");
    }
  }
  // Duplicate edges (two edges joining the same pair of vertices) break manifoldness too.
  std::vector<std::pair<Index, Index>> keys(static_cast<size_t>(numberOfEdges()));
  for (Index e = 0; e < numberOfEdges(); ++e)
  {
    const Index a = tail(2 * e);
    const Index b = head(2 * e);
    keys[e] = { std::min(a, b), std::max(a, b) };
  }
  std::sort(keys.begin(), keys.end());
  if (std::adjacent_find(keys.begin(), keys.end()) != keys.end())
  {
    fail("two edges join the same pair of vertices");
  }
}

VertexStars buildVertexStars(const HalfedgeMesh& mesh)
{
  const Index nV = mesh.numberOfVertices();
  VertexStars stars;
  stars.offsets.assign(static_cast<size_t>(nV) + 1, 0);
  stars.boundary.assign(static_cast<size_t>(nV), 0);
  for (Index v = 0; v < nV; ++v)
  {
    stars.offsets[v + 1] = stars.offsets[v] + mesh.faceDegree(v);
    stars.boundary[v] = mesh.isBoundaryVertex(v) ? 1 : 0;
  }
  stars.faces.resize(static_cast<size_t>(stars.offsets[nV]));
  stars.corner.resize(stars.faces.size());
  for (Index v = 0; v < nV; ++v)
  {
    Index slot = stars.offsets[v];
    const Index start = mesh.vertexHalfedge(v);
    if (start < 0)
    {
      continue;
    }
    Index h = start;
    do
    {
      if (mesh.isBoundaryHalfedge(h))
      {
        break;
      }
      const Index f = mesh.face(h);
      const Eigen::Vector3i t = mesh.faceVertices(f);
      stars.faces[slot] = f;
      stars.corner[slot] = static_cast<unsigned char>(t[0] == v ? 0 : (t[1] == v ? 1 : 2));
      ++slot;
      h = mesh.rotateCounterClockwise(h);
    } while (h != start);
  }
  return stars;
}

} // namespace developability

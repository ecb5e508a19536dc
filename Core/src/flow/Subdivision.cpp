#include "developability/flow/Subdivision.h"

#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace developability
{
namespace
{

/// Throws InvalidInputError naming the first vertex with a NaN or Inf coordinate.
void requireFiniteVertices(const TriangleMesh& mesh)
{
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    if (!mesh.vertices.row(v).allFinite())
    {
      throw InvalidInputError(
        "subdivision: vertex " + std::to_string(v) + " has a NaN/Inf coordinate");
    }
  }
}

/// Throws InvalidInputError when #V + #E vertices or 4 #F faces do not fit in Index.
void requireRepresentableResult(Index numberOfVertices, Index numberOfEdges, Index numberOfFaces)
{
  constexpr std::int64_t largest = std::numeric_limits<Index>::max();
  if (std::int64_t{ numberOfVertices } + numberOfEdges > largest ||
    4 * std::int64_t{ numberOfFaces } > largest)
  {
    throw InvalidInputError("subdivision: " + std::to_string(numberOfFaces) +
      " faces are too many to subdivide (the result would exceed the index range)");
  }
}

} // namespace

SubdivisionStep subdivideMidpointOnce(const TriangleMesh& mesh)
{
  requireFiniteVertices(mesh);
  // The connectivity build checks indices, manifoldness and orientation, and numbers the edges.
  const HalfedgeMesh connectivity(mesh.faces, mesh.numberOfVertices());
  const Index nV = mesh.numberOfVertices();
  const Index nE = connectivity.numberOfEdges();
  const Index nF = mesh.numberOfFaces();
  requireRepresentableResult(nV, nE, nF);

  SubdivisionStep step;
  step.edgeVertexParents.reserve(static_cast<size_t>(nE));

  // Number the midpoints m_e = #V + k in the order the edges are first met (faces 0.., corners
  // 0..2, the edge of corner c running to corner c+1); midpointOfCorner(f, c) is that midpoint.
  std::vector<Index> midpointOfEdge(static_cast<size_t>(nE), -1);
  Eigen::MatrixX3i midpointOfCorner(nF, 3);
  for (Index f = 0; f < nF; ++f)
  {
    Index h = connectivity.faceHalfedge(f); // tail = faces(f, 0)
    for (int c = 0; c < 3; ++c, h = connectivity.next(h))
    {
      Index& midpoint = midpointOfEdge[connectivity.edge(h)];
      if (midpoint < 0)
      {
        midpoint = nV + static_cast<Index>(step.edgeVertexParents.size());
        const Index a = connectivity.tail(h);
        const Index b = connectivity.head(h);
        step.edgeVertexParents.push_back({ std::min(a, b), std::max(a, b) });
      }
      midpointOfCorner(f, c) = midpoint;
    }
  }

  // Positions: the original f_i unchanged, then m_ab = ½(f_a + f_b).
  step.mesh.vertices.resize(nV + nE, 3);
  step.mesh.vertices.topRows(nV) = mesh.vertices;
  for (Index k = 0; k < nE; ++k)
  {
    const auto [a, b] = step.edgeVertexParents[k];
    step.mesh.vertices.row(nV + k) = 0.5 * (mesh.vertices.row(a) + mesh.vertices.row(b));
  }

  // Faces: the three corner triangles and the middle one, each with the parent's orientation.
  step.mesh.faces.resize(4 * nF, 3);
  step.faceParent.resize(static_cast<size_t>(4 * nF));
  for (Index f = 0; f < nF; ++f)
  {
    const Index i = mesh.faces(f, 0);
    const Index j = mesh.faces(f, 1);
    const Index k = mesh.faces(f, 2);
    const Index mij = midpointOfCorner(f, 0);
    const Index mjk = midpointOfCorner(f, 1);
    const Index mki = midpointOfCorner(f, 2);
    step.mesh.faces.row(4 * f + 0) << i, mij, mki;
    step.mesh.faces.row(4 * f + 1) << mij, j, mjk;
    step.mesh.faces.row(4 * f + 2) << mki, mjk, k;
    step.mesh.faces.row(4 * f + 3) << mij, mjk, mki;
    std::fill_n(step.faceParent.begin() + 4 * f, 4, f);
  }
  return step;
}

SubdivisionCounts subdivisionCounts(const TriangleMesh& mesh, int levels)
{
  // The undirected edges, each once.
  std::vector<std::pair<Index, Index>> edges;
  edges.reserve(3 * static_cast<size_t>(mesh.numberOfFaces()));
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Index a = mesh.faces(f, c);
      const Index b = mesh.faces(f, (c + 1) % 3);
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  SubdivisionCounts counts;
  counts.vertices = mesh.numberOfVertices();
  counts.edges = static_cast<long long>(std::unique(edges.begin(), edges.end()) - edges.begin());
  counts.faces = mesh.numberOfFaces();
  for (int level = 0; level < levels && counts.faces < (1LL << 50); ++level)
  {
    counts = { counts.vertices + counts.edges, 2 * counts.edges + 3 * counts.faces,
      4 * counts.faces };
  }
  return counts;
}

unsigned long long availableMemoryBytes()
{
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  unsigned long long value = 0;
  std::string unit;
  while (meminfo >> key >> value >> unit)
  {
    if (key == "MemAvailable:")
    {
      return value * 1024ULL;
    }
  }
  const long pages = ::sysconf(_SC_AVPHYS_PAGES);
  const long pageSize = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0
    ? static_cast<unsigned long long>(pages) * static_cast<unsigned long long>(pageSize)
    : 0ULL;
}

void requireMemoryForSubdivision(
  const std::string& what, const SubdivisionCounts& counts, double bytesPerTriangle)
{
  const long long limit = std::numeric_limits<Index>::max();
  std::ostringstream message;
  message.precision(3);
  if (counts.vertices > limit || counts.edges > limit || counts.faces > limit)
  {
    message << what << " would make " << static_cast<double>(counts.faces)
            << " triangles, beyond the " << limit << " a mesh can index: use fewer levels";
    throw InvalidInputError(message.str());
  }
  const double estimate = bytesPerTriangle * static_cast<double>(counts.faces);
  const unsigned long long available = availableMemoryBytes();
  if (available > 0 && estimate > static_cast<double>(available))
  {
    message << what << " would make " << counts.faces << " triangles and " << counts.vertices
            << " vertices, about " << estimate / 1e9 << " GB, more than the " << available / 1e9
            << " GB of memory available: use fewer levels";
    throw InvalidInputError(message.str());
  }
}

TriangleMesh subdivideMidpoint(const TriangleMesh& mesh, int levels)
{
  if (levels < 0)
  {
    throw InvalidInputError(
      "subdivideMidpoint: levels must be >= 0, got " + std::to_string(levels));
  }
  // The mesh and its parent maps: about 40 bytes per final triangle.
  requireMemoryForSubdivision(std::to_string(levels) + " levels of subdivision",
    subdivisionCounts(mesh, levels), 40.0);
  if (levels == 0)
  {
    // Validate as one level would: invalid input throws whatever the number of levels.
    requireFiniteVertices(mesh);
    const HalfedgeMesh connectivity(mesh.faces, mesh.numberOfVertices());
    return mesh;
  }
  TriangleMesh current = subdivideMidpointOnce(mesh).mesh;
  for (int level = 1; level < levels; ++level)
  {
    current = subdivideMidpointOnce(current).mesh;
  }
  return current;
}

} // namespace developability

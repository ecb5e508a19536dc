#include "developability/mesh/TriangleMesh.h"

#include "developability/Errors.h"

#include "mesh/EdgeGrouping.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>
#include <utility>

namespace developability
{
namespace
{

void appendCount(
  std::ostringstream& out, bool& first, Index count, const char* singular, const char* plural)
{
  if (count == 0)
  {
    return;
  }
  out << (first ? "" : "; ") << count << ' ' << (count == 1 ? singular : plural);
  first = false;
}

/// A directed edge (tail, head) with the face that traverses it.
struct DirectedEdge
{
  Index low;
  Index high;
  bool forward; // true when the face traverses low -> high
  Index face;
};

/// The vertex of face @p f that is neither @p a nor @p b (f contains both).
Index thirdVertex(const TriangleMesh& mesh, Index f, Index a, Index b)
{
  for (int c = 0; c < 3; ++c)
  {
    const Index v = mesh.faces(f, c);
    if (v != a && v != b)
    {
      return v;
    }
  }
  return -1;
}

} // namespace

bool MeshValidationReport::isValid() const
{
  return outOfRangeIndices == 0 && nonFiniteVertices == 0 && repeatedIndexFaces == 0 &&
    zeroAreaFaces == 0 && outOfScaleFaces == 0 && nonManifoldEdges == 0 && inconsistentEdges == 0 &&
    nonManifoldVertices == 0 && duplicateFacePairs == 0;
}

std::string MeshValidationReport::describe() const
{
  std::ostringstream out;
  bool first = true;
  appendCount(
    out, first, outOfRangeIndices, "face index out of range", "face indices out of range");
  appendCount(out, first, nonFiniteVertices, "vertex with NaN/Inf coordinates",
    "vertices with NaN/Inf coordinates");
  appendCount(out, first, repeatedIndexFaces, "degenerate triangle with a repeated vertex",
    "degenerate triangles with a repeated vertex");
  appendCount(out, first, zeroAreaFaces, "degenerate (zero-area) triangle",
    "degenerate (zero-area) triangles");
  if (zeroAreaFaces > 0 && farPointFaces > 0)
  {
    out << " (" << (farPointFaces == zeroAreaFaces ? std::string(farPointFaces == 1 ? "it is" : "all are")
                                                    : std::to_string(farPointFaces) + " are")
        << " needles to a point over 10^6 times farther than the mesh's typical edge: a stray "
           "coordinate?)";
  }
  appendCount(out, first, outOfScaleFaces,
    "triangle with edges outside 1e-75 ... 1e75 (beyond double precision; rescale the mesh)",
    "triangles with edges outside 1e-75 ... 1e75 (beyond double precision; rescale the mesh)");
  appendCount(out, first, nonManifoldEdges, "non-manifold edge (more than two faces)",
    "non-manifold edges (more than two faces)");
  appendCount(out, first, inconsistentEdges, "edge with inconsistent face orientation",
    "edges with inconsistent face orientation");
  appendCount(out, first, nonManifoldVertices, "non-manifold vertex", "non-manifold vertices");
  appendCount(out, first, duplicateFacePairs,
    "pair of triangles on the same three vertices (a doubly covered triangle)",
    "pairs of triangles on the same three vertices (doubly covered triangles)");
  return out.str();
}

namespace
{

/// The index and coordinate checks of both validations; @p usable receives, per face, whether its
/// indices are in range and distinct (the faces the combinatorial checks can use).
MeshValidationReport checkIndicesAndGeometry(const TriangleMesh& mesh, std::vector<char>& usable)
{
  MeshValidationReport report;
  const Index nV = mesh.numberOfVertices();
  const Index nF = mesh.numberOfFaces();

  std::vector<char> finite(static_cast<size_t>(nV), 1);
  for (Index v = 0; v < nV; ++v)
  {
    if (!mesh.vertices.row(v).allFinite())
    {
      finite[v] = 0;
      ++report.nonFiniteVertices;
    }
  }

  // Per face, its longest squared edge (-1 when its geometry is unknown), and the zero-area faces.
  std::vector<double> longest(static_cast<size_t>(nF), -1.0);
  std::vector<Index> zeroArea;
  // Faces usable for the combinatorial checks: indices in range and three distinct vertices.
  usable.assign(static_cast<size_t>(nF), 1);
  std::vector<char> referenced(static_cast<size_t>(nV), 0);
  for (Index f = 0; f < nF; ++f)
  {
    const Eigen::Vector3i t = mesh.faces.row(f);
    bool inRange = true;
    for (int c = 0; c < 3; ++c)
    {
      if (t[c] < 0 || t[c] >= nV)
      {
        ++report.outOfRangeIndices;
        inRange = false;
      }
    }
    if (!inRange)
    {
      usable[f] = 0;
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      referenced[t[c]] = 1;
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
    {
      ++report.repeatedIndexFaces;
      usable[f] = 0;
      continue;
    }
    if (!finite[t[0]] || !finite[t[1]] || !finite[t[2]])
    {
      continue; // geometry unknown; already counted as non-finite
    }
    const Eigen::Vector3d a = mesh.vertices.row(t[0]);
    const Eigen::Vector3d b = mesh.vertices.row(t[1]);
    const Eigen::Vector3d c = mesh.vertices.row(t[2]);
    const double doubleArea = (b - a).cross(c - a).norm();
    const double longest2 =
      std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
    longest[static_cast<size_t>(f)] = longest2;
    if (longest2 > 1e150 || (longest2 > 0.0 && longest2 < 1e-150))
    {
      ++report.outOfScaleFaces;
    }
    else if (!(doubleArea > 1e-14 * longest2))
    {
      ++report.zeroAreaFaces;
      zeroArea.push_back(f);
    }
  }
  // Zero-area faces far longer than the typical face: needles to a stray point.
  if (!zeroArea.empty())
  {
    std::vector<double> lengths;
    for (const double l : longest)
    {
      if (l >= 0.0)
      {
        lengths.push_back(l);
      }
    }
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    const double median2 = lengths[lengths.size() / 2];
    for (const Index f : zeroArea)
    {
      report.farPointFaces += longest[static_cast<size_t>(f)] > 1e12 * median2 ? 1 : 0;
    }
  }
  for (Index v = 0; v < nV; ++v)
  {
    report.unreferencedVertices += referenced[v] ? 0 : 1;
  }
  return report;
}

} // namespace

MeshValidationReport validateTriangleGeometry(const TriangleMesh& mesh)
{
  std::vector<char> usable;
  return checkIndicesAndGeometry(mesh, usable);
}

MeshValidationReport validateTriangleMesh(const TriangleMesh& mesh)
{
  const Index nV = mesh.numberOfVertices();
  const Index nF = mesh.numberOfFaces();
  std::vector<char> usable;
  MeshValidationReport report = checkIndicesAndGeometry(mesh, usable);

  // Edge manifoldness and orientation: group the directed edges by their undirected key (low,
  // high) with a counting sort by low and an insertion sort by high within each low vertex's few
  // edges (linear, as in HalfedgeMesh; EdgeGrouping.h).
  std::vector<Index> bucketStart(static_cast<size_t>(nV) + 1, 0);
  for (Index f = 0; f < nF; ++f)
  {
    if (usable[f])
    {
      for (int c = 0; c < 3; ++c)
      {
        ++bucketStart[std::min(mesh.faces(f, c), mesh.faces(f, (c + 1) % 3)) + 1];
      }
    }
  }
  std::partial_sum(bucketStart.begin(), bucketStart.end(), bucketStart.begin());
  std::vector<DirectedEdge> edges(static_cast<size_t>(bucketStart.back()));
  {
    std::vector<Index> fill(bucketStart.begin(), bucketStart.end() - 1);
    for (Index f = 0; f < nF; ++f)
    {
      if (!usable[f])
      {
        continue;
      }
      for (int c = 0; c < 3; ++c)
      {
        const Index tail = mesh.faces(f, c);
        const Index head = mesh.faces(f, (c + 1) % 3);
        const Index low = std::min(tail, head);
        edges[fill[low]++] = { low, std::max(tail, head), tail < head, f };
      }
    }
  }
  sortBucketsByHigh(edges, bucketStart);
  bool edgesManifold = true;
  for (size_t begin = 0; begin < edges.size();)
  {
    size_t end = begin + 1;
    while (end < edges.size() && edges[end].low == edges[begin].low &&
      edges[end].high == edges[begin].high)
    {
      ++end;
    }
    const size_t count = end - begin;
    if (count > 2)
    {
      ++report.nonManifoldEdges;
      edgesManifold = false;
    }
    else if (count == 2)
    {
      if (edges[begin].forward == edges[begin + 1].forward)
      {
        ++report.inconsistentEdges;
      }
      // Two faces on the same three vertices share all three edges (a closed two-triangle
      // "pillow"; its subdivision is not manifold). Counted once per pair, on the edge joining its
      // two smallest vertices, i.e. when both third vertices are the same and above the edge.
      const Index apexA = thirdVertex(mesh, edges[begin].face, edges[begin].low, edges[begin].high);
      const Index apexB =
        thirdVertex(mesh, edges[begin + 1].face, edges[begin].low, edges[begin].high);
      if (apexA == apexB && apexA > edges[begin].high)
      {
        ++report.duplicateFacePairs;
      }
    }
    begin = end;
  }

  // Vertex manifoldness: the faces around each vertex must form one edge-connected fan.
  // Count fans with a union-find over each vertex's incident faces (only meaningful when the
  // edges are manifold; otherwise the edge error already explains the problem).
  if (edgesManifold)
  {
    std::vector<Index> offsets(static_cast<size_t>(nV) + 1, 0);
    for (Index f = 0; f < nF; ++f)
    {
      if (usable[f])
      {
        for (int c = 0; c < 3; ++c)
        {
          ++offsets[mesh.faces(f, c) + 1];
        }
      }
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<std::pair<Index, int>> incident(static_cast<size_t>(offsets.back()));
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for (Index f = 0; f < nF; ++f)
    {
      if (usable[f])
      {
        for (int c = 0; c < 3; ++c)
        {
          incident[fill[mesh.faces(f, c)]++] = { f, c };
        }
      }
    }
    std::vector<Index> parent;
    std::vector<std::pair<Index, Index>> neighbourToSlot;
    for (Index v = 0; v < nV; ++v)
    {
      const Index begin = offsets[v];
      const Index count = offsets[v + 1] - begin;
      if (count <= 1)
      {
        continue;
      }
      parent.resize(static_cast<size_t>(count));
      std::iota(parent.begin(), parent.end(), 0);
      auto findRoot = [&parent](Index x)
      {
        while (parent[x] != x)
        {
          parent[x] = parent[parent[x]];
          x = parent[x];
        }
        return x;
      };
      // Each neighbour w of v is shared by at most two incident faces (edges are manifold).
      neighbourToSlot.clear();
      for (Index s = 0; s < count; ++s)
      {
        const auto [f, c] = incident[begin + s];
        neighbourToSlot.emplace_back(mesh.faces(f, (c + 1) % 3), s);
        neighbourToSlot.emplace_back(mesh.faces(f, (c + 2) % 3), s);
      }
      std::sort(neighbourToSlot.begin(), neighbourToSlot.end());
      Index components = count;
      for (size_t k = 1; k < neighbourToSlot.size(); ++k)
      {
        if (neighbourToSlot[k].first == neighbourToSlot[k - 1].first)
        {
          const Index ra = findRoot(neighbourToSlot[k].second);
          const Index rb = findRoot(neighbourToSlot[k - 1].second);
          if (ra != rb)
          {
            parent[ra] = rb;
            --components;
          }
        }
      }
      if (components > 1)
      {
        ++report.nonManifoldVertices;
      }
    }
  }
  return report;
}

void requireValidTriangleMesh(const TriangleMesh& mesh)
{
  const MeshValidationReport report = validateTriangleMesh(mesh);
  if (report.isValid())
  {
    return;
  }
  const std::string message = "invalid triangle mesh: " + report.describe();
  if (report.outOfRangeIndices || report.nonFiniteVertices || report.repeatedIndexFaces ||
    report.zeroAreaFaces || report.outOfScaleFaces)
  {
    throw InvalidInputError(message);
  }
  throw TopologyError(message);
}

VertexMergeResult mergeCoincidentVertices(const TriangleMesh& mesh)
{
  const Index nV = mesh.numberOfVertices();
  const Index nF = mesh.numberOfFaces();
  Index outOfRange = 0;
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      outOfRange += mesh.faces(f, c) < 0 || mesh.faces(f, c) >= nV ? 1 : 0;
    }
  }
  if (outOfRange > 0)
  {
    // The count and wording of validateTriangleMesh(), so callers can pass the message on.
    MeshValidationReport report;
    report.outOfRangeIndices = outOfRange;
    throw InvalidInputError("invalid triangle mesh: " + report.describe());
  }

  // Sort vertex indices by coordinates (ties by index), so equal points are adjacent and the
  // first of each run is the smallest index. The order must be a strict weak ordering also with
  // NaN coordinates (plain < on them is not, and then std::sort leaves equal points apart): numbers
  // ascending (−0 = +0), every NaN after them and equivalent to any other NaN.
  std::vector<Index> order(static_cast<size_t>(nV));
  std::iota(order.begin(), order.end(), 0);
  auto key = [&mesh](Index v) {
    return std::array<double, 3>{ mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2) };
  };
  auto coordinateLess = [](double x, double y) { return std::isnan(y) ? !std::isnan(x) : x < y; };
  std::sort(order.begin(), order.end(),
    [&](Index a, Index b)
    {
      const auto ka = key(a);
      const auto kb = key(b);
      for (int c = 0; c < 3; ++c)
      {
        if (coordinateLess(ka[c], kb[c]))
        {
          return true;
        }
        if (coordinateLess(kb[c], ka[c]))
        {
          return false;
        }
      }
      return a < b;
    });
  std::vector<Index> representative(static_cast<size_t>(nV));
  for (size_t k = 0; k < order.size(); ++k)
  {
    // NaN never compares equal, so NaN vertices are never merged.
    const bool sameAsPrevious = k > 0 && key(order[k]) == key(order[k - 1]);
    representative[order[k]] = sameAsPrevious ? representative[order[k - 1]] : order[k];
  }

  VertexMergeResult result;
  result.inputToOutput.assign(static_cast<size_t>(nV), -1);
  for (Index v = 0; v < nV; ++v)
  {
    if (representative[v] == v)
    {
      result.inputToOutput[v] = static_cast<Index>(result.outputToInput.size());
      result.outputToInput.push_back(v);
    }
  }
  for (Index v = 0; v < nV; ++v)
  {
    result.inputToOutput[v] = result.inputToOutput[representative[v]];
  }
  const Index nOut = static_cast<Index>(result.outputToInput.size());
  result.mergedVertices = nV - nOut;
  result.mesh.vertices.resize(nOut, 3);
  for (Index o = 0; o < nOut; ++o)
  {
    result.mesh.vertices.row(o) = mesh.vertices.row(result.outputToInput[o]);
  }
  result.mesh.faces.resize(nF, 3);
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      result.mesh.faces(f, c) = result.inputToOutput[mesh.faces(f, c)];
    }
  }
  return result;
}

} // namespace developability

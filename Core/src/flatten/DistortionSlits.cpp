#include "flatten/DistortionSlits.h"
#include "flatten/InteriorPaths.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace developability
{
namespace flatten
{

PieceScale measurePieceScale(const TriangleMesh& mesh, const FaceGeometry& geometry,
  const Piece& piece, const Eigen::MatrixX2d& layout)
{
  const Index nV = mesh.numberOfVertices();
  Eigen::VectorXd area3 = Eigen::VectorXd::Zero(nV);
  Eigen::VectorXd area2 = Eigen::VectorXd::Zero(nV);
  for (const Index f : piece.faces)
  {
    const Eigen::RowVector2d a = layout.row(mesh.faces(f, 0));
    const Eigen::RowVector2d b = layout.row(mesh.faces(f, 1));
    const Eigen::RowVector2d c = layout.row(mesh.faces(f, 2));
    const double flatArea =
      0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    for (int k = 0; k < 3; ++k)
    {
      area3[mesh.faces(f, k)] += geometry.areas[f];
      area2[mesh.faces(f, k)] += flatArea;
    }
  }
  PieceScale scale;
  scale.logScale = Eigen::VectorXd::Zero(nV);
  Index counted = 0;
  double sum = 0.0;
  for (Index v = 0; v < nV; ++v)
  {
    if (area3[v] > 0.0 && area2[v] > 0.0)
    {
      scale.logScale[v] = 0.5 * std::log(area2[v] / area3[v]);
      sum += std::abs(scale.logScale[v]);
      ++counted;
    }
  }
  scale.meanAbs = counted > 0 ? sum / static_cast<double>(counted) : 0.0;
  return scale;
}

Index worstScaleVertex(const HalfedgeMesh& connectivity, const std::vector<Index>& originalVertex,
  const std::vector<double>& absLogScale, const std::vector<char>& excluded)
{
  Index worst = -1;
  double worstValue = 0.0;
  for (Index v = 0; v < connectivity.numberOfVertices(); ++v)
  {
    const Index original = originalVertex[v];
    if (connectivity.isIsolatedVertex(v) || connectivity.isBoundaryVertex(v) ||
      excluded[original] != 0)
    {
      continue;
    }
    if (worst < 0 || absLogScale[original] > worstValue)
    {
      worst = v;
      worstValue = absLogScale[original];
    }
  }
  return worst;
}

bool findDistortionSlit(const TriangleMesh& mesh, const HalfedgeMesh& connectivity, Index source,
  const Eigen::VectorXd& angleDefect, const std::vector<char>& onEarlierSlit,
  std::vector<Index>& path)
{
  // Cheapest for the cost length / curvature, ending at any boundary vertex or earlier slit.
  return cheapestPathToEnd(
    connectivity, source,
    [&](Index v, Index u)
    {
      const double length = (mesh.vertices.row(u) - mesh.vertices.row(v)).norm();
      const double curvature = 0.5 * (std::abs(angleDefect[u]) + std::abs(angleDefect[v]));
      return length / (curvature + 1e-5);
    },
    [](Index) { return true; }, [&](Index u) { return onEarlierSlit[u] != 0; }, path);
}

void markRelievedRegion(const TriangleMesh& mesh, const HalfedgeMesh& connectivity,
  const std::vector<Index>& path, const std::vector<char>& onEarlierSlit,
  const std::vector<Index>& originalVertex, std::vector<char>& marked)
{
  if (path.empty())
  {
    return;
  }
  const auto length = [&](Index v, Index u)
  { return (mesh.vertices.row(u) - mesh.vertices.row(v)).norm(); };
  const Index source = connectivity.tail(path.back());
  std::vector<Index> toBoundary;
  if (!cheapestPathToEnd(
        connectivity, source, length, [](Index) { return true; },
        [&](Index u) { return onEarlierSlit[u] != 0; }, toBoundary))
  {
    return;
  }
  double radius = 0.0;
  for (const Index h : toBoundary)
  {
    radius += length(connectivity.tail(h), connectivity.head(h));
  }
  // Dijkstra from every vertex of the slit at once, over every edge, up to the radius.
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<double> distance(
    static_cast<size_t>(connectivity.numberOfVertices()), std::numeric_limits<double>::infinity());
  const auto reach = [&](Index v, double d)
  {
    if (d <= radius && d < distance[v])
    {
      distance[v] = d;
      queue.emplace(d, v);
    }
  };
  reach(source, 0.0);
  for (const Index h : path)
  {
    reach(connectivity.head(h), 0.0);
  }
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v])
    {
      continue;
    }
    marked[originalVertex[v]] = 1;
    const Index start = connectivity.vertexHalfedge(v);
    Index h = start;
    do
    {
      reach(connectivity.head(h), d + length(v, connectivity.head(h)));
      if (connectivity.isBoundaryHalfedge(h))
      {
        break;
      }
      h = connectivity.rotateCounterClockwise(h);
    } while (h != start);
  }
}

} // namespace flatten
} // namespace developability

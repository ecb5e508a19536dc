#include "flatten/DistortionSlits.h"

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

bool findDistortionSlit(const TriangleMesh& mesh, const HalfedgeMesh& connectivity,
  const Piece& piece, const PieceScale& scale, const Eigen::VectorXd& angleDefect,
  std::vector<Index>& path)
{
  Index source = -1;
  for (const Index v : piece.interior)
  {
    if (source < 0 || std::abs(scale.logScale[v]) > std::abs(scale.logScale[source]))
    {
      source = v;
    }
  }
  if (source < 0)
  {
    return false;
  }
  const Index nV = mesh.numberOfVertices();
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(static_cast<size_t>(nV), infinity);
  std::vector<Index> parentHalfedge(static_cast<size_t>(nV), -1);
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance[source] = 0.0;
  queue.emplace(0.0, source);
  Index target = -1;
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v])
    {
      continue;
    }
    if (connectivity.isBoundaryVertex(v))
    {
      target = v; // the first boundary vertex reached ends the path
      break;
    }
    const Index start = connectivity.vertexHalfedge(v);
    Index h = start;
    do
    {
      const Index u = connectivity.head(h);
      const double length = (mesh.vertices.row(u) - mesh.vertices.row(v)).norm();
      const double curvature = 0.5 * (std::abs(angleDefect[u]) + std::abs(angleDefect[v]));
      const double candidate = d + length / (curvature + 1e-5);
      if (candidate < distance[u])
      {
        distance[u] = candidate;
        parentHalfedge[u] = h;
        queue.emplace(candidate, u);
      }
      h = connectivity.rotateCounterClockwise(h);
    } while (h != start);
  }
  if (target < 0)
  {
    return false;
  }
  for (Index v = target; v != source; v = connectivity.tail(parentHalfedge[v]))
  {
    path.push_back(parentHalfedge[v]);
  }
  return true;
}

} // namespace flatten
} // namespace developability

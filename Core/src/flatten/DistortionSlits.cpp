#include "flatten/DistortionSlits.h"
#include "flatten/InteriorPaths.h"

#include <cmath>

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
  // Cheapest for the cost length / curvature, ending at any boundary vertex.
  return cheapestPathToBoundary(
    connectivity, source,
    [&](Index v, Index u)
    {
      const double length = (mesh.vertices.row(u) - mesh.vertices.row(v)).norm();
      const double curvature = 0.5 * (std::abs(angleDefect[u]) + std::abs(angleDefect[v]));
      return length / (curvature + 1e-5);
    },
    [](Index) { return true; }, path);
}

} // namespace flatten
} // namespace developability

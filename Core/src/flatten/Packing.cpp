#include "flatten/Packing.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace developability
{
namespace flatten
{
namespace
{

/// Turns the piece so that its principal axis is horizontal and moves its bounding box to the
/// origin; returns the box size.
Eigen::Vector2d normalizePlacement(const std::vector<Index>& vertices, Eigen::MatrixX2d& layout)
{
  Eigen::RowVector2d centre = Eigen::RowVector2d::Zero();
  for (const Index v : vertices)
  {
    centre += layout.row(v);
  }
  centre /= static_cast<double>(vertices.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const Index v : vertices)
  {
    const Eigen::RowVector2d d = layout.row(v) - centre;
    covariance += d.transpose() * d;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance);
  Eigen::Vector2d axis = eigen.eigenvectors().col(1); // the largest eigenvalue
  if (!axis.allFinite() || axis.norm() == 0.0)
  {
    axis = Eigen::Vector2d::UnitX();
  }
  axis.normalize();
  // Rotation taking axis to +x (a rotation, never a reflection).
  Eigen::Matrix2d rotation;
  rotation << axis.x(), axis.y(), -axis.y(), axis.x();
  Eigen::RowVector2d lower = Eigen::RowVector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::RowVector2d upper = -lower;
  for (const Index v : vertices)
  {
    layout.row(v) = (rotation * (layout.row(v) - centre).transpose()).transpose();
    lower = lower.cwiseMin(layout.row(v));
    upper = upper.cwiseMax(layout.row(v));
  }
  for (const Index v : vertices)
  {
    layout.row(v) -= lower;
  }
  return (upper - lower).transpose();
}

} // namespace

void packPieces(const std::vector<Index>& pieceOfVertex, Index numberOfPieces, double pieceMargin,
  Eigen::MatrixX2d& layout)
{
  const Index nV = static_cast<Index>(pieceOfVertex.size());
  // --- layout: each piece turned to its principal axis, shelves left to right -----------------
  std::vector<std::vector<Index>> pieceVertices(static_cast<size_t>(numberOfPieces));
  for (Index v = 0; v < nV; ++v)
  {
    if (pieceOfVertex[v] >= 0)
    {
      pieceVertices[pieceOfVertex[v]].push_back(v);
    }
  }
  std::vector<Eigen::Vector2d> size(static_cast<size_t>(numberOfPieces));
  double largestExtent = 0.0, totalArea = 0.0, widest = 0.0;
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    size[p] = normalizePlacement(pieceVertices[p], layout);
    largestExtent = std::max(largestExtent, size[p].maxCoeff());
    totalArea += size[p].x() * size[p].y();
    widest = std::max(widest, size[p].x());
  }
  const double margin = pieceMargin * largestExtent;
  const double rowWidth = std::max(widest, 1.5 * std::sqrt(totalArea));
  std::vector<Index> order(static_cast<size_t>(numberOfPieces));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
    order.begin(), order.end(), [&](Index a, Index b) { return size[a].y() > size[b].y(); });
  double x = 0.0, y = 0.0, rowHeight = 0.0;
  for (const Index p : order)
  {
    if (x > 0.0 && x + size[p].x() > rowWidth)
    {
      x = 0.0;
      y += rowHeight + margin;
      rowHeight = 0.0;
    }
    for (const Index v : pieceVertices[p])
    {
      layout(v, 0) += x;
      layout(v, 1) += y;
    }
    x += size[p].x() + margin;
    rowHeight = std::max(rowHeight, size[p].y());
  }
}

} // namespace flatten
} // namespace developability

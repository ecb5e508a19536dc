#include "flatten/Distortion.h"

#include "developability/mesh/MeshGeometry.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace developability
{
namespace flatten
{
namespace
{

/// Per triangle: σ₁/σ₂ and σ₁σ₂ (signed) of the Jacobian of its map, and the flipped triangles.
void measureTriangleDistortion(FlattenResult& result)
{
  const Index nF = result.mesh.numberOfFaces();
  for (Index f = 0; f < nF; ++f)
  {
    const TriangleMap map = measureTriangleMap(result.mesh, result.layout, f);
    result.areaDistortion[f] = map.areaRatio;
    if (!(map.areaRatio > 0.0))
    {
      ++result.flippedTriangles;
    }
    result.quasiConformalDistortion[f] = map.quasiConformal;
    result.maxQuasiConformalDistortion =
      std::max(result.maxQuasiConformalDistortion, result.quasiConformalDistortion[f]);
  }
}

/// Per vertex: the realized log scale factor u = ½ log(Σ area₂D / Σ area₃D) over its faces.
void measureLogConformalFactor(const FaceGeometry& geometry, FlattenResult& result)
{
  const TriangleMesh& flat = result.mesh;
  const Index nV = flat.numberOfVertices();
  const Index nF = flat.numberOfFaces();
  // Realized log scale per vertex: ½ log(Σ area₂D / Σ area₃D) over its faces.
  Eigen::VectorXd area3D = Eigen::VectorXd::Zero(nV), area2D = Eigen::VectorXd::Zero(nV);
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      area3D[flat.faces(f, c)] += geometry.areas[f];
      area2D[flat.faces(f, c)] += geometry.areas[f] * result.areaDistortion[f];
    }
  }
  Index counted = 0;
  for (Index v = 0; v < nV; ++v)
  {
    if (area3D[v] > 0.0)
    {
      const double u = area2D[v] > 0.0 ? 0.5 * std::log(area2D[v] / area3D[v])
                                       : -std::numeric_limits<double>::infinity();
      result.logConformalFactor[v] = u;
      result.meanAbsLogConformalFactor += std::abs(u);
      result.maxAbsLogConformalFactor = std::max(result.maxAbsLogConformalFactor, std::abs(u));
      ++counted;
    }
  }
  result.meanAbsLogConformalFactor /= std::max<Index>(counted, 1);
}

} // namespace

TriangleMap measureTriangleMap(const TriangleMesh& mesh, const Eigen::MatrixX2d& layout, Index f)
{
  const Eigen::Vector3d p0 = mesh.vertices.row(mesh.faces(f, 0)).transpose();
  const Eigen::Vector3d e1 = mesh.vertices.row(mesh.faces(f, 1)).transpose() - p0;
  const Eigen::Vector3d e2 = mesh.vertices.row(mesh.faces(f, 2)).transpose() - p0;
  // 3D edges in an orthonormal frame of the triangle's plane.
  const Eigen::Vector3d x = e1.normalized();
  const Eigen::Vector3d y = (e2 - e2.dot(x) * x).normalized();
  Eigen::Matrix2d source;
  source << e1.dot(x), e2.dot(x), e1.dot(y), e2.dot(y);
  Eigen::Matrix2d target;
  const Eigen::RowVector2d q0 = layout.row(mesh.faces(f, 0));
  target.col(0) = (layout.row(mesh.faces(f, 1)) - q0).transpose();
  target.col(1) = (layout.row(mesh.faces(f, 2)) - q0).transpose();
  const Eigen::Matrix2d jacobian = target * source.inverse();
  TriangleMap map;
  map.areaRatio = jacobian.determinant();
  // Singular values of a 2×2 matrix from its conformal and anti-conformal parts (no
  // cancellation for nearly conformal maps): σ₁,₂ = |conformal| ± |anti-conformal|.
  const double conformal =
    0.5 * std::hypot(jacobian(0, 0) + jacobian(1, 1), jacobian(1, 0) - jacobian(0, 1));
  const double antiConformal =
    0.5 * std::hypot(jacobian(0, 0) - jacobian(1, 1), jacobian(1, 0) + jacobian(0, 1));
  map.quasiConformal = map.areaRatio > 0.0
    ? (conformal + antiConformal) / std::abs(conformal - antiConformal)
    : std::numeric_limits<double>::infinity();
  return map;
}

void measureDistortion(FlattenResult& result)
{
  const TriangleMesh& flat = result.mesh;
  const Index nV = flat.numberOfVertices();
  const Index nF = flat.numberOfFaces();
  const FaceGeometry geometry = computeFaceGeometry(flat.vertices, flat.faces);
  result.logConformalFactor = Eigen::VectorXd::Zero(nV);
  result.quasiConformalDistortion = Eigen::VectorXd::Ones(nF);
  result.areaDistortion = Eigen::VectorXd::Ones(nF);
  measureTriangleDistortion(result);
  measureLogConformalFactor(geometry, result);
}

} // namespace flatten
} // namespace developability

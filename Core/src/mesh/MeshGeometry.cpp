#include "developability/mesh/MeshGeometry.h"

#include <Eigen/Geometry>

#include <cmath>

namespace developability
{

TriangleGeometry computeTriangleGeometry(
  const Eigen::Vector3d& fi, const Eigen::Vector3d& fj, const Eigen::Vector3d& fk)
{
  TriangleGeometry g;
  const Eigen::Vector3d eij = fj - fi;
  const Eigen::Vector3d ejk = fk - fj;
  const Eigen::Vector3d eki = fi - fk;
  const Eigen::Vector3d cross = eij.cross(-eki);
  const double doubleArea = cross.norm();
  g.area = 0.5 * doubleArea;
  if (doubleArea > 0.0)
  {
    g.normal = cross / doubleArea;
  }
  // θ at a corner between outgoing edges a and b: atan2(|a × b|, a·b); |a × b| = 2A for every
  // corner. The largest angle, opposite the longest edge, is π minus the other two: as accurate
  // in absolute terms (a few 1e-16) and a third fewer atan2 calls, the bulk of this function.
  const double opposite0 = ejk.squaredNorm();
  const double opposite1 = eki.squaredNorm();
  const double opposite2 = eij.squaredNorm();
  if (opposite0 >= opposite1 && opposite0 >= opposite2)
  {
    g.angles[1] = std::atan2(doubleArea, ejk.dot(-eij));
    g.angles[2] = std::atan2(doubleArea, eki.dot(-ejk));
    g.angles[0] = M_PI - g.angles[1] - g.angles[2];
  }
  else if (opposite1 >= opposite2)
  {
    g.angles[0] = std::atan2(doubleArea, eij.dot(-eki));
    g.angles[2] = std::atan2(doubleArea, eki.dot(-ejk));
    g.angles[1] = M_PI - g.angles[0] - g.angles[2];
  }
  else
  {
    g.angles[0] = std::atan2(doubleArea, eij.dot(-eki));
    g.angles[1] = std::atan2(doubleArea, ejk.dot(-eij));
    g.angles[2] = M_PI - g.angles[0] - g.angles[1];
  }
  return g;
}

Eigen::Vector3d triangleAreaGradient(
  const Eigen::Vector3d& fj, const Eigen::Vector3d& fk, const Eigen::Vector3d& normal)
{
  return 0.5 * normal.cross(fk - fj);
}

Eigen::Matrix3d triangleNormalJacobian(
  const Eigen::Vector3d& fj, const Eigen::Vector3d& fk, const Eigen::Vector3d& normal, double area)
{
  return ((fk - fj).cross(normal) / (2.0 * area)) * normal.transpose();
}

void tipAngleGradients(const Eigen::Vector3d& fi, const Eigen::Vector3d& fj,
  const Eigen::Vector3d& fk, const Eigen::Vector3d& normal, Eigen::Vector3d& gradientI,
  Eigen::Vector3d& gradientJ, Eigen::Vector3d& gradientK)
{
  const Eigen::Vector3d u = fj - fi;
  const Eigen::Vector3d w = fk - fi;
  gradientJ = -normal.cross(u) / u.squaredNorm();
  gradientK = normal.cross(w) / w.squaredNorm();
  gradientI = -(gradientJ + gradientK);
}

FaceGeometry computeFaceGeometry(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces)
{
  FaceGeometry geometry;
  updateFaceGeometry(vertices, faces, geometry);
  return geometry;
}

void updateFaceGeometry(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, FaceGeometry& geometry)
{
  const Index nF = static_cast<Index>(faces.rows());
  if (geometry.areas.size() != nF)
  {
    geometry.normals.resize(nF, 3);
    geometry.areas.resize(nF);
    geometry.angles.resize(nF, 3);
  }
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < nF; ++f)
  {
    const TriangleGeometry g = computeTriangleGeometry(vertices.row(faces(f, 0)).transpose(),
      vertices.row(faces(f, 1)).transpose(), vertices.row(faces(f, 2)).transpose());
    geometry.normals.row(f) = g.normal.transpose();
    geometry.areas[f] = g.area;
    geometry.angles.row(f) = g.angles.transpose();
  }
}

void updateFaceNormalsAndAreas(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, FaceGeometry& geometry)
{
  const Index nF = static_cast<Index>(faces.rows());
  if (geometry.areas.size() != nF)
  {
    geometry.normals.resize(nF, 3);
    geometry.areas.resize(nF);
  }
  geometry.angles.resize(0, 3);
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < nF; ++f)
  {
    // As computeTriangleGeometry(): the same cross product, so the same normal and area bits.
    const Eigen::Vector3d fi = vertices.row(faces(f, 0)).transpose();
    const Eigen::Vector3d eij = Eigen::Vector3d(vertices.row(faces(f, 1)).transpose()) - fi;
    const Eigen::Vector3d eki = fi - Eigen::Vector3d(vertices.row(faces(f, 2)).transpose());
    const Eigen::Vector3d cross = eij.cross(-eki);
    const double doubleArea = cross.norm();
    geometry.areas[f] = 0.5 * doubleArea;
    if (doubleArea > 0.0)
    {
      geometry.normals.row(f) = (cross / doubleArea).transpose();
    }
    else
    {
      geometry.normals.row(f).setZero();
    }
  }
}

Eigen::VectorXd computeAngleDefects(const FaceGeometry& geometry, const VertexStars& stars)
{
  const Index nV = stars.numberOfVertices();
  Eigen::VectorXd defects = Eigen::VectorXd::Zero(nV);
#pragma omp parallel for schedule(static)
  for (Index v = 0; v < nV; ++v)
  {
    if (stars.isBoundary(v) || stars.faceDegree(v) == 0)
    {
      continue;
    }
    double angleSum = 0.0;
    for (Index s = stars.offsets[v]; s < stars.offsets[v + 1]; ++s)
    {
      angleSum += geometry.angles(stars.faces[s], stars.corner[s]);
    }
    defects[v] = 2.0 * M_PI - angleSum; // Ω_i = 2π − Σ θ_i^jk
  }
  return defects;
}

Eigen::MatrixX3d angleDefectGradient(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces, const VertexStars& stars, Index v)
{
  Eigen::MatrixX3d gradient = Eigen::MatrixX3d::Zero(vertices.rows(), 3);
  if (stars.isBoundary(v))
  {
    return gradient;
  }
  for (Index s = stars.offsets[v]; s < stars.offsets[v + 1]; ++s)
  {
    const Index f = stars.faces[s];
    const int c = stars.corner[s];
    const Index i = faces(f, c);
    const Index j = faces(f, (c + 1) % 3);
    const Index k = faces(f, (c + 2) % 3);
    const Eigen::Vector3d fi = vertices.row(i).transpose();
    const Eigen::Vector3d fj = vertices.row(j).transpose();
    const Eigen::Vector3d fk = vertices.row(k).transpose();
    const TriangleGeometry g = computeTriangleGeometry(fi, fj, fk);
    Eigen::Vector3d gi, gj, gk;
    tipAngleGradients(fi, fj, fk, g.normal, gi, gj, gk);
    // ∇Ω_v = −Σ ∇θ_v^jk
    gradient.row(i) -= gi.transpose();
    gradient.row(j) -= gj.transpose();
    gradient.row(k) -= gk.transpose();
  }
  return gradient;
}

} // namespace developability

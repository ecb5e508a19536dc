#pragma once
/// @file MeshGeometry.h
/// Per-face normals N_ijk, areas A_ijk and tip angles θ_i^jk; per-vertex angle defect Ω_i; and
/// their derivatives with respect to the vertex positions (paper §3.1 and App. B.1).
///
/// Conventions: a triangle (f_i, f_j, f_k) is counter-clockwise; N = (f_j − f_i) × (f_k − f_i)
/// normalized; Jacobians are ∂(output)/∂(input) with output components as rows.

#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/TriangleMesh.h"

#include <Eigen/Core>

namespace developability
{

/// Two neighbouring faces whose unit normals meet at N·N below this fold onto each other (more
/// than about 154°): a fold no sheet can make inside a piece. Seam Cut (Seams mode) cuts along
/// such edges, crack gluing and piece merging never join across them, and the metrics count the
/// ones left inside pieces.
constexpr double foldNormalCosine = -0.9;

/// Area, unit normal and the three tip angles of one triangle.
struct TriangleGeometry
{
  double area = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  /// θ at corners i, j, k (computed with atan2, accurate for small and obtuse angles).
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();
};

/// Geometry of the triangle (f_i, f_j, f_k). A zero-area triangle gives a zero normal.
TriangleGeometry computeTriangleGeometry(
  const Eigen::Vector3d& fi, const Eigen::Vector3d& fj, const Eigen::Vector3d& fk);

/// ∇_{f_i} A_ijk = ½ N × (f_k − f_j)  (eq. 7).
Eigen::Vector3d triangleAreaGradient(
  const Eigen::Vector3d& fj, const Eigen::Vector3d& fk, const Eigen::Vector3d& normal);

/// ∂N_ijk/∂f_i = ((f_k − f_j) × N) Nᵀ / (2 A_ijk)  (eq. 8; the paper's factor 1/A there uses the
/// unnormalized area convention: with A the triangle area the factor is 1/(2A), checked against
/// finite differences). Row r = ∂N_r.
Eigen::Matrix3d triangleNormalJacobian(
  const Eigen::Vector3d& fj, const Eigen::Vector3d& fk, const Eigen::Vector3d& normal, double area);

/// Gradients of the tip angle θ_i^jk at corner i with respect to f_i, f_j, f_k (eq. 9, with the
/// 1/|e| magnitudes made explicit):
///   ∇_{f_j} θ = −N × (f_j − f_i) / |f_j − f_i|²,  ∇_{f_k} θ = N × (f_k − f_i) / |f_k − f_i|²,
///   ∇_{f_i} θ = −(∇_{f_j} θ + ∇_{f_k} θ).
void tipAngleGradients(const Eigen::Vector3d& fi, const Eigen::Vector3d& fj,
  const Eigen::Vector3d& fk, const Eigen::Vector3d& normal, Eigen::Vector3d& gradientI,
  Eigen::Vector3d& gradientJ, Eigen::Vector3d& gradientK);

/// Per-face geometry of a whole mesh.
struct FaceGeometry
{
  Eigen::MatrixX3d normals; ///< #F×3 unit normals N_ijk
  Eigen::VectorXd areas;    ///< #F areas A_ijk
  Eigen::MatrixX3d angles;  ///< #F×3 tip angles θ at corners 0, 1, 2
};

/// Normals, areas and tip angles of every face of (V, F). Parallel over faces.
FaceGeometry computeFaceGeometry(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces);

/// The same into existing buffers (resized only when the face count changed): no allocation in
/// repeated evaluations.
void updateFaceGeometry(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, FaceGeometry& geometry);

/// Normals and areas only, into existing buffers (for energies without tip angles: no atan2);
/// geometry.angles is left empty.
void updateFaceNormalsAndAreas(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, FaceGeometry& geometry);

/// Angle defect Ω_i = 2π − Σ θ_i^jk at interior vertices; 0 at boundary and isolated vertices.
Eigen::VectorXd computeAngleDefects(const FaceGeometry& geometry, const VertexStars& stars);

/// Gradient of Ω_v with respect to all vertex positions (−Σ ∇θ_v over the star of v), as a
/// #V×3 matrix (zero rows outside the star). Zero for boundary vertices (Ω is defined as 0 there).
Eigen::MatrixX3d angleDefectGradient(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces, const VertexStars& stars, Index v);

} // namespace developability

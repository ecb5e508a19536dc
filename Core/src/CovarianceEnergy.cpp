#include "developability/CovarianceEnergy.h"

#include "developability/Errors.h"
#include "developability/MeshGeometry.h"

#include <Eigen/Eigenvalues>

#include <Eigen/Geometry>
#include <algorithm>
#include <string>

namespace developability
{

void smallestEigenpair(
  const Eigen::Matrix3d& matrix, double& eigenvalue, Eigen::Vector3d& eigenvector)
{
  // Iterative tridiagonal QR: eigenvalues ascending, orthonormal eigenvector columns.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(matrix, Eigen::ComputeEigenvectors);
  eigenvalue = solver.eigenvalues()[0];
  eigenvector = solver.eigenvectors().col(0);
}

namespace
{

/// A_i = Σ θ_i^jk N_ijk N_ijkᵀ over the star of v (eq. 4).
Eigen::Matrix3d normalCovarianceMatrix(const VertexStars& stars, Index v,
  const Eigen::MatrixX3d& normals, const Eigen::MatrixX3d& angles)
{
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  for (Index s = stars.offsets[v]; s < stars.offsets[v + 1]; ++s)
  {
    const Index f = stars.faces[s];
    const Eigen::Vector3d N = normals.row(f).transpose();
    A.noalias() += angles(f, stars.corner[s]) * (N * N.transpose());
  }
  return A;
}

} // namespace

NormalCovariance computeNormalCovariance(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, const VertexStars& stars)
{
  const FaceGeometry geometry = computeFaceGeometry(vertices, faces);
  const Index nV = stars.numberOfVertices();
  NormalCovariance result;
  result.smallestEigenvalue = Eigen::VectorXd::Zero(nV);
  result.rulingDirection = Eigen::MatrixX3d::Zero(nV, 3);
#pragma omp parallel for schedule(static)
  for (Index v = 0; v < nV; ++v)
  {
    if (!hasEnergyTerm(stars, v))
    {
      continue;
    }
    double lambda = 0.0;
    Eigen::Vector3d x;
    smallestEigenpair(
      normalCovarianceMatrix(stars, v, geometry.normals, geometry.angles), lambda, x);
    result.smallestEigenvalue[v] = lambda;
    result.rulingDirection.row(v) = x.transpose();
  }
  return result;
}

CovarianceEnergy::CovarianceEnergy(const Eigen::MatrixX3i& faces, const VertexStars& stars)
  : VertexStarEnergy("CovarianceEnergy", faces, stars)
  , eigenvectors_(static_cast<size_t>(stars.numberOfVertices()), Eigen::Vector3d::Zero())
{
}

double CovarianceEnergy::evaluate(
  const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient, Eigen::VectorXd* vertexTerms)
{
  const Index nV = stars_.numberOfVertices();
  beginEvaluation(vertices); // N_ijk, A_ijk, θ

#pragma omp parallel for schedule(static)
  for (Index v = 0; v < nV; ++v)
  {
    if (!hasTerm_[v])
    {
      terms_[v] = 0.0;
      continue;
    }
    // λ_i = λ_min(A_i), A_i = Σ θ N Nᵀ (eq. 3–4), and its unit eigenvector x.
    smallestEigenpair(normalCovarianceMatrix(stars_, v, geometry_.normals, geometry_.angles),
      terms_[v], eigenvectors_[static_cast<size_t>(v)]);
  }
  if (gradient)
  {
    // eq. 10 through ∂λ/∂A = x xᵀ: ∂λ/∂N_f = 2θ (xᵀN) x, ∂λ/∂θ = (xᵀN)², face by face (the
    // three corners' owners share the face's geometry); a corner without a term gets zeros.
    const Index nF = static_cast<Index>(faces_.rows());
#pragma omp parallel for schedule(static)
    for (Index f = 0; f < nF; ++f)
    {
      const Eigen::Vector3d N = geometry_.normals.row(f).transpose();
      FaceSensitivity sensitivities[3];
      const FaceSensitivity* owners[3] = { nullptr, nullptr, nullptr };
      for (int c = 0; c < 3; ++c)
      {
        const Index v = faces_(f, c);
        if (!hasTerm_[v])
        {
          continue;
        }
        const Eigen::Vector3d& x = eigenvectors_[static_cast<size_t>(v)];
        const double xN = x.dot(N);
        sensitivities[c].normal = (2.0 * geometry_.angles(f, c) * xN) * x;
        sensitivities[c].cornerAngle = xN * xN;
        owners[c] = &sensitivities[c];
      }
      gradientBlocks_.setFaceContributions(f, owners, vertices, faces_, geometry_);
    }
  }
  return finishEvaluation(gradient, vertexTerms); // E^λ = Σ λ_i
}

} // namespace developability

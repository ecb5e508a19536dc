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
  : faces_(faces)
  , stars_(stars)
{
  const Index nV = stars.numberOfVertices();
  const Index nF = static_cast<Index>(faces.rows());
  hasTerm_.resize(static_cast<size_t>(nV));
  for (Index v = 0; v < nV; ++v)
  {
    hasTerm_[v] = hasEnergyTerm(stars, v) ? 1 : 0;
  }
  normals_.resize(nF, 3);
  areas_.resize(nF);
  angles_.resize(nF, 3);
  lambda_.resize(nV);
  eigenvectors_.resize(nV, 3);
  cornerGradients_.assign(static_cast<size_t>(27) * nF, 0.0);
}

double CovarianceEnergy::evaluate(
  const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient, Eigen::VectorXd* vertexTerms)
{
  const Index nV = stars_.numberOfVertices();
  const Index nF = static_cast<Index>(faces_.rows());
  if (vertices.rows() != nV)
  {
    throw InvalidInputError("CovarianceEnergy: expected " + std::to_string(nV) + " vertices, got " +
      std::to_string(vertices.rows()));
  }

  // Pass 1 (faces): N_ijk, A_ijk, θ.
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < nF; ++f)
  {
    const TriangleGeometry g = computeTriangleGeometry(vertices.row(faces_(f, 0)).transpose(),
      vertices.row(faces_(f, 1)).transpose(), vertices.row(faces_(f, 2)).transpose());
    normals_.row(f) = g.normal.transpose();
    areas_[f] = g.area;
    angles_.row(f) = g.angles.transpose();
  }

  // Pass 2 (vertices): λ_i = λ_min(A_i) and its eigenvector x_i (eq. 3–4).
#pragma omp parallel for schedule(static)
  for (Index v = 0; v < nV; ++v)
  {
    if (!hasTerm_[v])
    {
      lambda_[v] = 0.0;
      eigenvectors_.row(v).setZero();
      continue;
    }
    double lambda = 0.0;
    Eigen::Vector3d x;
    smallestEigenpair(normalCovarianceMatrix(stars_, v, normals_, angles_), lambda, x);
    lambda_[v] = lambda;
    eigenvectors_.row(v) = x.transpose();
  }
  double total = 0.0;
  for (Index v = 0; v < nV; ++v)
  {
    total += lambda_[v]; // E^λ = Σ λ_i (sequential: identical for any thread count)
  }
  if (vertexTerms)
  {
    *vertexTerms = lambda_;
  }
  if (!gradient)
  {
    return total;
  }

  // Pass 3 (faces): for each corner c whose vertex i = F(f, c) has a term, the contribution of
  // this face to ∇_{f_p} λ_i for its three vertices p (eq. 10):
  //   (xᵀN)² ∇_{f_p} θ_i^jk + 2 θ_i^jk (xᵀN) (∂N/∂f_p)ᵀ x.
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < nF; ++f)
  {
    double* block = &cornerGradients_[static_cast<size_t>(27) * f];
    const Eigen::Vector3d N = normals_.row(f).transpose();
    const double area = areas_[f];
    const Eigen::Vector3d p[3] = { vertices.row(faces_(f, 0)).transpose(),
      vertices.row(faces_(f, 1)).transpose(), vertices.row(faces_(f, 2)).transpose() };
    // (∂N/∂f_t)ᵀ x = N ((e_t × N)·x) / (2A), e_t = f_{t+2} − f_{t+1} the edge opposite corner t.
    Eigen::Vector3d oppositeCrossN[3];
    for (int t = 0; t < 3; ++t)
    {
      oppositeCrossN[t] = (p[(t + 2) % 3] - p[(t + 1) % 3]).cross(N) / (2.0 * area);
    }
    for (int c = 0; c < 3; ++c)
    {
      const Index owner = faces_(f, c);
      double* ownerBlock = block + 9 * c;
      if (!hasTerm_[owner] || !(area > 0.0))
      {
        std::fill(ownerBlock, ownerBlock + 9, 0.0);
        continue;
      }
      const Eigen::Vector3d x = eigenvectors_.row(owner).transpose();
      const double xN = x.dot(N);
      const double theta = angles_(f, c);
      // ∇θ at corner c with respect to corners c, c+1, c+2.
      Eigen::Vector3d gradTheta[3];
      tipAngleGradients(p[c], p[(c + 1) % 3], p[(c + 2) % 3], N, gradTheta[c],
        gradTheta[(c + 1) % 3], gradTheta[(c + 2) % 3]);
      for (int t = 0; t < 3; ++t)
      {
        const Eigen::Vector3d g =
          (xN * xN) * gradTheta[t] + (2.0 * theta * xN * oppositeCrossN[t].dot(x)) * N;
        ownerBlock[3 * t + 0] = g[0];
        ownerBlock[3 * t + 1] = g[1];
        ownerBlock[3 * t + 2] = g[2];
      }
    }
  }

  // Pass 4 (vertices): gather ∂E/∂f_p = Σ over the faces of St(p) and their three owner corners.
  gradient->resize(nV, 3);
#pragma omp parallel for schedule(static)
  for (Index v = 0; v < nV; ++v)
  {
    double g0 = 0.0, g1 = 0.0, g2 = 0.0;
    for (Index s = stars_.offsets[v]; s < stars_.offsets[v + 1]; ++s)
    {
      const double* block = &cornerGradients_[static_cast<size_t>(27) * stars_.faces[s]];
      const int t = stars_.corner[s];
      for (int c = 0; c < 3; ++c)
      {
        g0 += block[9 * c + 3 * t + 0];
        g1 += block[9 * c + 3 * t + 1];
        g2 += block[9 * c + 3 * t + 2];
      }
    }
    (*gradient)(v, 0) = g0;
    (*gradient)(v, 1) = g1;
    (*gradient)(v, 2) = g2;
  }
  return total;
}

} // namespace developability

#pragma once
/// @file CovarianceEnergy.h
/// The covariance energy E^λ = Σ_i λ_i, λ_i the smallest eigenvalue of the normal covariance matrix
/// A_i = Σ_{ijk ∈ St(i)} θ_i^jk N_ijk N_ijkᵀ (paper eq. 3–4), with the gradient of eq. 10.

#include "developability/energy/Energy.h"
#include "developability/energy/EnergyAssembly.h"

#include <Eigen/Core>

#include <vector>

namespace developability
{

/// Smallest eigenvalue and a unit eigenvector of a symmetric 3×3 matrix: a closed-form start
/// (trigonometric eigenvalues, cross-product eigenvectors) polished by cyclic Jacobi rotations to
/// off-diagonal entries below 1e-18 |A|. As accurate as Eigen's iterative QR solver — also for
/// nearly repeated eigenvalues, the hinge case where the closed form alone loses half the digits
/// (§4.3 asks for an accurate solver) — at about 0.7 of its cost. Tested against it.
void smallestEigenpair(
  const Eigen::Matrix3d& matrix, double& eigenvalue, Eigen::Vector3d& eigenvector);

/// smallestEigenpair() of @p count matrices, a few side by side (their chains of divisions, square
/// roots and libm calls overlap): the same results bit for bit, in less time per matrix.
void smallestEigenpairs(
  const Eigen::Matrix3d* matrices, Index count, double* eigenvalues, Eigen::Vector3d* eigenvectors);

/// Per-vertex normal covariance analysis.
struct NormalCovariance
{
  Eigen::VectorXd smallestEigenvalue; ///< λ_i (0 where the vertex has no term)
  Eigen::MatrixX3d rulingDirection;   ///< unit eigenvector of λ_i; (0,0,0) where no term
};

/// λ_i and its eigenvector (the ruling direction at hinge vertices) for every vertex that has an
/// energy term (see hasEnergyTerm()); zeros elsewhere.
NormalCovariance computeNormalCovariance(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, const VertexStars& stars);

/// E^λ with analytic gradient (eq. 10): ∇λ_i = Σ_f (xᵀN_f)² ∇θ_i^f + 2 θ_i^f (xᵀN_f) (∇N_f)ᵀ x,
/// x the unit eigenvector of λ_i. Per evaluation: O(#F) work in parallel passes (faces, then
/// vertex eigenproblems writing their gradient slots, then the gather), buffers allocated once.
class CovarianceEnergy final : public VertexStarEnergy
{
public:
  CovarianceEnergy(const Eigen::MatrixX3i& faces, const VertexStars& stars);
  EnergyType type() const override { return EnergyType::Covariance; }
  double evaluate(const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient,
    Eigen::VectorXd* vertexTerms) override;

private:
  /// Adds face @p f's part of ∂E/∂f (its owners' terms) to the rows of its three vertices.
  void addFaceContributions(Index f, const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d& gradient) const;

  std::vector<Eigen::Vector3d> eigenvectors_; ///< scratch: x of λ_min(A_i) per vertex
  FaceColoring coloring_;                     ///< gradient assembly without per-face blocks
};

} // namespace developability

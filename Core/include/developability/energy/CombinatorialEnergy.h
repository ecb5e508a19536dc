#pragma once
/// @file CombinatorialEnergy.h
/// The combinatorial width energies of paper §4.1.1 and §4.1.4: E^P = Σ_i min_P π(P) (eq. 1–2,
/// gradient App. B.2) and its branching-free variant Σ_i min_P π^max(P) (eq. 5).
///
/// Conventions (where the paper leaves a choice):
/// - The bipartitions P = {F_1, F_2} of a vertex star St(i) are its splittings into two contiguous
///   (edge-connected) arcs of the cyclic face order of VertexStars, each of at least one face: a
///   star of k faces has k(k−1)/2 of them, enumerated by two cut positions 0 ≤ c_1 < c_2 < k
///   (F_1 = faces c_1 .. c_2−1, F_2 the complementary arc that wraps around), c_1 then c_2
///   ascending; ties of the minimum keep the first partition in that order.
/// - π(P) is the FIRST line of eq. 1, π(P) = Σ_{p=1,2} (1/n_p) Σ_{σ∈F_p} |N_σ − N̄_p|² with
///   N̄_p = (1/n_p) Σ_{σ∈F_p} N_σ. (The second line of eq. 1, over ordered pairs, equals twice
///   that.)
/// - Boundary vertices and vertices of fewer than four faces have no term (see hasEnergyTerm()).
///
/// Degenerate faces: a zero-area face keeps the normal N = 0 that FaceGeometry gives it and stays a
/// member of its arc: it counts in n_p and adds |0 − N̄_p|² to the deviation of π, and squared
/// distances |N_τ − 0|² to the pairs of π^max. Every term stays finite (n_p ≥ 1 always), though
/// it jumps when a face reaches zero area; the face's sensitivity is dropped by
/// VertexTermGradient::setFaceContribution(), which gives zero for a zero-area face. A nearly
/// degenerate face has a unit normal like any other; only its normal Jacobian (∝ 1/area) is large.

#include "developability/energy/Energy.h"
#include "developability/energy/EnergyAssembly.h"

#include <Eigen/Core>

#include <vector>

namespace developability
{

/// E^P = Σ_i E_i^P, E_i^P = min_{P} π(P) over the contiguous bipartitions of St(i) (eq. 1, first
/// line, and eq. 2), with the subgradient of App. B.2: the gradient of π at the minimizing
/// partition, ∂π/∂N_σ = (2/n_p)(N_σ − N̄_p) for σ ∈ F_p, chained through eq. 8.
///
/// Cost O(k²) per vertex of k faces: along the cyclic star, prefix sums of N_σ and |N_σ|² give
/// each arc's Σ_σ |N_σ − N̄|² = Σ|N_σ|² − |Σ N_σ|²/n in O(1); the value of the minimizing
/// partition is then recomputed in two passes (mean, then deviations) so that it is accurate and
/// non-negative near zero. Scratch (the prefix sums, one slot per star slot) is allocated once.
class CombinatorialEnergy final : public VertexStarEnergy
{
public:
  CombinatorialEnergy(const Eigen::MatrixX3i& faces, const VertexStars& stars);
  EnergyType type() const override { return EnergyType::Combinatorial; }
  double evaluate(const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient,
    Eigen::VectorXd* vertexTerms) override;

private:
  // Scratch, sized once.
  Eigen::MatrixX3d prefixNormalSum_; ///< per star slot s of v: Σ N over slots offsets[v] .. s
  Eigen::VectorXd prefixSquaredSum_; ///< per star slot s of v: Σ |N|² over slots offsets[v] .. s
};

/// Σ_i min_P π^max(P) over the same bipartitions, π^max(P) = max_{F_p ∈ P} max_{σ_1, σ_2 ∈ F_p}
/// |N_σ1 − N_σ2|² (eq. 5; an arc of one face has width 0). Subgradient (App. B.2, last sentence):
/// at the minimizing partition (first in the enumeration order on ties), the gradient of the
/// maximizing pair's |N_1 − N_2|² (F_1 before F_2 on ties, then the first pair in arc order):
/// ∂/∂N_1 = 2(N_1 − N_2), ∂/∂N_2 = −2(N_1 − N_2).
///
/// Cost O(k²) per vertex: the k×k squared distances d(a, b) once, then the width D of every cyclic
/// arc [a, b] by dynamic programming in the arc length, D[a, b] = max(D[a, b−1], D[a+1, b],
/// d(a, b)), then O(1) per partition. Scratch: two k_max×k_max tables and the star's k_max normals
/// per thread (k_max the largest star with a term), allocated in the constructor and regrown before
/// the parallel loop when the thread count grew.
class CombinatorialMaxEnergy final : public VertexStarEnergy
{
public:
  CombinatorialMaxEnergy(const Eigen::MatrixX3i& faces, const VertexStars& stars);
  EnergyType type() const override { return EnergyType::CombinatorialMax; }
  double evaluate(const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient,
    Eigen::VectorXd* vertexTerms) override;

private:
  /// Grows the per-thread scratch to @p numberOfThreads threads (never inside the parallel loop).
  void reserveThreadScratch(int numberOfThreads);
  /// Doubles of one thread's scratch: distances, arc widths, normals (2 k_max² + 3 k_max).
  size_t scratchPerThread() const
  {
    return static_cast<size_t>(maximalStarSize_) * static_cast<size_t>(2 * maximalStarSize_ + 3);
  }

  Index maximalStarSize_ = 0;
  // Scratch, sized once (per thread: distances, arc widths, the star's normals).
  std::vector<double> threadScratch_;
  int scratchThreads_ = 0;
};

} // namespace developability

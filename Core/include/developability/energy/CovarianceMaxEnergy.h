#pragma once
/// @file CovarianceMaxEnergy.h
/// The maximal covariance energy E^max = Σ_i λ_i^max with
///   λ_i^max = min_{|u|=1} max_{f ∈ St(i)} ⟨u, N_f⟩²                      (paper eq. 6)
/// (no angle weights), evaluated over the spherical Voronoi vertices of the sites ±N_f and
/// differentiated through the minimizing vertex (App. B.4, Fig. 28).
///
/// Evaluation. φ(u) = max_f ⟨u, N_f⟩² = cos²(geodesic distance from u to the nearest site ±N_f)
/// is piecewise smooth over the spherical Voronoi cells of the sites; its minimum lies at a
/// Voronoi vertex, the spherical circumcentre
///   v = w / |w|,  w = (b − a) × (c − a),
/// of a triple (a, b, c) of distinct sites. φ(v) = φ(−v) and the site set is symmetric, so the
/// triples are enumerated up to a global sign, in this order:
///  1. two distinct faces f < g with sites (N_f, −N_f, N_g): v ∝ N_f × N_g, the pole of the great
///     circle through N_f and N_g (these symmetric triples give λ = 0 at a hinge);
///  2. three distinct faces f < g < h with sites (N_f, ±N_g, ±N_h): 4 candidates per face triple;
///  3. only when every triple above is omitted (all normals parallel: a flat star), the direction
///     u ⟂ N_f of the triple (N_f, −N_f, e), N_f the first site and e the coordinate axis of
///     smallest |N_f| component (e is a constant, not a site).
/// λ^max is the smallest φ over these candidates. A candidate is rejected, before normalizing w,
/// as soon as ⟨w, a⟩² or some ⟨w, N_f⟩² reaches (best φ so far)·|w|²; survivors are evaluated in
/// full, so the reported value is exactly φ(v) at the reported direction v.
///
/// Degenerate handling ("to avoid a zero denominator we simply omit redundant sites"):
///  - zero-area faces (normal (0,0,0) in FaceGeometry) are no sites: they are skipped and get no
///    gradient. Nearly degenerate faces keep their (unit) normal and its large but finite
///    derivative ∂N/∂f ∝ 1/A.
///  - w is computed from the vertex of the chord triangle (a, b, c) opposite its longest chord (the
///    most accurate of the three equal expressions), and a triple is omitted when the sine of that
///    largest angle, |w| / (|d| |e|) with d, e the two chords at that vertex, is not above
///    kRedundantSiteSine = 1e-8. By the law of sines this sine is at least half the longest chord,
///    so only triples of (nearly) coincident sites are omitted: two identical sites (w = 0), or
///    three sites within 2e-8 of each other, whose circumcentre ≈ ±a has φ ≈ 1 and is never the
///    minimizer.
///
/// Subgradient. With v = w/|w| the minimizing circumcentre of the sites (a, b, c) = (σ_a N_a,
/// σ_b N_b, σ_c N_c) and M the maximizing normal at v (first face of the star attaining the
/// maximum), λ^max = ⟨v, N_M⟩² locally. By the chain rule, with g = (N_M − ⟨v, N_M⟩ v) / |w|:
///   ∂λ/∂a = 2⟨v, N_M⟩ (b − c) × g,  ∂λ/∂b = 2⟨v, N_M⟩ (c − a) × g,  ∂λ/∂c = 2⟨v, N_M⟩ (a − b) × g,
///   ∂λ/∂N_M = 2⟨v, N_M⟩ v,
/// and ∂λ/∂N_f sums σ ∂λ/∂(σ N_f) over every occurrence of f (a face may occur twice in a triple
/// and again as M; the constant axis e of case 3 has none). Ties: the first minimal candidate in
/// enumeration order and the first maximizing face in star order.

#include "developability/energy/Energy.h"
#include "developability/energy/EnergyAssembly.h"

#include <Eigen/Core>

#include <vector>

namespace developability
{

/// Sites whose chord triangle has largest-angle sine at most this value are omitted (see above).
constexpr double kRedundantSiteSine = 1e-8;

/// Stars of up to this many faces enumerate every triple (O(k³) candidates, O(k⁴) work); larger
/// ones (cone apexes, fans) take their candidates from the convex hull of the sites ±N_f, whose
/// facets' circumcentres are the spherical Voronoi vertices: O(k²) work. Both evaluate φ exactly
/// at every candidate they keep.
constexpr int kEnumeratedStarSize = 24;

/// The minimizer of φ(u) = max_f ⟨u, N_f⟩² over the Voronoi-vertex candidates of one star.
struct MaximalCovarianceSolution
{
  double value = 0.0;                                  ///< λ^max = φ(direction)
  Eigen::Vector3d direction = Eigen::Vector3d::Zero(); ///< unit minimizer v (sign arbitrary)
  /// The sites (a, b, c) whose circumcentre is v, as signed normals σ N (w = (b − a) × (c − a)).
  Eigen::Vector3d sites[3] = { Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
    Eigen::Vector3d::Zero() };
  int siteNormal[3] = { -1, -1, -1 }; ///< index of the normal of each site; −1 for a constant axis
  double siteSign[3] = { 0.0, 0.0, 0.0 }; ///< σ of each site (site = σ N)
  double circumcentreNorm = 0.0;          ///< |w| = |(b − a) × (c − a)|
  int maximizingNormal = -1; ///< index of M; −1 when the star has no site (value 0, no gradient)
};

/// λ^max of the unit normals @p normals[0 .. count) (eq. 6, App. B.4); zero vectors (zero-area
/// faces) are skipped. Up to kEnumeratedStarSize faces: every triple, on the stack, no
/// allocation; beyond: the hull's candidates (O(count²) work).
MaximalCovarianceSolution minimizeMaximalCovariance(const Eigen::Vector3d* normals, int count);

/// Adds ∂λ^max/∂N_f of @p solution (see the file comment) to @p gradient[f] for f in [0, count),
/// treating each normal as a free vector of R³ (the face chain rule projects onto the sphere).
void addMaximalCovarianceNormalGradient(const Eigen::Vector3d* normals,
  const MaximalCovarianceSolution& solution, Eigen::Vector3d* gradient);

/// E^max = Σ_i λ_i^max (eq. 6) with the subgradient of App. B.4 (see the file comment) fed to the
/// face chain rule of App. B.1 as ∂λ_i/∂N_f. Vertices without a term (hasEnergyTerm()) contribute
/// 0. Per evaluation: face geometry, then a parallel pass over vertices (candidate enumeration,
/// O(k⁴) for a star of k faces, and gradient slots), then the gather; buffers allocated once.
class CovarianceMaxEnergy final : public VertexStarEnergy
{
public:
  CovarianceMaxEnergy(const Eigen::MatrixX3i& faces, const VertexStars& stars);
  EnergyType type() const override { return EnergyType::CovarianceMax; }
  double evaluate(const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient,
    Eigen::VectorXd* vertexTerms) override;

  /// The unit minimizer v of φ at each vertex from the last evaluate() ((0,0,0) where no term):
  /// λ_i^max = max_f ⟨v, N_f⟩² exactly.
  const Eigen::MatrixX3d& minimizingDirections() const { return directions_; }

private:
  // Scratch, sized once. Star slots offsets[v] .. offsets[v+1] belong to vertex v alone.
  std::vector<Eigen::Vector3d> slotNormals_;
  std::vector<Eigen::Vector3d> slotNormalGradients_;
  Eigen::MatrixX3d directions_;
};

} // namespace developability

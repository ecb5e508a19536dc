#pragma once
/// @file IntrinsicEnergy.h
/// The intrinsic developability energies of paper App. B.5: the face normals of each vertex star
/// are log-mapped into the tangent plane of the area-weighted vertex normal, and the width of the
/// resulting planar polygon is measured either by the covariance of its points (App. B.5) or by
/// the minimum width of their convex hull (App. B.5.1).
///
/// Log map (App. B.5). At vertex i let N_i = Σ_f A_f N_f / |Σ_f A_f N_f| over f ∈ St(i) (A_f N_f
/// = ½ (f_j − f_i) × (f_k − f_i), the area vector). For a face f of the star, with
/// φ_f = atan2(|N_i × N_f|, N_i·N_f) the angle from N_i to N_f and
/// v_f = (N_f − ⟨N_f, N_i⟩ N_i) / |N_f − ⟨N_f, N_i⟩ N_i|, the log-mapped normal is
/// Ñ_f = φ_f v_f = log_{N_i}(N_f), a tangent vector at N_i (Ñ_f = 0 when N_f = N_i). It is computed
/// as (φ_f / sin φ_f)(N_f − ⟨N_f, N_i⟩ N_i), with φ/sin φ → 1 as φ → 0, so it stays smooth and
/// accurate near φ = 0. The points are expressed in an orthonormal basis (t_1, t_2) of the tangent
/// plane of N_i; both energies are invariant under rotations of that basis.
///
/// Degenerate handling (no NaN/Inf anywhere):
/// - zero-area faces (FaceGeometry gives them the normal (0,0,0)) are left out of the point set;
///   their area vector is zero, so they do not contribute to N_i either (and VertexTermGradient
///   drops the ∂(A_f N_f)/∂f term of an exactly zero-area face). Nearly degenerate faces
///   are kept (their normal is well defined; their sensitivities grow like 1/A, as they should);
/// - a face whose normal lies on the log map's cut locus, N_f = −N_i up to |N_i × N_f| ≤ 1e-12
///   (only in folded-over stars), is left out of the point set: its direction v_f is undefined;
/// - a vertex whose summed area vector vanishes, |Σ A_f N_f| ≤ 1e-14 Σ A_f (so N_i is undefined),
///   gets the term 0 and no gradient contribution.

#include "developability/energy/Energy.h"
#include "developability/energy/EnergyAssembly.h"

#include <Eigen/Core>

#include <vector>

namespace developability
{

/// Smallest eigenvalue and unit eigenvector of the 2×2 weighted scatter matrix
/// Ã = Σ_j w_j x_j x_jᵀ of the points x_j (columns of @p points), w_j ≥ 0.
/// Accurate for nearly singular Ã (the hinge case): the determinant is accumulated as the
/// Cauchy–Binet sum det Ã = Σ_{j<l} w_j w_l (x_j × x_l)² of non-negative terms, so
/// λ_min = det Ã / λ_max keeps its relative accuracy down to λ_min = 0 (collinear points give
/// exactly 0 when their cross products vanish exactly). The eigenvector is (−sin ψ, cos ψ) with
/// ψ = ½ atan2(2 Ã_01, Ã_00 − Ã_11). All points zero gives λ_min = 0 and the eigenvector (0, 1).
void smallestWeightedScatterEigenpair(const Eigen::Ref<const Eigen::Matrix2Xd>& points,
  const Eigen::Ref<const Eigen::VectorXd>& weights, double& eigenvalue,
  Eigen::Vector2d& eigenvector);

/// The minimum width of the convex hull of a planar point set (App. B.5.1) and the configuration
/// attaining it.
struct MinimumWidth2D
{
  double squaredWidth = 0.0; ///< min_{|u|=1} (max_j ⟨x_j, u⟩ − min_j ⟨x_j, u⟩)²
  Eigen::Vector2d direction = Eigen::Vector2d::Zero(); ///< the minimizing unit u (0 if none)
  int edgeStart = -1; ///< a of the minimizing pair (a, b): u ⟂ x_b − x_a (−1 if none)
  int edgeEnd = -1;   ///< b of the minimizing pair
  int maximizer = -1; ///< argmax_j ⟨x_j, u⟩ (lowest index on ties)
  int minimizer = -1; ///< argmin_j ⟨x_j, u⟩ (lowest index on ties)
};

/// Minimum width of the convex hull of the columns x_j of @p points (no ± symmetrization):
/// min over pairs a < b of the width in the unit direction u_ab = R(x_b − x_a)/|x_b − x_a|
/// (R the rotation by +90°, the altitude direction), which attains the minimum since the optimal
/// direction is perpendicular to a hull edge. O(k³), no allocation. Ties: the first pair in
/// lexicographic (a, b) order with the smallest width, and the lowest index for max / min.
/// Pairs with |x_b − x_a| ≤ 1e-13 are treated as coincident and skipped; when every pair is
/// coincident (all points equal, or fewer than two points) the width is 0 with direction 0.
MinimumWidth2D computeMinimumWidth(const Eigen::Ref<const Eigen::Matrix2Xd>& points);

/// The frame of one log-mapped vertex star: N_i, the tangent basis, |Σ A_f N_f| and the number of
/// points Ñ_f.
struct IntrinsicStarFrame
{
  Eigen::Vector3d vertexNormal = Eigen::Vector3d::Zero(); ///< N_i
  Eigen::Vector3d tangent1 = Eigen::Vector3d::Zero();     ///< t_1 ⟂ N_i
  Eigen::Vector3d tangent2 = Eigen::Vector3d::Zero();     ///< t_2 = N_i × t_1
  double areaVectorNorm = 0.0;                            ///< |Σ_f A_f N_f|
  int pointCount = 0; ///< points Ñ_f (faces of the star minus the excluded ones)
  bool valid = false; ///< false when N_i is undefined (then pointCount = 0)
};

/// Log-mapped face normals Ñ_f of every vertex star (App. B.5), and the chain rule from
/// sensitivities ∂E_i/∂Ñ_f, ∂E_i/∂θ_i^f back to the face sensitivities of EnergyAssembly.h.
/// The points of vertex v occupy the star slot range offsets[v] .. offsets[v] + pointCount
/// (in star order, excluded faces skipped), so different vertices may be processed in parallel;
/// all buffers are allocated by the constructor.
///
/// Chain rule (derived from Ñ = log_{N_i}(N_f), with c = cos φ, s = sin φ, v = v_f and
/// n = N_i × v): for tangent perturbations,
///   dÑ = (v μᵀ + (φ/s) n nᵀ) dN_f − (v vᵀ + (φ c/s) n nᵀ) dN_i,   μ = c v − s N_i,
/// and dN_i = (I − N_i N_iᵀ) d(Σ A_f N_f) / |Σ A_f N_f|. (Paper eq. 11 writes μ_i μ_fᵀ for the
/// first N_i term; on the tangent plane of N_i that is c v vᵀ, whereas the derivative of φ along
/// v is exactly −1, checked against finite differences.) The basis (t_1, t_2) rotates with N_i,
/// which does not change rotation-invariant energies.
class LogMappedStarNormals
{
public:
  LogMappedStarNormals(const Eigen::MatrixX3i& faces, const VertexStars& stars);

  /// Computes N_i, the basis and the points Ñ_f (with their corner angles θ_i^f as weights) of
  /// the star of @p v; clears the point sensitivities of v.
  IntrinsicStarFrame map(Index v, const FaceGeometry& geometry);

  /// The points Ñ_f of @p v (2 × pointCount, tangent coordinates), valid after map().
  Eigen::Ref<const Eigen::Matrix2Xd> points(Index v, const IntrinsicStarFrame& frame) const
  {
    return points_.middleCols(stars_.offsets[v], frame.pointCount);
  }
  /// The corner angles θ_i^f of the points of @p v, in the same order.
  Eigen::Ref<const Eigen::VectorXd> weights(Index v, const IntrinsicStarFrame& frame) const
  {
    return weights_.segment(stars_.offsets[v], frame.pointCount);
  }

  /// Adds ∂E_v/∂Ñ (tangent coordinates) and ∂E_v/∂θ for point @p point of @p v.
  void addPointSensitivity(
    Index v, int point, const Eigen::Vector2d& pointGradient, double cornerAngleSensitivity);

  /// Writes, for every face slot of v, its FaceSensitivity (∂E_v/∂N_f, ∂E_v/∂(A_f N_f),
  /// ∂E_v/∂θ_v^f) into @p blocks, by the chain rule above from the sensitivities added since
  /// map(). For an invalid frame every slot of v is cleared.
  void writeFaceContributions(Index v, const IntrinsicStarFrame& frame,
    const Eigen::MatrixX3d& vertices, const FaceGeometry& geometry,
    VertexTermGradient& blocks) const;

private:
  const Eigen::MatrixX3i& faces_;
  const VertexStars& stars_;
  // Per point (star slot range of its vertex, compacted): Ñ, θ, the tangent coordinates
  // a = (t_1·N_f, t_2·N_f), cos φ, φ/sin φ, and the sensitivities.
  Eigen::Matrix2Xd points_;
  Eigen::VectorXd weights_;
  Eigen::Matrix2Xd tangentCoordinates_;
  Eigen::VectorXd cosines_;
  Eigen::VectorXd angleOverSines_;
  Eigen::Matrix2Xd pointGradients_;
  Eigen::VectorXd cornerAngleSensitivities_;
  std::vector<char> slotHasPoint_; ///< per star slot: 1 if its face gave a point
};

/// Intrinsic covariance energy (App. B.5): E = Σ_i λ_min(Ã_i), Ã_i = Σ_{f ∈ St(i)} θ_i^f Ñ_f Ñ_fᵀ
/// the 2×2 matrix in the tangent plane of N_i (mirroring eq. 4). Gradient: by the envelope theorem
/// dλ = uᵀ dÃ u with u the unit eigenvector of λ_min, i.e. ∂λ/∂Ñ_f = 2 θ_i^f ⟨Ñ_f, u⟩ u and
/// ∂λ/∂θ_i^f = ⟨Ñ_f, u⟩² (eq. 10 with Ñ for N), chained through the log map (see
/// LogMappedStarNormals). Smooth away from repeated eigenvalues.
class IntrinsicCovarianceEnergy final : public VertexStarEnergy
{
public:
  IntrinsicCovarianceEnergy(const Eigen::MatrixX3i& faces, const VertexStars& stars);
  EnergyType type() const override { return EnergyType::IntrinsicCovariance; }
  double evaluate(const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient,
    Eigen::VectorXd* vertexTerms) override;

private:
  LogMappedStarNormals logMap_; ///< scratch, sized once
};

/// Intrinsic maximum-width energy (App. B.5.1): E = Σ_i w_i² with w_i the minimum width of
/// the convex hull of the points {Ñ_f : f ∈ St(i)} ⊂ R² (no ± symmetrization), i.e.
/// w_i² = min_{|u|=1} max_{f,g} ⟨Ñ_f − Ñ_g, u⟩², evaluated by computeMinimumWidth().
/// Subgradient: the gradient of the maximizing term h² = ⟨Ñ_M − Ñ_m, u_ab⟩² at the minimizing pair
/// (a, b), including du_ab = −ŵ ⟨u_ab, dw⟩ / |w| (w = Ñ_b − Ñ_a, ŵ = w/|w|; the paper's
/// ∇_{x_a} u* = −(1/|w|³)(N_i × w) wᵀ is the same map in transposed layout, up to the orientation
/// of u), chained through the log map. Where the minimizing edge (a, b) supports the hull, the
/// extreme on its side is a or b (⟨Ñ_a, u⟩ = ⟨Ñ_b, u⟩); either choice gives the same gradient.
/// It is the gradient wherever the minimizing pair and the opposite extreme point are unique.
class IntrinsicMaxWidthEnergy final : public VertexStarEnergy
{
public:
  IntrinsicMaxWidthEnergy(const Eigen::MatrixX3i& faces, const VertexStars& stars);
  EnergyType type() const override { return EnergyType::IntrinsicMaxWidth; }
  double evaluate(const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient,
    Eigen::VectorXd* vertexTerms) override;

private:
  LogMappedStarNormals logMap_; ///< scratch, sized once
};

} // namespace developability

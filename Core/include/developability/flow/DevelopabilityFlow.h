#pragma once
/// @file DevelopabilityFlow.h
/// The driver of the developability flow (paper §4.2, §4.3, §5.2): validate the input, normalize it
/// (centred, unit bounding-box diagonal, so that step sizes and tolerances are scale free), descend
/// on the selected energy with the selected optimizer, flip or collapse small-angle triangles when
/// they appear, subdivide and continue for the requested number of levels, map the result back and
/// evaluate the per-vertex outputs (E_i, Ω_i, rulings).

#include "developability/energy/Energy.h"
#include "developability/optim/Optimizer.h"
#include "developability/Progress.h"
#include "developability/mesh/TriangleMesh.h"

#include <functional>
#include <string>
#include <vector>

namespace developability
{

/// One recorded state of the flow (DevelopabilityFlowOptions::snapshotInterval): the mesh after
/// `iteration` accepted iterations counted across all levels, in the input's coordinates, with the
/// per-vertex outputs (E_i, Ω_i, rulings) evaluated on it.
struct DevelopabilityFlowSnapshot
{
  int iteration = 0; ///< accepted iterations so far, over all levels (0: the input)
  int level = 0;     ///< subdivisions performed before it
  /// The result itself (the last call of a run): the mesh after the final remeshing, equal to
  /// DevelopabilityFlowResult::mesh. It supersedes an earlier snapshot of the same iteration.
  bool final = false;
  TriangleMesh mesh;
  Eigen::VectorXd vertexEnergy;      ///< per-vertex term E_i of the selected energy
  Eigen::VectorXd gaussianCurvature; ///< angle defect Ω_i (0 on the boundary)
  Eigen::MatrixX3d rulingDirection;  ///< unit eigenvector of λ_min(A_i); 0 where no term
  double totalEnergy = 0.0; ///< Σ_i E_i: DevelopabilityFlowResult::energyHistory[iteration]
  /// For each vertex / face, the input vertex / face it descends from (as in the result).
  std::vector<Index> vertexOrigin;
  std::vector<Index> faceOrigin;
};

/// The optimizer is interrupted for remeshing when a corner falls below this fraction of
/// DevelopabilityFlowOptions::remeshMinimumAngle; each remeshing repairs every corner below the
/// full angle. The band between the two spares the flow a restart for every corner that crosses
/// the threshold (measured on the bunny: see the README), while the line search (§4.3) only
/// suffers from far smaller angles.
constexpr double remeshTriggerFraction = 0.5;

/// A level after the first (a subdivided one) ends once its energy fell by less than
/// levelStallFraction over its last levelStallWindow accepted iterations: the coarse levels have
/// done the shape's work, and the finer ones reach their flatness in a few tens of iterations
/// (measured on the bunny at SubdivisionLevels 2: 91.9 % of the interior vertices flat after 10
/// iterations of the finest level, 91.8 % after all 200, at 2.7 % of its energy drop in the last
/// 150 of them).
constexpr double levelStallFraction = 0.01;
constexpr int levelStallWindow = 10;

struct DevelopabilityFlowOptions
{
  EnergyType energyType = EnergyType::Covariance;
  OptimizerType optimizer = OptimizerType::LBFGS;
  /// Accepted steps per resolution level, at most (a level after the first also ends when its
  /// energy stalls: levelStallFraction). 0 = evaluate only: no iteration, no remeshing, no
  /// subdivision; the output is the input, vertex for vertex.
  int maximumIterations = 200;
  /// Stop a level when |∇E| ≤ gradientTolerance · |∇E| at the start of that level.
  double gradientTolerance = 1e-3;
  /// L > 0: the coarse-to-fine schedule of §4.2/§5.2, optimize, 4-1 subdivide, optimize, … L times.
  /// Default 2 by measurement (README): the only level count at which every test mesh's energy
  /// drops tenfold (L = 1 leaves the torus at 6.6×).
  int subdivisionLevels = 2;
  /// Flip the longest edge of triangles with two small angles, collapse the short edge of
  /// triangles with one (§4.3), for every corner below remeshMinimumAngle: when a corner falls
  /// below remeshTriggerFraction × remeshMinimumAngle during a level (then the optimizer stops,
  /// the mesh is repaired and the optimizer restarts), and at the end of each level.
  bool remesh = true;
  /// Radians. Default 2° by measurement (README): against 0.5° it removes the caps (corners up to
  /// 178.8°) whose negative cotangent weights fold Flatten's layout, lowers the energy of every
  /// test mesh but the torus (equal) and ends the bunny's 200 coarse iterations at Σλ 9.33.
  double remeshMinimumAngle = 2.0 * 3.14159265358979323846 / 180.0;
  /// Weight w of the fidelity penalty w Σ_i a_i |f_i − f_i⁰|² (a_i: the vertex's area relative to
  /// the mean vertex area, so the a_i average 1 and the penalty is a sum over vertices like the
  /// energies; f⁰: the start positions, subdivided with the mesh), in coordinates normalized to a
  /// unit bounding-box diagonal. 0 = the paper's pure flow; ~10–100 visibly holds the shape.
  double fidelityWeight = 0.0;
  /// Displacement limit d, as a fraction of the input's bounding-box diagonal (0 = no limit): a
  /// stiff penalty displacementLimitPenalty() beyond d keeps every vertex within about d of its
  /// start position (subdivided with the mesh), and so within about d of the input surface; a
  /// vertex that remeshing collapses away hands its start position to the vertex it merged into,
  /// which then stays within about d of it too, so the input's tips and corners stay within d of
  /// the result (the symmetric distance).
  /// The pure flow grows SPIKE vertices (§4.1, Fig. 9–10) at horns, fins and fingertips that end
  /// 3.7–6.8 % of the diagonal away (measured, default flow on spot, fish, hand, torus); with
  /// 0.02 every vertex stays within 2.0 % at a flat share 0–4 points lower.
  double maximumDisplacement = 0.02;
  /// Optional, #V or empty: non-zero entries never move (nor are they removed by remeshing).
  std::vector<char> fixedVertices;
  int lbfgsMemory = 8;    ///< L-BFGS pairs
  double stepSize = 1e-3; ///< FixedStep: largest move of one coordinate per step (unit diagonal)
  /// N > 0: call onSnapshot with the input (iteration 0), then after every accepted iteration
  /// whose global number is a multiple of N (before any remeshing that follows it), and last
  /// with the result (final = true). 0 (default) = no snapshots. Negative values are refused.
  int snapshotInterval = 0;
  /// Receives the snapshots in increasing iteration order (see snapshotInterval); may be empty.
  std::function<void(const DevelopabilityFlowSnapshot&)> onSnapshot;
};

struct DevelopabilityFlowResult
{
  TriangleMesh mesh;                 ///< the flowed mesh, in the input's coordinates
  Eigen::VectorXd vertexEnergy;      ///< per-vertex term E_i of the selected energy
  Eigen::VectorXd gaussianCurvature; ///< angle defect Ω_i (0 on the boundary)
  Eigen::MatrixX3d rulingDirection;  ///< unit eigenvector of λ_min(A_i); 0 where no term
  double totalEnergy = 0.0;          ///< Σ_i E_i of the output
  /// The energy Σ_i E_i: initially, then after every accepted iteration, across all levels (a
  /// subdivision or remeshing starts the next value from the changed mesh).
  std::vector<double> energyHistory;
  int iterations = 0;     ///< accepted iterations over all levels
  int evaluations = 0;    ///< energy evaluations
  int levels = 0;         ///< subdivisions performed
  int flips = 0;          ///< remeshing edge flips
  int collapses = 0;      ///< remeshing edge collapses
  bool converged = false; ///< the last level stopped by the gradient tolerance or stagnation
  bool aborted = false;   ///< stopped through Progress::shouldAbort (result = best mesh so far)
  StopReason stopReason = StopReason::MaximumIterations; ///< of the last level
  /// For each output vertex / face, the input vertex / face it descends from (identity when the
  /// connectivity did not change): used to carry input attributes over.
  std::vector<Index> vertexOrigin;
  std::vector<Index> faceOrigin;
  bool connectivityChanged = false;
};

/// Runs the flow on @p input.
/// Preconditions: a valid manifold, consistently oriented triangle mesh (see
/// validateTriangleMesh()); throws InvalidInputError / TopologyError naming the problem otherwise,
/// and InvalidInputError for bad options (unknown energy or optimizer, negative levels, a
/// negative snapshotInterval, a fixedVertices array of the wrong size). An empty mesh gives an
/// empty result. Energies are scale invariant, so the reported values do not depend on the
/// normalization.
/// Stiffness of the displacement limit (unit-diagonal coordinates): a vertex 0.1 % of the
/// diagonal beyond the limit costs 0.01, as much as a clearly non-developable vertex term.
constexpr double displacementLimitStiffness = 1e4;

/// The penalty of FlowOptions::maximumDisplacement: K Σ_i max(0, |f_i − f_i⁰| − d)² with
/// K = displacementLimitStiffness, f⁰ = @p anchor, d = @p limit (C¹: zero inside the limit).
/// Adds its gradient to @p gradient when given (#V×3, not cleared). @p limit ≤ 0: 0.
double displacementLimitPenalty(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3d& anchor,
  double limit, Eigen::MatrixX3d* gradient);

/// The same, plus K Σ_k max(0, |f_{o_k} − a_k| − d)² over the inherited anchors a_k =
/// @p inheritedAnchor row k of the vertices o_k = @p inheritedOwner[k]: the start positions of the
/// vertices that remeshing collapsed into o_k, so that the input's tips and corners stay within
/// the limit of the result even where their own vertex is gone.
double displacementLimitPenalty(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3d& anchor,
  const Eigen::MatrixX3d& inheritedAnchor, const std::vector<Index>& inheritedOwner, double limit,
  Eigen::MatrixX3d* gradient);

DevelopabilityFlowResult runDevelopabilityFlow(const TriangleMesh& input,
  const DevelopabilityFlowOptions& options, const Progress& progress = Progress());

} // namespace developability

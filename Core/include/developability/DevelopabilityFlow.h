#pragma once
/// @file DevelopabilityFlow.h
/// The driver of the developability flow (paper §4): validate the input, normalize it (centred,
/// unit bounding-box diagonal, so that step sizes and tolerances are scale free), descend on the
/// selected energy, map the result back and evaluate the per-vertex outputs of SPEC §4.

#include "developability/Energy.h"
#include "developability/Optimizer.h"
#include "developability/Progress.h"
#include "developability/TriangleMesh.h"

#include <string>
#include <vector>

namespace developability
{

struct DevelopabilityFlowOptions
{
  EnergyType energyType = EnergyType::Covariance;
  /// Accepted descent steps. 0 = evaluate only: the output is the input, vertex for vertex.
  int maximumIterations = 200;
  /// Stop when |∇E| ≤ gradientTolerance · |∇E| at the start (SPEC §3).
  double gradientTolerance = 1e-3;
};

struct DevelopabilityFlowResult
{
  TriangleMesh mesh;                 ///< the flowed mesh, in the input's coordinates
  Eigen::VectorXd vertexEnergy;      ///< per-vertex term E_i of the selected energy
  Eigen::VectorXd gaussianCurvature; ///< angle defect Ω_i (0 on the boundary)
  Eigen::MatrixX3d rulingDirection;  ///< unit eigenvector of λ_min(A_i); 0 where no term
  double totalEnergy = 0.0;          ///< Σ_i E_i of the output
  std::vector<double> energyHistory; ///< initial energy, then one value per accepted iteration
  int iterations = 0;
  int evaluations = 0;
  bool converged = false; ///< stopped by the gradient tolerance
  bool aborted = false;   ///< stopped through Progress::shouldAbort (result = best mesh so far)
  StopReason stopReason = StopReason::MaximumIterations;
};

/// Runs the flow on @p input.
/// Preconditions: a valid manifold, consistently oriented triangle mesh (see
/// validateTriangleMesh()); throws InvalidInputError / TopologyError naming the problem otherwise,
/// and InvalidInputError for an energy type this build does not implement.
/// An empty mesh gives an empty result. Energies are scale invariant, so the reported values do
/// not depend on the normalization.
DevelopabilityFlowResult runDevelopabilityFlow(const TriangleMesh& input,
  const DevelopabilityFlowOptions& options, const Progress& progress = Progress());

} // namespace developability

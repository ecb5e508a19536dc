#pragma once
/// @file FlowObjective.h
/// The function the flow minimizes (private to Core): the developability energy E(f) of one
/// topology plus the displacement-limit and fidelity penalties, on normalized coordinates, with
/// the gradient rows of fixed vertices zeroed.

#include "developability/energy/Energy.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/TriangleMesh.h"
#include "flow/FlowState.h"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <vector>

namespace developability
{

/// Vertex positions stored row by row: the layout of the optimizer's flat vector of unknowns.
using RowMajorPositions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// Connectivity, stars and energy of one topology (the energy keeps references to the first two).
struct TopologyState
{
  Eigen::MatrixX3i faces;
  HalfedgeMesh connectivity;
  VertexStars stars;
  std::unique_ptr<DevelopabilityEnergy> energy;
  Eigen::VectorXd areaShares;

  /// The topology of @p state's mesh with the energy @p type; area shares of its anchor.
  TopologyState(const FlowState& state, EnergyType type);
};

/// E(f) + displacement limit + w Σ a_i |f_i − f_i⁰|², an Objective for minimize() (wrap it with
/// std::ref: it keeps the energy alone of the last evaluated point).
class FlowObjective
{
public:
  /// The objective on @p topology with targets f⁰ = @p anchor (one row per vertex), the
  /// inherited anchors of the displacement limit (@p inheritedAnchor, of vertices
  /// @p inheritedOwner; FlowState), vertices marked in @p fixed held still, fidelity weight
  /// w = @p fidelityWeight and displacement limit @p maximumDisplacement (0: none). Keeps
  /// references to the first five.
  FlowObjective(const TopologyState& topology, const Eigen::MatrixX3d& anchor,
    const Eigen::MatrixX3d& inheritedAnchor, const std::vector<Index>& inheritedOwner,
    const std::vector<char>& fixed, double fidelityWeight, double maximumDisplacement);

  /// The value at the flat positions @p x, and its gradient into @p gradient when non-null.
  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd* gradient);

  /// Polled inside every evaluation of E (DevelopabilityEnergy::setAbortCheck): when it returns
  /// true, operator() throws OperationAborted, which stops the optimizer at its last accepted
  /// point. Other evaluations of the same energy (history, snapshots) are never interrupted.
  void setAbortCheck(std::function<bool()> check) { shouldAbort = std::move(check); }

  /// Some penalty is active, so the value differs from E alone.
  bool penalized() const { return weight > 0.0 || maximumDisplacement > 0.0; }
  /// E alone at the last evaluated point, for the history.
  double lastEnergy() const { return energyAtLastPoint; }

private:
  const TopologyState& topology;
  const Eigen::MatrixX3d& anchor;
  const Eigen::MatrixX3d& inheritedAnchor;
  const std::vector<Index>& inheritedOwner;
  const std::vector<char>& fixed;
  const double weight;
  const double maximumDisplacement;
  const Index vertexCount;
  Eigen::MatrixX3d positions;      ///< x as #V×3
  Eigen::MatrixX3d gradientMatrix; ///< the gradient as #V×3
  double energyAtLastPoint = 0.0;
  std::function<bool()> shouldAbort;
};

} // namespace developability

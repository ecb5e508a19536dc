#include "flow/FlowObjective.h"

#include "developability/flow/DevelopabilityFlow.h"
#include "developability/mesh/MeshGeometry.h"

#include <vector>

namespace developability
{
namespace
{

/// Each vertex's share a_i of the total area (⅓ of its faces' areas), Σ a_i = 1.
Eigen::VectorXd vertexAreaShares(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces)
{
  const FaceGeometry geometry = computeFaceGeometry(vertices, faces);
  Eigen::VectorXd shares = Eigen::VectorXd::Zero(vertices.rows());
  for (Index f = 0; f < static_cast<Index>(faces.rows()); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      shares[faces(f, c)] += geometry.areas[f] / 3.0;
    }
  }
  const double total = shares.sum();
  const double vertexCount = static_cast<double>(vertices.rows());
  return total > 0.0 ? Eigen::VectorXd(shares * (vertexCount / total)) : shares;
}

} // namespace

TopologyState::TopologyState(const FlowState& state, EnergyType type)
  : faces(state.mesh.faces)
  , connectivity(faces, state.mesh.numberOfVertices())
  , stars(buildVertexStars(connectivity))
  , energy(createEnergy(type, faces, stars))
  , areaShares(vertexAreaShares(state.anchor, faces))
{
}

FlowObjective::FlowObjective(const TopologyState& topology, const Eigen::MatrixX3d& anchor,
  const Eigen::MatrixX3d& inheritedAnchor, const std::vector<Index>& inheritedOwner,
  const std::vector<char>& fixed, double fidelityWeight, double maximumDisplacement)
  : topology(topology)
  , anchor(anchor)
  , inheritedAnchor(inheritedAnchor)
  , inheritedOwner(inheritedOwner)
  , fixed(fixed)
  , weight(fidelityWeight)
  , maximumDisplacement(maximumDisplacement)
  , vertexCount(anchor.rows())
  , positions(vertexCount, 3)
  , gradientMatrix(vertexCount, 3)
{
}

double FlowObjective::operator()(const Eigen::VectorXd& x, Eigen::VectorXd* gradient)
{
  const Index nV = vertexCount;
  positions = Eigen::Map<const RowMajorPositions>(x.data(), nV, 3);
  double value = 0.0;
  {
    // The abort check is the energy's only during this evaluation, also when it throws.
    struct AbortCheckScope
    {
      DevelopabilityEnergy& energy;
      ~AbortCheckScope() { energy.setAbortCheck({}); }
    } scope{ *topology.energy };
    scope.energy.setAbortCheck(shouldAbort);
    value = topology.energy->evaluate(positions, gradient ? &gradientMatrix : nullptr, nullptr);
  }
  energyAtLastPoint = value;
  value += displacementLimitPenalty(positions, anchor, inheritedAnchor, inheritedOwner,
    maximumDisplacement, gradient ? &gradientMatrix : nullptr);
  if (weight > 0.0)
  {
    const Eigen::MatrixX3d displacement = positions - anchor;
    value += weight * (displacement.rowwise().squaredNorm().transpose() * topology.areaShares)(0);
    if (gradient)
    {
      gradientMatrix +=
        2.0 * weight * (displacement.array().colwise() * topology.areaShares.array()).matrix();
    }
  }
  if (gradient)
  {
    // Fixed vertices do not move: their rows of the gradient are zeroed.
    for (Index v = 0; v < nV; ++v)
    {
      if (fixed[v])
      {
        gradientMatrix.row(v).setZero();
      }
    }
    gradient->resize(3 * nV);
    Eigen::Map<RowMajorPositions>(gradient->data(), nV, 3) = gradientMatrix;
  }
  return value;
}

namespace
{

/// K max(0, |f_v − a| − d)², its gradient added to row v of @p gradient when given.
double limitTerm(const Eigen::MatrixX3d& positions, Index v, const Eigen::RowVector3d& anchor,
  double limit, Eigen::MatrixX3d* gradient)
{
  const Eigen::RowVector3d displacement = positions.row(v) - anchor;
  const double distance = displacement.norm();
  if (!(distance > limit))
  {
    return 0.0;
  }
  const double excess = distance - limit;
  if (gradient)
  {
    gradient->row(v) += (2.0 * displacementLimitStiffness * excess / distance) * displacement;
  }
  return displacementLimitStiffness * excess * excess;
}

} // namespace

double displacementLimitPenalty(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3d& anchor,
  double limit, Eigen::MatrixX3d* gradient)
{
  return displacementLimitPenalty(
    positions, anchor, Eigen::MatrixX3d(0, 3), std::vector<Index>(), limit, gradient);
}

double displacementLimitPenalty(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3d& anchor,
  const Eigen::MatrixX3d& inheritedAnchor, const std::vector<Index>& inheritedOwner, double limit,
  Eigen::MatrixX3d* gradient)
{
  if (!(limit > 0.0))
  {
    return 0.0;
  }
  // Each vertex's own term in parallel (it writes only its own gradient row), summed in vertex
  // order: the same bits for any thread count.
  const Index nV = static_cast<Index>(positions.rows());
  std::vector<double> terms(static_cast<size_t>(nV));
#pragma omp parallel for schedule(static)
  for (Index v = 0; v < nV; ++v)
  {
    terms[static_cast<size_t>(v)] = limitTerm(positions, v, anchor.row(v), limit, gradient);
  }
  double penalty = 0.0;
  for (const double term : terms)
  {
    penalty += term;
  }
  for (Index k = 0; k < static_cast<Index>(inheritedOwner.size()); ++k)
  {
    penalty += limitTerm(positions, inheritedOwner[k], inheritedAnchor.row(k), limit, gradient);
  }
  return penalty;
}

} // namespace developability

#pragma once
/// @file Energy.h
/// The common interface of the developability energies of paper §4.1: each is a sum over vertices
/// of a per-vertex term E_i, none area-weighted.
///
/// Conventions: a vertex contributes no term of its own when it is a boundary vertex or
/// has fewer than four incident faces (valence-3 "triple points", §4.1.4); it still moves through
/// its neighbours' terms.

#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/TriangleMesh.h"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>

namespace developability
{

/// The energies of §4.1 / App. B, with their fixed enumeration values (the filters' and the
/// plugin's EnergyType).
enum class EnergyType : int
{
  Covariance = 0,          ///< E^λ, eq. 3–4, gradient eq. 10
  CovarianceMax = 1,       ///< λ^max, eq. 6, App. B.4
  Combinatorial = 2,       ///< E^P, eq. 1–2, App. B.2
  CombinatorialMax = 3,    ///< π^max, eq. 5
  IntrinsicCovariance = 4, ///< App. B.5
  IntrinsicMaxWidth = 5,   ///< App. B.5.1
};

/// The enumeration text ("Covariance", ...): the plugin's entry texts and the CLI's values.
const char* energyTypeName(EnergyType type);
/// Parses an enumeration text; returns false when @p text names no energy.
bool parseEnergyType(const std::string& text, EnergyType& type);
/// True for the energy types this build implements.
bool isEnergyTypeImplemented(EnergyType type);

/// True when vertex @p v has its own energy term: interior and at least four incident faces.
inline bool hasEnergyTerm(const VertexStars& stars, Index v)
{
  return !stars.isBoundary(v) && stars.faceDegree(v) >= 4;
}

/// A developability energy over a fixed connectivity. Implementations keep preallocated scratch
/// buffers, so evaluate() is not const and one object must not be evaluated from two threads at
/// once (it parallelizes internally with OpenMP; results do not depend on the thread count).
class DevelopabilityEnergy
{
public:
  virtual ~DevelopabilityEnergy() = default;
  virtual EnergyType type() const = 0;

  /// Evaluates the total energy Σ_i E_i at positions @p vertices (#V×3).
  /// @param gradient if non-null, receives ∂E/∂f (#V×3), a subgradient where E is not smooth.
  /// @param vertexTerms if non-null, receives the per-vertex terms E_i (#V; zero where omitted).
  virtual double evaluate(
    const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient, Eigen::VectorXd* vertexTerms) = 0;

  /// A callback evaluate() polls from the calling thread about every thousand vertices (a few
  /// milliseconds of work even at high valence); when it returns true, evaluate() stops and throws
  /// OperationAborted (the outputs are then unspecified). Empty (the default): never polled.
  void setAbortCheck(std::function<bool()> shouldAbort) { shouldAbort_ = std::move(shouldAbort); }

protected:
  std::function<bool()> shouldAbort_;
};

/// Creates the energy @p type over the connectivity (faces, stars). The faces and stars must
/// outlive the energy. Throws InvalidInputError for a type this build does not implement.
std::unique_ptr<DevelopabilityEnergy> createEnergy(
  EnergyType type, const Eigen::MatrixX3i& faces, const VertexStars& stars);

/// What one evaluation of a mesh gives per vertex: the outputs of the flow, computed without moving
/// anything (Seam Cut and the metrics evaluate meshes that did not come from the flow).
struct DevelopabilityEvaluation
{
  double totalEnergy = 0.0;          ///< Σ_i E_i
  Eigen::VectorXd vertexEnergy;      ///< E_i (#V; zero where the vertex has no term)
  Eigen::VectorXd gaussianCurvature; ///< Ω_i = 2π − Σθ at interior vertices, 0 on the boundary
  Eigen::MatrixX3d rulingDirection;  ///< unit eigenvector of λ_min(A_i), eq. 4; (0,0,0) w/o term
};

/// Evaluates the energy @p type (§4.1) on @p mesh and the angle defects Ω_i and ruling directions
/// r_i (eq. 4) at its vertices. Pre-condition: @p mesh is a valid manifold triangle mesh (validated
/// by the caller, once; a non-manifold connectivity throws TopologyError). The values are scale
/// invariant. Throws InvalidInputError for an energy type this build does not implement.
DevelopabilityEvaluation evaluateDevelopability(const TriangleMesh& mesh, EnergyType type);

/// The same at positions @p vertices (#V×3) of a connectivity whose @p stars and @p energy are
/// already built (on @p faces): what the flow evaluates for its snapshots without rebuilding them.
DevelopabilityEvaluation evaluateDevelopability(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces, const VertexStars& stars, DevelopabilityEnergy& energy);

} // namespace developability

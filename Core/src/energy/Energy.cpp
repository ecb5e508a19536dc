#include "developability/energy/Energy.h"

#include "developability/energy/CombinatorialEnergy.h"
#include "developability/energy/CovarianceEnergy.h"
#include "developability/energy/CovarianceMaxEnergy.h"
#include "developability/energy/IntrinsicEnergy.h"
#include "developability/Errors.h"
#include "developability/mesh/MeshGeometry.h"

#include "NameTable.h"

#include <array>
#include <string>

namespace developability
{
namespace
{
constexpr std::array<const char*, 6> kEnergyTypeNames = { "Covariance", "CovarianceMax",
  "Combinatorial", "CombinatorialMax", "IntrinsicCovariance", "IntrinsicMaxWidth" };
}

const char* energyTypeName(EnergyType type)
{
  return nameOf(kEnergyTypeNames, type);
}

bool parseEnergyType(const std::string& text, EnergyType& type)
{
  return parseName(kEnergyTypeNames, text, type);
}

bool isEnergyTypeImplemented(EnergyType type)
{
  const int value = static_cast<int>(type);
  return value >= static_cast<int>(EnergyType::Covariance) &&
    value <= static_cast<int>(EnergyType::IntrinsicMaxWidth);
}

std::unique_ptr<DevelopabilityEnergy> createEnergy(
  EnergyType type, const Eigen::MatrixX3i& faces, const VertexStars& stars)
{
  switch (type)
  {
    case EnergyType::Covariance:
      return std::make_unique<CovarianceEnergy>(faces, stars);
    case EnergyType::CovarianceMax:
      return std::make_unique<CovarianceMaxEnergy>(faces, stars);
    case EnergyType::Combinatorial:
      return std::make_unique<CombinatorialEnergy>(faces, stars);
    case EnergyType::CombinatorialMax:
      return std::make_unique<CombinatorialMaxEnergy>(faces, stars);
    case EnergyType::IntrinsicCovariance:
      return std::make_unique<IntrinsicCovarianceEnergy>(faces, stars);
    case EnergyType::IntrinsicMaxWidth:
      return std::make_unique<IntrinsicMaxWidthEnergy>(faces, stars);
    default:
      throw InvalidInputError("unknown energy type " + std::to_string(static_cast<int>(type)));
  }
}

DevelopabilityEvaluation evaluateDevelopability(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces, const VertexStars& stars, DevelopabilityEnergy& energy)
{
  DevelopabilityEvaluation evaluation;
  // E_i of the chosen energy, Ω_i from the tip angles, r_i from A_i = Σ θ N Nᵀ (eq. 4).
  evaluation.totalEnergy = energy.evaluate(vertices, nullptr, &evaluation.vertexEnergy);
  evaluation.gaussianCurvature = computeAngleDefects(computeFaceGeometry(vertices, faces), stars);
  evaluation.rulingDirection = computeNormalCovariance(vertices, faces, stars).rulingDirection;
  return evaluation;
}

DevelopabilityEvaluation evaluateDevelopability(const TriangleMesh& mesh, EnergyType type)
{
  const HalfedgeMesh connectivity(mesh.faces, mesh.numberOfVertices());
  const VertexStars stars = buildVertexStars(connectivity);
  const std::unique_ptr<DevelopabilityEnergy> energy = createEnergy(type, mesh.faces, stars);
  return evaluateDevelopability(mesh.vertices, mesh.faces, stars, *energy);
}

} // namespace developability

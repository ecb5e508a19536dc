#include "developability/Energy.h"

#include "developability/CovarianceEnergy.h"
#include "developability/Errors.h"

#include <array>

namespace developability
{
namespace
{
constexpr std::array<const char*, 6> kEnergyTypeNames = { "Covariance", "CovarianceMax",
  "Combinatorial", "CombinatorialMax", "IntrinsicCovariance", "IntrinsicMaxWidth" };
}

const char* energyTypeName(EnergyType type)
{
  const int index = static_cast<int>(type);
  return index >= 0 && index < static_cast<int>(kEnergyTypeNames.size()) ? kEnergyTypeNames[index]
                                                                         : "Unknown";
}

bool parseEnergyType(const std::string& text, EnergyType& type)
{
  for (size_t k = 0; k < kEnergyTypeNames.size(); ++k)
  {
    if (text == kEnergyTypeNames[k])
    {
      type = static_cast<EnergyType>(k);
      return true;
    }
  }
  return false;
}

bool isEnergyTypeImplemented(EnergyType type)
{
  return type == EnergyType::Covariance;
}

std::unique_ptr<DevelopabilityEnergy> createEnergy(
  EnergyType type, const Eigen::MatrixX3i& faces, const VertexStars& stars)
{
  switch (type)
  {
    case EnergyType::Covariance:
      return std::make_unique<CovarianceEnergy>(faces, stars);
    default:
      throw InvalidInputError(std::string("energy type ") + energyTypeName(type) +
        " is not available in this build (available: Covariance)");
  }
}

} // namespace developability

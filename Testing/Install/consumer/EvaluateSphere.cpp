// A program that uses only the installed Core (Developability::Core, no VTK): evaluates the
// covariance energy of a perturbed icosphere and checks Gauss–Bonnet (Σ Ω_i = 4π).
#include "developability/energy/Energy.h"
#include "developability/mesh/ProceduralMeshes.h"

#include <cmath>
#include <cstdio>

int main()
{
  using namespace developability;
  const TriangleMesh sphere = perturbVertices(makeIcosphere(2), 0.05, 1);
  const DevelopabilityEvaluation evaluation = evaluateDevelopability(sphere, EnergyType::Covariance);
  const double totalCurvature = evaluation.gaussianCurvature.sum();
  std::printf("Covariance energy %.6g, total angle defect %.12f (4π = %.12f)\n",
    evaluation.totalEnergy, totalCurvature, 4.0 * M_PI);
  return evaluation.totalEnergy > 0.0 && std::abs(totalCurvature - 4.0 * M_PI) < 1e-9 ? 0 : 1;
}

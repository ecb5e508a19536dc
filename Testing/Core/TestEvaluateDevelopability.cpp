// evaluateDevelopability: one evaluation of a mesh equals the energy, angle defects and rulings
// computed piece by piece, for every energy; Gauss–Bonnet on closed meshes; zero on a flat sheet.

#include "developability/energy/CovarianceEnergy.h"
#include "developability/energy/Energy.h"
#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/mesh/ProceduralMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace developability
{
namespace
{

TEST(EvaluateDevelopability, EqualsTheEnergyAngleDefectsAndRulingsComputedApart)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(2), 0.05, 7);
  const HalfedgeMesh connectivity(mesh.faces, mesh.numberOfVertices());
  const VertexStars stars = buildVertexStars(connectivity);
  for (int t = 0; t <= static_cast<int>(EnergyType::IntrinsicMaxWidth); ++t)
  {
    const EnergyType type = static_cast<EnergyType>(t);
    const DevelopabilityEvaluation evaluation = evaluateDevelopability(mesh, type);
    Eigen::VectorXd terms;
    const double total = createEnergy(type, mesh.faces, stars)->evaluate(mesh.vertices, nullptr, &terms);
    EXPECT_EQ(evaluation.totalEnergy, total) << energyTypeName(type);
    ASSERT_EQ(evaluation.vertexEnergy.size(), mesh.numberOfVertices());
    EXPECT_EQ((evaluation.vertexEnergy - terms).cwiseAbs().maxCoeff(), 0.0) << energyTypeName(type);
    EXPECT_GT(evaluation.totalEnergy, 0.0) << energyTypeName(type);
  }
  const DevelopabilityEvaluation evaluation = evaluateDevelopability(mesh, EnergyType::Covariance);
  const Eigen::VectorXd omega =
    computeAngleDefects(computeFaceGeometry(mesh.vertices, mesh.faces), stars);
  EXPECT_EQ((evaluation.gaussianCurvature - omega).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::MatrixX3d rulings =
    computeNormalCovariance(mesh.vertices, mesh.faces, stars).rulingDirection;
  ASSERT_EQ(evaluation.rulingDirection.rows(), mesh.numberOfVertices());
  EXPECT_EQ((evaluation.rulingDirection - rulings).cwiseAbs().maxCoeff(), 0.0);
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    EXPECT_NEAR(evaluation.rulingDirection.row(v).norm(), 1.0, 1e-12);
  }
}

TEST(EvaluateDevelopability, AngleDefectsOfAClosedMeshSumTo2PiTimesEulerCharacteristic)
{
  const TriangleMesh sphere = perturbVertices(makeIcosphere(2), 0.1, 3);
  EXPECT_NEAR(evaluateDevelopability(sphere, EnergyType::Covariance).gaussianCurvature.sum(),
    4.0 * M_PI, 1e-10);
  const TriangleMesh torus = makeTorus(24, 12);
  EXPECT_NEAR(
    evaluateDevelopability(torus, EnergyType::Covariance).gaussianCurvature.sum(), 0.0, 1e-10);
}

TEST(EvaluateDevelopability, IsZeroOnACylinderAndItsBoundaryHasNoTerm)
{
  const TriangleMesh cylinder = makeOpenCylinder(32, 8);
  const DevelopabilityEvaluation evaluation =
    evaluateDevelopability(cylinder, EnergyType::Covariance);
  EXPECT_LT(evaluation.totalEnergy, 1e-20);
  const HalfedgeMesh connectivity(cylinder.faces, cylinder.numberOfVertices());
  const VertexStars stars = buildVertexStars(connectivity);
  int boundary = 0;
  for (Index v = 0; v < cylinder.numberOfVertices(); ++v)
  {
    EXPECT_NEAR(evaluation.gaussianCurvature[v], 0.0, 1e-12);
    if (stars.isBoundary(v))
    {
      ++boundary;
      EXPECT_EQ(evaluation.vertexEnergy[v], 0.0);
      EXPECT_EQ(evaluation.rulingDirection.row(v).norm(), 0.0);
    }
  }
  EXPECT_EQ(boundary, 2 * 32);
}

TEST(EvaluateDevelopability, ANonManifoldMeshThrowsATopologyError)
{
  TriangleMesh fan;
  fan.vertices = Eigen::MatrixX3d(5, 3);
  fan.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  fan.faces = Eigen::MatrixX3i(3, 3);
  fan.faces << 0, 1, 2, 0, 1, 3, 0, 1, 4; // three faces on the edge 0–1
  EXPECT_THROW(evaluateDevelopability(fan, EnergyType::Covariance), TopologyError);
}

} // namespace
} // namespace developability

#include "developability/energy/EnergyAssembly.h"
#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/ProceduralMeshes.h"

#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <thread>

using namespace developability;
using developability::testing::finiteDifferenceGradient;
using developability::testing::relativeError;

namespace
{
/// A synthetic vertex term: E = Σ_f∈St(owner) w_f·N_f + u_f·(A_f N_f) + s_f θ_owner^f, with fixed
/// random coefficients, so that each sensitivity channel is exercised.
struct SyntheticTerm
{
  std::vector<Eigen::Vector3d> w, u;
  std::vector<double> s;
};
} // namespace

TEST(VertexTermGradient, ChainRuleMatchesFiniteDifferences)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(1), 0.05, 21);
  const HalfedgeMesh hm(mesh.faces, mesh.numberOfVertices());
  const VertexStars stars = buildVertexStars(hm);
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  SyntheticTerm term;
  for (size_t k = 0; k < stars.faces.size(); ++k)
  {
    term.w.emplace_back(uniform(generator), uniform(generator), uniform(generator));
    term.u.emplace_back(uniform(generator), uniform(generator), uniform(generator));
    term.s.push_back(uniform(generator));
  }
  auto energy = [&](const Eigen::MatrixX3d& x)
  {
    const FaceGeometry g = computeFaceGeometry(x, mesh.faces);
    double total = 0.0;
    for (Index v = 0; v < stars.numberOfVertices(); ++v)
    {
      for (Index k = stars.offsets[v]; k < stars.offsets[v + 1]; ++k)
      {
        const Index f = stars.faces[k];
        const Eigen::Vector3d N = g.normals.row(f).transpose();
        total += term.w[k].dot(N) + term.u[k].dot(g.areas[f] * N) +
          term.s[k] * g.angles(f, stars.corner[k]);
      }
    }
    return total;
  };
  const FaceGeometry g = computeFaceGeometry(mesh.vertices, mesh.faces);
  VertexTermGradient blocks;
  blocks.reset(mesh.numberOfFaces());
  for (Index v = 0; v < stars.numberOfVertices(); ++v)
  {
    for (Index k = stars.offsets[v]; k < stars.offsets[v + 1]; ++k)
    {
      FaceSensitivity sensitivity;
      sensitivity.normal = term.w[k];
      sensitivity.areaVector = term.u[k];
      sensitivity.cornerAngle = term.s[k];
      blocks.setFaceContribution(
        stars.faces[k], stars.corner[k], sensitivity, mesh.vertices, mesh.faces, g);
    }
  }
  Eigen::MatrixX3d gradient;
  blocks.gather(stars, gradient);
  EXPECT_LT(relativeError(gradient, finiteDifferenceGradient(energy, mesh.vertices)), 1e-7);

  // Cleared slots contribute nothing.
  for (Index k = 0; k < static_cast<Index>(stars.faces.size()); ++k)
  {
    blocks.clearFaceContribution(stars.faces[k], stars.corner[k]);
  }
  blocks.gather(stars, gradient);
  EXPECT_EQ(gradient.cwiseAbs().maxCoeff(), 0.0);
}

// The abort check is polled inside one evaluation (about every 1,024 vertices, from the calling
// thread) by every energy; an abort throws OperationAborted, and the energy evaluates as before
// once the check is cleared.
TEST(EnergyAbort, EveryEnergyPollsInsideOneEvaluationAndThrows)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(5), 0.01, 3); // 10,242 vertices
  const HalfedgeMesh connectivity(mesh.faces, mesh.numberOfVertices());
  const VertexStars stars = buildVertexStars(connectivity);
  const std::thread::id caller = std::this_thread::get_id();
  for (const EnergyType type : { EnergyType::Covariance, EnergyType::CovarianceMax,
         EnergyType::Combinatorial, EnergyType::CombinatorialMax, EnergyType::IntrinsicCovariance,
         EnergyType::IntrinsicMaxWidth })
  {
    SCOPED_TRACE(energyTypeName(type));
    const std::unique_ptr<DevelopabilityEnergy> reference = createEnergy(type, mesh.faces, stars);
    Eigen::MatrixX3d referenceGradient;
    const double referenceValue = reference->evaluate(mesh.vertices, &referenceGradient, nullptr);

    const std::unique_ptr<DevelopabilityEnergy> energy = createEnergy(type, mesh.faces, stars);
    int polls = 0;
    bool otherThread = false;
    energy->setAbortCheck(
      [&]()
      {
        otherThread = otherThread || std::this_thread::get_id() != caller;
        ++polls;
        return false;
      });
    Eigen::MatrixX3d gradient;
    EXPECT_EQ(energy->evaluate(mesh.vertices, &gradient, nullptr), referenceValue);
    EXPECT_EQ(gradient, referenceGradient);
    EXPECT_FALSE(otherThread);
    EXPECT_GE(polls, 3) << "thread 0's share of 10,242 vertices holds at least three polls";

    int seen = 0;
    energy->setAbortCheck([&seen]() { return ++seen >= 2; });
    EXPECT_THROW(energy->evaluate(mesh.vertices, &gradient, nullptr), OperationAborted);
    EXPECT_EQ(seen, 2) << "the loop stops at the poll that asked for it";
    energy->setAbortCheck({});
    EXPECT_EQ(energy->evaluate(mesh.vertices, &gradient, nullptr), referenceValue);
    EXPECT_EQ(gradient, referenceGradient);
  }
}

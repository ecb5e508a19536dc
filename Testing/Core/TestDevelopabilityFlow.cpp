#include "developability/DevelopabilityFlow.h"
#include "developability/Errors.h"
#include "developability/HalfedgeMesh.h"
#include "developability/MeshGeometry.h"
#include "developability/Optimizer.h"
#include "developability/ProceduralMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace developability;

TEST(DevelopabilityFlow, ZeroIterationsReturnsTheInputAndItsArrays)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(2), 0.01, 2);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 0;
  const DevelopabilityFlowResult r = runDevelopabilityFlow(mesh, options);
  EXPECT_EQ(r.mesh.vertices, mesh.vertices); // bit for bit
  EXPECT_EQ(r.mesh.faces, mesh.faces);
  EXPECT_EQ(r.iterations, 0);
  ASSERT_EQ(r.energyHistory.size(), 1u);
  EXPECT_EQ(r.energyHistory[0], r.totalEnergy);
  EXPECT_NEAR(r.vertexEnergy.sum(), r.totalEnergy, 1e-12);
  const HalfedgeMesh hm(mesh.faces, mesh.numberOfVertices());
  const Eigen::VectorXd defects =
    computeAngleDefects(computeFaceGeometry(mesh.vertices, mesh.faces), buildVertexStars(hm));
  EXPECT_LT((r.gaussianCurvature - defects).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(r.gaussianCurvature.sum(), 4.0 * M_PI, 1e-10);
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    EXPECT_NEAR(r.rulingDirection.row(v).norm(), 1.0, 1e-12);
  }
}

TEST(DevelopabilityFlow, LowersTheEnergyOfANoisySheet)
{
  const TriangleMesh mesh = makeNoisyDevelopableSheet(16, 16, 2.0, 0.2, 3);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 50;
  options.gradientTolerance = 0.0;
  const DevelopabilityFlowResult r = runDevelopabilityFlow(mesh, options);
  ASSERT_GE(r.iterations, 1);
  EXPECT_EQ(static_cast<int>(r.energyHistory.size()), r.iterations + 1);
  EXPECT_LT(r.totalEnergy, 0.5 * r.energyHistory.front());
  for (size_t k = 1; k < r.energyHistory.size(); ++k)
  {
    EXPECT_LE(r.energyHistory[k], r.energyHistory[k - 1] * (1.0 + 1e-12));
  }
  EXPECT_NEAR(r.energyHistory.back(), r.totalEnergy, 0.0);
  EXPECT_TRUE(r.mesh.vertices.allFinite());
  // Boundary vertices carry no term; rulings are zero there.
  const HalfedgeMesh hm(mesh.faces, mesh.numberOfVertices());
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    if (hm.isBoundaryVertex(v))
    {
      EXPECT_EQ(r.vertexEnergy[v], 0.0);
      EXPECT_EQ(r.gaussianCurvature[v], 0.0);
      EXPECT_EQ(r.rulingDirection.row(v).norm(), 0.0);
    }
  }
}

TEST(DevelopabilityFlow, ResultIsScaleEquivariant)
{
  // Normalization makes the flow scale free: a scaled input gives the scaled output.
  const TriangleMesh mesh = makeNoisyDevelopableSheet(8, 8, 1.5, 0.2, 8);
  TriangleMesh scaled = mesh;
  scaled.vertices *= 1000.0;
  DevelopabilityFlowOptions options;
  options.maximumIterations = 20;
  const DevelopabilityFlowResult a = runDevelopabilityFlow(mesh, options);
  const DevelopabilityFlowResult b = runDevelopabilityFlow(scaled, options);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_LT((a.mesh.vertices * 1000.0 - b.mesh.vertices).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_NEAR(a.totalEnergy, b.totalEnergy, 1e-10);
}

TEST(DevelopabilityFlow, AbortReturnsAValidBestMesh)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(2), 0.02, 5);
  int polls = 0;
  Progress progress;
  progress.shouldAbort = [&polls]() { return ++polls > 5; };
  DevelopabilityFlowOptions options;
  options.maximumIterations = 1000;
  options.gradientTolerance = 0.0;
  const DevelopabilityFlowResult r = runDevelopabilityFlow(mesh, options, progress);
  EXPECT_TRUE(r.aborted);
  EXPECT_EQ(r.iterations, 5);
  EXPECT_LT(r.totalEnergy, r.energyHistory.front());
  EXPECT_EQ(r.vertexEnergy.size(), mesh.numberOfVertices());
  EXPECT_TRUE(r.vertexEnergy.allFinite());
}

TEST(DevelopabilityFlow, ReportsProgressUpToOne)
{
  double last = -1.0;
  bool monotone = true;
  Progress progress;
  progress.report = [&](double f)
  {
    monotone = monotone && f >= last;
    last = f;
  };
  DevelopabilityFlowOptions options;
  options.maximumIterations = 10;
  runDevelopabilityFlow(makeNoisyDevelopableSheet(6, 6, 1.0, 0.2, 1), options, progress);
  EXPECT_TRUE(monotone);
  EXPECT_EQ(last, 1.0);
}

TEST(DevelopabilityFlow, EmptyInputGivesEmptyOutput)
{
  const DevelopabilityFlowResult r =
    runDevelopabilityFlow(TriangleMesh(), DevelopabilityFlowOptions());
  EXPECT_EQ(r.mesh.numberOfFaces(), 0);
  EXPECT_EQ(r.totalEnergy, 0.0);
}

TEST(DevelopabilityFlow, RejectsInvalidInputWithItsReason)
{
  TriangleMesh mesh = makeIcosphere(1);
  mesh.vertices(0, 0) = std::numeric_limits<double>::quiet_NaN();
  try
  {
    runDevelopabilityFlow(mesh, DevelopabilityFlowOptions());
    FAIL() << "expected InvalidInputError";
  }
  catch (const InvalidInputError& error)
  {
    EXPECT_NE(
      std::string(error.what()).find("1 vertex with NaN/Inf coordinates"), std::string::npos);
  }
  DevelopabilityFlowOptions options;
  options.energyType = static_cast<EnergyType>(17);
  EXPECT_THROW(runDevelopabilityFlow(makeIcosphere(1), options), InvalidInputError);
}

TEST(DevelopabilityFlow, EveryOptimizerLowersTheEnergy)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(2), 0.02, 6);
  for (OptimizerType optimizer :
    { OptimizerType::LBFGS, OptimizerType::GradientDescent, OptimizerType::FixedStep })
  {
    DevelopabilityFlowOptions options;
    options.optimizer = optimizer;
    options.maximumIterations = 30;
    const DevelopabilityFlowResult r = runDevelopabilityFlow(mesh, options);
    EXPECT_LT(r.totalEnergy, 0.9 * r.energyHistory.front()) << optimizerTypeName(optimizer);
    EXPECT_EQ(static_cast<int>(r.energyHistory.size()), r.iterations + 1);
    if (optimizer != OptimizerType::FixedStep)
    {
      for (size_t k = 1; k < r.energyHistory.size(); ++k)
      {
        EXPECT_LE(r.energyHistory[k], r.energyHistory[k - 1] * (1.0 + 1e-12));
      }
    }
  }
}

TEST(DevelopabilityFlow, LbfgsBeatsGradientDescentAtEqualIterations)
{
  const TriangleMesh mesh = makeNoisyDevelopableSheet(16, 16, 2.0, 0.2, 3);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 40;
  options.gradientTolerance = 0.0;
  options.optimizer = OptimizerType::LBFGS;
  const double lbfgs = runDevelopabilityFlow(mesh, options).totalEnergy;
  options.optimizer = OptimizerType::GradientDescent;
  const double descent = runDevelopabilityFlow(mesh, options).totalEnergy;
  EXPECT_LT(lbfgs, descent);
}

TEST(DevelopabilityFlow, SubdivisionScheduleReachesEveryLevel)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(1), 0.02, 7);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 15;
  options.subdivisionLevels = 2;
  const DevelopabilityFlowResult r = runDevelopabilityFlow(mesh, options);
  EXPECT_EQ(r.levels, 2);
  EXPECT_TRUE(r.connectivityChanged);
  EXPECT_EQ(r.mesh.numberOfFaces(), 16 * mesh.numberOfFaces() - 2 * r.collapses);
  EXPECT_EQ(r.vertexEnergy.size(), r.mesh.numberOfVertices());
  EXPECT_EQ(static_cast<Index>(r.vertexOrigin.size()), r.mesh.numberOfVertices());
  EXPECT_EQ(static_cast<Index>(r.faceOrigin.size()), r.mesh.numberOfFaces());
  EXPECT_EQ(static_cast<int>(r.energyHistory.size()), r.iterations + 1);
  EXPECT_GT(r.iterations, 15); // more than one level ran
  EXPECT_TRUE(validateTriangleMesh(r.mesh).isValid());
  const HalfedgeMesh hm(r.mesh.faces, r.mesh.numberOfVertices());
  EXPECT_NO_THROW(hm.validate());
  EXPECT_EQ(hm.eulerCharacteristic(), 2);
  for (Index v : r.vertexOrigin)
  {
    EXPECT_TRUE(v >= 0 && v < mesh.numberOfVertices());
  }
}

TEST(DevelopabilityFlow, ZeroIterationsNeverSubdividesNorRemeshes)
{
  TriangleMesh mesh = makeIcosphere(1);
  mesh.vertices.row(0) = 0.999 * mesh.vertices.row(1) + 0.001 * mesh.vertices.row(0); // a needle
  DevelopabilityFlowOptions options;
  options.maximumIterations = 0;
  options.subdivisionLevels = 3;
  options.remesh = true;
  const DevelopabilityFlowResult r = runDevelopabilityFlow(mesh, options);
  EXPECT_EQ(r.mesh.vertices, mesh.vertices);
  EXPECT_EQ(r.mesh.faces, mesh.faces);
  EXPECT_EQ(r.levels, 0);
  EXPECT_FALSE(r.connectivityChanged);
}

TEST(DevelopabilityFlow, RemeshingRemovesANeedleAndKeepsTheMeshValid)
{
  TriangleMesh mesh = perturbVertices(makeIcosphere(2), 0.01, 8);
  // Move vertex 0 next to its neighbour along an edge: its faces become needles.
  const Index neighbour = mesh.faces(0, 1) == 0 ? mesh.faces(0, 2) : mesh.faces(0, 1);
  mesh.vertices.row(0) =
    mesh.vertices.row(neighbour) + 1e-4 * (mesh.vertices.row(0) - mesh.vertices.row(neighbour));
  DevelopabilityFlowOptions options;
  options.maximumIterations = 20;
  options.subdivisionLevels = 0;
  const DevelopabilityFlowResult remeshed = runDevelopabilityFlow(mesh, options);
  EXPECT_GE(remeshed.collapses + remeshed.flips, 1);
  EXPECT_TRUE(remeshed.connectivityChanged);
  EXPECT_TRUE(validateTriangleMesh(remeshed.mesh).isValid());
  const FaceGeometry g = computeFaceGeometry(remeshed.mesh.vertices, remeshed.mesh.faces);
  EXPECT_GT(g.angles.minCoeff(), options.remeshMinimumAngle * 0.5);
  options.remesh = false;
  const DevelopabilityFlowResult kept = runDevelopabilityFlow(mesh, options);
  EXPECT_EQ(kept.collapses + kept.flips, 0);
  EXPECT_EQ(kept.mesh.faces, mesh.faces);
}

TEST(DevelopabilityFlow, FixedVerticesDoNotMove)
{
  const TriangleMesh mesh = makeNoisyDevelopableSheet(10, 10, 1.5, 0.3, 4);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 30;
  options.subdivisionLevels = 0;
  options.fixedVertices.assign(static_cast<size_t>(mesh.numberOfVertices()), 0);
  for (Index v = 0; v < mesh.numberOfVertices(); v += 3)
  {
    options.fixedVertices[v] = 1;
  }
  const DevelopabilityFlowResult r = runDevelopabilityFlow(mesh, options);
  ASSERT_EQ(r.mesh.numberOfVertices(), mesh.numberOfVertices()); // a noisy sheet has no needles
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    if (options.fixedVertices[v])
    {
      EXPECT_LT((r.mesh.vertices.row(v) - mesh.vertices.row(v)).norm(), 1e-12) << v;
    }
  }
  EXPECT_GT((r.mesh.vertices - mesh.vertices).norm(), 1e-3);
  options.fixedVertices.resize(3);
  EXPECT_THROW(runDevelopabilityFlow(mesh, options), InvalidInputError);
}

TEST(DevelopabilityFlow, FidelityWeightKeepsTheShapeCloser)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(2), 0.02, 9);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 60;
  options.subdivisionLevels = 0;
  const DevelopabilityFlowResult free = runDevelopabilityFlow(mesh, options);
  options.fidelityWeight = 100.0;
  const DevelopabilityFlowResult held = runDevelopabilityFlow(mesh, options);
  ASSERT_EQ(free.mesh.numberOfVertices(), mesh.numberOfVertices());
  ASSERT_EQ(held.mesh.numberOfVertices(), mesh.numberOfVertices());
  const double freeMove = (free.mesh.vertices - mesh.vertices).rowwise().norm().maxCoeff();
  const double heldMove = (held.mesh.vertices - mesh.vertices).rowwise().norm().maxCoeff();
  EXPECT_LT(heldMove, 0.5 * freeMove);
  EXPECT_LT(held.totalEnergy, held.energyHistory.front()); // still more developable
  EXPECT_GT(held.totalEnergy, free.totalEnergy);
}

#include "developability/Errors.h"
#include "developability/flow/DevelopabilityFlow.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/mesh/ProceduralMeshes.h"
#include "developability/optim/Optimizer.h"

#include "TestUtilities.h"

#include <gtest/gtest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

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
  options.maximumDisplacement = 0.0; // the pure flow: equal to rounding
  const DevelopabilityFlowResult a = runDevelopabilityFlow(mesh, options);
  const DevelopabilityFlowResult b = runDevelopabilityFlow(scaled, options);
  EXPECT_EQ(a.iterations, b.iterations);
  // Rounding differs between the two (the normalization's scale is not a power of two): within
  // 1e-9 of the scaled diagonal after 20 iterations.
  EXPECT_LT((a.mesh.vertices * 1000.0 - b.mesh.vertices).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(a.totalEnergy, b.totalEnergy, 1e-10);
  // With the displacement limit (a stiff penalty, which amplifies rounding a little).
  options.maximumDisplacement = 0.02;
  const DevelopabilityFlowResult c = runDevelopabilityFlow(mesh, options);
  const DevelopabilityFlowResult d = runDevelopabilityFlow(scaled, options);
  EXPECT_EQ(c.iterations, d.iterations);
  EXPECT_LT((c.mesh.vertices * 1000.0 - d.mesh.vertices).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(c.totalEnergy, d.totalEnergy, 1e-8);
}

#ifdef _OPENMP
// The flow picks one thread or all for its evaluations, by timing both every 64 evaluations: the
// result is the same bit for bit for any thread count (the timing can only change the time), and
// the caller's thread count is what it was afterwards — after an abort too.
TEST(DevelopabilityFlow, TheSameOnOneAndTwoThreadsAndTheCallersThreadCountKept)
{
  const int saved = omp_get_max_threads();
  const TriangleMesh mesh = perturbVertices(makeIcosphere(3), 0.02, 7);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 150; // a few probes; remeshing and a subdivided level
  options.subdivisionLevels = 1;
  options.gradientTolerance = 0.0;
  DevelopabilityFlowResult results[2];
  for (const int threads : { 1, 2 })
  {
    omp_set_num_threads(threads);
    results[threads - 1] = runDevelopabilityFlow(mesh, options);
    EXPECT_EQ(omp_get_max_threads(), threads);
  }
  ASSERT_GE(results[1].evaluations, 130);
  EXPECT_EQ(results[0].evaluations, results[1].evaluations);
  EXPECT_EQ(results[0].mesh.faces, results[1].mesh.faces);
  EXPECT_EQ(results[0].mesh.vertices, results[1].mesh.vertices);
  EXPECT_EQ(results[0].vertexEnergy, results[1].vertexEnergy);
  EXPECT_EQ(results[0].energyHistory, results[1].energyHistory);
  // Aborted inside an evaluation (the polls count up to it).
  int polls = 0;
  Progress progress;
  progress.shouldAbort = [&polls]() { return ++polls > 40; };
  omp_set_num_threads(2);
  const DevelopabilityFlowResult aborted = runDevelopabilityFlow(mesh, options, progress);
  EXPECT_TRUE(aborted.aborted);
  EXPECT_EQ(omp_get_max_threads(), 2);
  omp_set_num_threads(saved);
}
#endif

TEST(DevelopabilityFlow, AbortReturnsAValidBestMesh)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(2), 0.02, 5);
  int polls = 0;
  Progress progress;
  progress.shouldAbort = [&polls]() { return ++polls > 12; };
  DevelopabilityFlowOptions options;
  options.maximumIterations = 1000;
  options.gradientTolerance = 0.0;
  const DevelopabilityFlowResult r = runDevelopabilityFlow(mesh, options, progress);
  EXPECT_TRUE(r.aborted);
  // Twelve polls: before the run, one per iteration and a few inside every evaluation.
  EXPECT_GE(r.iterations, 1);
  EXPECT_LT(r.iterations, 12);
  EXPECT_LT(r.totalEnergy, r.energyHistory.front());
  EXPECT_EQ(r.vertexEnergy.size(), mesh.numberOfVertices());
  EXPECT_TRUE(r.vertexEnergy.allFinite());
}

// The abort is polled inside an evaluation too (every ~1,024 vertices): an abort at the third
// poll stops the flow in its very first evaluation, before any step, and returns the input with
// its arrays.
TEST(DevelopabilityFlow, AbortInsideTheFirstEvaluationReturnsTheInput)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(5), 0.01, 4); // 10,242 vertices
  int polls = 0;
  Progress progress;
  progress.shouldAbort = [&polls]() { return ++polls >= 3; };
  DevelopabilityFlowOptions options;
  options.maximumIterations = 100;
  const DevelopabilityFlowResult r = runDevelopabilityFlow(mesh, options, progress);
  EXPECT_TRUE(r.aborted);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(polls, 3);
  // The input, mapped back from the flow's normalized frame: equal to round-off.
  EXPECT_LT((r.mesh.vertices - mesh.vertices).cwiseAbs().maxCoeff(), 1e-14);
  ASSERT_EQ(r.energyHistory.size(), 1u);
  EXPECT_EQ(r.energyHistory.front(), r.totalEnergy);
  EXPECT_EQ(r.vertexEnergy.size(), mesh.numberOfVertices());
  EXPECT_TRUE(r.vertexEnergy.allFinite());
}

// An abort at any poll (every iteration of both levels, around remeshing and the
// subdivision) returns a valid mesh whose arrays are those of the returned mesh.
TEST(DevelopabilityFlow, AbortAtEveryPollReturnsAValidMeshWithItsArrays)
{
  TriangleMesh mesh = perturbVertices(makeIcosphere(1), 0.01, 8);
  const Index neighbour = mesh.faces(0, 1) == 0 ? mesh.faces(0, 2) : mesh.faces(0, 1);
  mesh.vertices.row(0) =
    mesh.vertices.row(neighbour) + 1e-3 * (mesh.vertices.row(0) - mesh.vertices.row(neighbour));
  for (const double maximumDisplacement : { 0.02, 0.0 }) // penalized and pure flow
  {
    DevelopabilityFlowOptions options;
    options.maximumIterations = 12;
    options.subdivisionLevels = 1;
    options.gradientTolerance = 0.0;
    options.maximumDisplacement = maximumDisplacement;
    int polls = 0;
    Progress counting;
    counting.shouldAbort = [&polls]() { return ++polls < 0; };
    const DevelopabilityFlowResult full = runDevelopabilityFlow(mesh, options, counting);
    const int totalPolls = polls;
    ASSERT_FALSE(full.aborted);
    ASSERT_GE(full.collapses + full.flips, 1) << "the sweep should cross a remeshing";
    ASSERT_EQ(full.levels, 1);
    ASSERT_GE(totalPolls, full.iterations); // at least one poll per iteration

    for (int k = 0; k <= totalPolls; ++k)
    {
      SCOPED_TRACE("abort at poll " + std::to_string(k + 1) + " of " + std::to_string(totalPolls) +
        ", maximumDisplacement " + std::to_string(maximumDisplacement));
      polls = 0;
      Progress progress;
      progress.shouldAbort = [&polls, k]() { return ++polls > k; };
      const DevelopabilityFlowResult r = runDevelopabilityFlow(mesh, options, progress);
      EXPECT_EQ(r.aborted, k < totalPolls);
      ASSERT_TRUE(validateTriangleMesh(r.mesh).isValid());
      const HalfedgeMesh hm(r.mesh.faces, r.mesh.numberOfVertices());
      EXPECT_NO_THROW(hm.validate());
      EXPECT_EQ(hm.eulerCharacteristic(), 2);
      const Index nV = r.mesh.numberOfVertices();
      ASSERT_EQ(r.vertexEnergy.size(), nV);
      ASSERT_EQ(r.gaussianCurvature.size(), nV);
      ASSERT_EQ(r.rulingDirection.rows(), nV);
      EXPECT_TRUE(r.mesh.vertices.allFinite());
      EXPECT_TRUE(r.vertexEnergy.allFinite() && r.gaussianCurvature.allFinite() &&
        r.rulingDirection.allFinite());
      EXPECT_EQ(static_cast<int>(r.energyHistory.size()), r.iterations + 1);
      if (r.connectivityChanged)
      {
        ASSERT_EQ(static_cast<Index>(r.vertexOrigin.size()), nV);
        ASSERT_EQ(static_cast<Index>(r.faceOrigin.size()), r.mesh.numberOfFaces());
        for (Index v : r.vertexOrigin)
        {
          EXPECT_TRUE(v >= 0 && v < mesh.numberOfVertices());
        }
      }
      // The arrays are the returned mesh's own: evaluating it afresh gives them again.
      DevelopabilityFlowOptions evaluate = options;
      evaluate.maximumIterations = 0;
      const DevelopabilityFlowResult e = runDevelopabilityFlow(r.mesh, evaluate);
      EXPECT_LT((e.vertexEnergy - r.vertexEnergy).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((e.gaussianCurvature - r.gaussianCurvature).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_NEAR(e.totalEnergy, r.totalEnergy, 1e-12 * std::max(1.0, r.totalEnergy));
    }
  }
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

  // Across remeshing restarts (a run that stops for remeshing reports 1 for itself, while its
  // level goes on) and two levels, each level announced as a stage.
  TriangleMesh mesh = perturbVertices(makeIcosphere(1), 0.01, 8);
  const Index neighbour = mesh.faces(0, 1) == 0 ? mesh.faces(0, 2) : mesh.faces(0, 1);
  mesh.vertices.row(0) =
    mesh.vertices.row(neighbour) + 1e-3 * (mesh.vertices.row(0) - mesh.vertices.row(neighbour));
  options.maximumIterations = 40;
  options.subdivisionLevels = 1;
  options.gradientTolerance = 0.0;
  std::vector<double> fractions;
  std::vector<std::string> stages;
  progress.report = [&](double f) { fractions.push_back(f); };
  progress.stage = [&](const std::string& name) { stages.push_back(name); };
  const DevelopabilityFlowResult r = runDevelopabilityFlow(mesh, options, progress);
  ASSERT_GE(r.collapses + r.flips, 1) << "the flow should remesh";
  ASSERT_FALSE(fractions.empty());
  for (size_t k = 1; k < fractions.size(); ++k)
  {
    EXPECT_GE(fractions[k], fractions[k - 1]) << "the progress goes back at report " << k;
  }
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_EQ(stages, (std::vector<std::string>{ "level 1 of 2", "level 2 of 2" }));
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
    options.maximumDisplacement = 0.0; // the energy alone is minimized: monotone history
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
  options.maximumDisplacement = 0.0; // the pure flow
  options.remesh = false;            // compare the same vertices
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

TEST(DevelopabilityFlow, DisplacementLimitPenaltyMatchesFiniteDifferences)
{
  // Random positions around random anchors, about half of them beyond the limit.
  const Eigen::MatrixX3d anchor = Eigen::MatrixX3d::Random(40, 3);
  const Eigen::MatrixX3d positions = anchor + 0.08 * Eigen::MatrixX3d::Random(40, 3);
  const double limit = 0.07;
  Index beyond = 0;
  for (Index v = 0; v < 40; ++v)
  {
    beyond += (positions.row(v) - anchor.row(v)).norm() > limit ? 1 : 0;
  }
  ASSERT_GT(beyond, 5);
  ASSERT_LT(beyond, 35);
  Eigen::MatrixX3d gradient = Eigen::MatrixX3d::Zero(40, 3);
  const double value = displacementLimitPenalty(positions, anchor, limit, &gradient);
  EXPECT_GT(value, 0.0);
  const Eigen::MatrixX3d reference = developability::testing::finiteDifferenceGradient(
    [&](const Eigen::MatrixX3d& x) { return displacementLimitPenalty(x, anchor, limit, nullptr); },
    positions, 1e-7);
  EXPECT_LT(developability::testing::relativeError(gradient, reference), 1e-6);
  // Inside the limit, and with the limit off: nothing.
  EXPECT_EQ(displacementLimitPenalty(anchor, anchor, limit, nullptr), 0.0);
  EXPECT_EQ(displacementLimitPenalty(positions, anchor, 0.0, nullptr), 0.0);
}

TEST(DevelopabilityFlow, InheritedAnchorsOfTheDisplacementLimitMatchFiniteDifferences)
{
  // The vertices' own anchors plus 25 inherited ones on random owners (some owners several).
  const Eigen::MatrixX3d anchor = Eigen::MatrixX3d::Random(40, 3);
  const Eigen::MatrixX3d positions = anchor + 0.08 * Eigen::MatrixX3d::Random(40, 3);
  const Eigen::MatrixX3d inherited = anchor.topRows(25) + 0.09 * Eigen::MatrixX3d::Random(25, 3);
  std::vector<Index> owner(25);
  for (Index k = 0; k < 25; ++k)
  {
    owner[k] = (7 * k) % 30;
  }
  const double limit = 0.07;
  Eigen::MatrixX3d gradient = Eigen::MatrixX3d::Zero(40, 3);
  const double value =
    displacementLimitPenalty(positions, anchor, inherited, owner, limit, &gradient);
  EXPECT_GT(value, displacementLimitPenalty(positions, anchor, limit, nullptr));
  const Eigen::MatrixX3d reference =
    developability::testing::finiteDifferenceGradient([&](const Eigen::MatrixX3d& x)
      { return displacementLimitPenalty(x, anchor, inherited, owner, limit, nullptr); },
      positions, 1e-7);
  EXPECT_LT(developability::testing::relativeError(gradient, reference), 1e-6);
  // Without inherited anchors it is the plain penalty.
  EXPECT_EQ(displacementLimitPenalty(positions, anchor, Eigen::MatrixX3d(0, 3), {}, limit, nullptr),
    displacementLimitPenalty(positions, anchor, limit, nullptr));
}

TEST(DevelopabilityFlow, MaximumDisplacementBoundsHowFarVerticesMove)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(2), 0.02, 9);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 80;
  options.subdivisionLevels = 0;
  options.remesh = false; // vertex i of the result is vertex i of the input
  options.maximumDisplacement = 0.0;
  const DevelopabilityFlowResult free = runDevelopabilityFlow(mesh, options);
  const Eigen::Vector3d extent =
    mesh.vertices.colwise().maxCoeff() - mesh.vertices.colwise().minCoeff();
  const double diagonal = extent.norm();
  const double freeMove = (free.mesh.vertices - mesh.vertices).rowwise().norm().maxCoeff();
  const double limit = 0.25 * freeMove / diagonal;
  options.maximumDisplacement = limit;
  const DevelopabilityFlowResult held = runDevelopabilityFlow(mesh, options);
  const double heldMove = (held.mesh.vertices - mesh.vertices).rowwise().norm().maxCoeff();
  std::printf("largest move: free %.4f, limited to %.4f: %.4f (diagonals)\n", freeMove / diagonal,
    limit, heldMove / diagonal);
  EXPECT_LT(heldMove / diagonal, 1.1 * limit);                   // a stiff penalty: barely beyond
  EXPECT_GT(heldMove / diagonal, 0.5 * limit);                   // and it is reached
  EXPECT_LT(held.totalEnergy, 0.7 * held.energyHistory.front()); // still more developable
  options.maximumDisplacement = -0.1;
  EXPECT_THROW(runDevelopabilityFlow(mesh, options), InvalidInputError);
}

TEST(DevelopabilityFlow, DisplacementLimitHoldsForVerticesThatRemeshingRemoves)
{
  // With remeshing at a large angle threshold, edge collapses remove input vertices; each hands
  // its start position to the vertex it merged into, so every input vertex still has a result
  // vertex within about the limit (the symmetric distance), not only every result vertex one.
  TriangleMesh mesh = perturbVertices(makeIcosphere(2), 0.02, 9);
  for (Index f = 0; f < mesh.numberOfFaces(); f += 40) // needles: b pulled next to a
  {
    const Index a = mesh.faces(f, 0), b = mesh.faces(f, 1);
    mesh.vertices.row(b) =
      mesh.vertices.row(a) + 0.05 * (mesh.vertices.row(b) - mesh.vertices.row(a));
  }
  DevelopabilityFlowOptions options;
  options.maximumIterations = 80;
  options.subdivisionLevels = 0;
  const Eigen::Vector3d extent =
    mesh.vertices.colwise().maxCoeff() - mesh.vertices.colwise().minCoeff();
  const double diagonal = extent.norm();
  options.maximumDisplacement = 0.01;
  const DevelopabilityFlowResult held = runDevelopabilityFlow(mesh, options);
  ASSERT_GT(held.collapses, 0);
  double farthest = 0.0; // input vertex to its nearest result vertex
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    const double nearest =
      (held.mesh.vertices.rowwise() - mesh.vertices.row(v)).rowwise().norm().minCoeff();
    farthest = std::max(farthest, nearest / diagonal);
  }
  std::printf("%d collapses; farthest input vertex from the result: %.4f (limit 0.01)\n",
    held.collapses, farthest);
  EXPECT_LT(farthest, 1.1 * options.maximumDisplacement);
}

namespace
{
/// Runs the flow with snapshots every @p interval iterations and returns them (a final snapshot
/// supersedes an earlier one of the same iteration, as documented).
std::vector<DevelopabilityFlowSnapshot> runWithSnapshots(const TriangleMesh& mesh,
  DevelopabilityFlowOptions options, int interval, DevelopabilityFlowResult& result)
{
  std::vector<DevelopabilityFlowSnapshot> snapshots;
  options.snapshotInterval = interval;
  options.onSnapshot = [&snapshots](const DevelopabilityFlowSnapshot& snapshot)
  {
    if (!snapshots.empty() && snapshots.back().iteration == snapshot.iteration)
    {
      EXPECT_TRUE(snapshot.final) << "only the final snapshot may repeat an iteration";
      snapshots.pop_back();
    }
    snapshots.push_back(snapshot);
  };
  result = runDevelopabilityFlow(mesh, options);
  return snapshots;
}
} // namespace

TEST(DevelopabilityFlow, SnapshotsRecordEveryNthIterationWithTheHistoryEnergies)
{
  const TriangleMesh mesh = perturbVertices(makeIcosphere(1), 0.02, 7);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 12;
  options.gradientTolerance = 0.0;
  options.subdivisionLevels = 1;
  DevelopabilityFlowResult r;
  const std::vector<DevelopabilityFlowSnapshot> snapshots = runWithSnapshots(mesh, options, 5, r);
  ASSERT_GE(r.iterations, 13); // both levels ran
  ASSERT_EQ(static_cast<int>(r.energyHistory.size()), r.iterations + 1);
  // 0, 5, 10, ... ≤ iterations, then the result (unless it fell on a multiple).
  std::vector<int> expected;
  for (int k = 0; k <= r.iterations; k += 5)
  {
    expected.push_back(k);
  }
  if (expected.back() != r.iterations)
  {
    expected.push_back(r.iterations);
  }
  ASSERT_EQ(snapshots.size(), expected.size());
  for (size_t k = 0; k < snapshots.size(); ++k)
  {
    const DevelopabilityFlowSnapshot& s = snapshots[k];
    EXPECT_EQ(s.iteration, expected[k]);
    EXPECT_EQ(s.final, k + 1 == snapshots.size());
    // The snapshot's energy is the history's entry for its iteration.
    EXPECT_NEAR(s.totalEnergy, r.energyHistory[static_cast<size_t>(s.iteration)], 1e-12) << k;
    EXPECT_NEAR(s.vertexEnergy.sum(), s.totalEnergy, 1e-12) << k;
    EXPECT_EQ(s.vertexEnergy.size(), s.mesh.numberOfVertices());
    EXPECT_EQ(s.gaussianCurvature.size(), s.mesh.numberOfVertices());
    EXPECT_EQ(s.rulingDirection.rows(), s.mesh.numberOfVertices());
    EXPECT_EQ(static_cast<Index>(s.vertexOrigin.size()), s.mesh.numberOfVertices());
    EXPECT_EQ(static_cast<Index>(s.faceOrigin.size()), s.mesh.numberOfFaces());
    EXPECT_TRUE(validateTriangleMesh(s.mesh).isValid()) << k;
    // Angle defects of the snapshot's own mesh (closed genus 0: they sum to 4π).
    const HalfedgeMesh hm(s.mesh.faces, s.mesh.numberOfVertices());
    const Eigen::VectorXd defects =
      computeAngleDefects(computeFaceGeometry(s.mesh.vertices, s.mesh.faces), buildVertexStars(hm));
    EXPECT_LT((s.gaussianCurvature - defects).cwiseAbs().maxCoeff(), 1e-12) << k;
    EXPECT_NEAR(s.gaussianCurvature.sum(), 4.0 * M_PI, 1e-9) << k;
  }
  // The first snapshot is the input, bit for bit; the last is the result.
  EXPECT_EQ(snapshots.front().mesh.vertices, mesh.vertices);
  EXPECT_EQ(snapshots.front().mesh.faces, mesh.faces);
  EXPECT_EQ(snapshots.front().level, 0);
  EXPECT_EQ(snapshots.back().mesh.vertices, r.mesh.vertices);
  EXPECT_EQ(snapshots.back().mesh.faces, r.mesh.faces);
  EXPECT_EQ(snapshots.back().totalEnergy, r.totalEnergy);
  // Subdivision makes the later snapshots finer: levels never decrease, level 1 has about 4×
  // the vertices of level 0 (remeshing may remove a few).
  int fine = 0;
  for (size_t k = 0; k < snapshots.size(); ++k)
  {
    const DevelopabilityFlowSnapshot& s = snapshots[k];
    EXPECT_LE(s.iteration, (s.level + 1) * options.maximumIterations) << k;
    if (k > 0)
    {
      EXPECT_GE(s.level, snapshots[k - 1].level);
    }
    if (s.level == 1)
    {
      ++fine;
      EXPECT_GT(s.mesh.numberOfVertices(), 3 * mesh.numberOfVertices()) << s.iteration;
    }
    else
    {
      EXPECT_EQ(s.level, 0);
      EXPECT_LE(s.mesh.numberOfVertices(), mesh.numberOfVertices()) << s.iteration;
    }
  }
  EXPECT_GE(fine, 1);
  // Snapshots do not change the flow.
  options.snapshotInterval = 0;
  const DevelopabilityFlowResult plain = runDevelopabilityFlow(mesh, options);
  EXPECT_EQ(plain.mesh.vertices, r.mesh.vertices);
  EXPECT_EQ(plain.energyHistory, r.energyHistory);
}

TEST(DevelopabilityFlow, SnapshotsWithFidelityAndEvaluateOnly)
{
  const TriangleMesh mesh = makeNoisyDevelopableSheet(10, 10, 1.5, 0.3, 4);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 9;
  options.subdivisionLevels = 0;
  options.fidelityWeight = 10.0; // the history holds the energy alone, so do the snapshots
  DevelopabilityFlowResult r;
  std::vector<DevelopabilityFlowSnapshot> snapshots = runWithSnapshots(mesh, options, 3, r);
  ASSERT_GE(snapshots.size(), 2u);
  for (const DevelopabilityFlowSnapshot& s : snapshots)
  {
    EXPECT_NEAR(s.totalEnergy, r.energyHistory[static_cast<size_t>(s.iteration)], 1e-12);
  }
  EXPECT_LT(snapshots.back().totalEnergy, snapshots.front().totalEnergy);
  // MaximumIterations 0: a single snapshot, the input, which is also the result.
  options.maximumIterations = 0;
  snapshots = runWithSnapshots(mesh, options, 3, r);
  ASSERT_EQ(snapshots.size(), 1u);
  EXPECT_TRUE(snapshots[0].final);
  EXPECT_EQ(snapshots[0].iteration, 0);
  EXPECT_EQ(snapshots[0].mesh.vertices, mesh.vertices);
  EXPECT_EQ(snapshots[0].totalEnergy, r.totalEnergy);
}

TEST(DevelopabilityFlow, SnapshotIntervalMustBeNonNegative)
{
  const TriangleMesh mesh = makeIcosphere(1);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 3;
  options.snapshotInterval = -1;
  EXPECT_THROW(runDevelopabilityFlow(mesh, options), InvalidInputError);
  // An interval without a callback records nothing and changes nothing.
  options.snapshotInterval = 2;
  options.subdivisionLevels = 0;
  const DevelopabilityFlowResult withInterval = runDevelopabilityFlow(mesh, options);
  options.snapshotInterval = 0;
  const DevelopabilityFlowResult without = runDevelopabilityFlow(mesh, options);
  EXPECT_EQ(withInterval.mesh.vertices, without.mesh.vertices);
}

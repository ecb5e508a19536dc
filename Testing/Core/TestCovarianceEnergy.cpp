#include "developability/CovarianceEnergy.h"
#include "developability/HalfedgeMesh.h"
#include "developability/MeshGeometry.h"
#include "developability/ProceduralMeshes.h"

#include "TestUtilities.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <cmath>
#include <random>

using namespace developability;
using developability::testing::finiteDifferenceGradient;
using Prepared = developability::testing::PreparedMesh;
using developability::testing::relativeError;

namespace
{

/// λ_i recomputed from the definition (eq. 3–4) with a dense eigen-solver, independently of the
/// energy class.
Eigen::VectorXd referenceLambda(const Prepared& p)
{
  const FaceGeometry g = computeFaceGeometry(p.mesh.vertices, p.mesh.faces);
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(p.mesh.numberOfVertices());
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    if (p.stars.isBoundary(v) || p.stars.faceDegree(v) < 4)
    {
      continue;
    }
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    for (Index f = 0; f < p.mesh.numberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (p.mesh.faces(f, c) == v)
        {
          A += g.angles(f, c) * g.normals.row(f).transpose() * g.normals.row(f);
        }
      }
    }
    lambda[v] = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(A).eigenvalues().minCoeff();
  }
  return lambda;
}

void expectGradientMatches(const Prepared& p, double tolerance)
{
  CovarianceEnergy energy(p.mesh.faces, p.stars);
  Eigen::MatrixX3d gradient;
  energy.evaluate(p.mesh.vertices, &gradient, nullptr);
  const Eigen::MatrixX3d fd = finiteDifferenceGradient([&](const Eigen::MatrixX3d& x)
    { return energy.evaluate(x, nullptr, nullptr); },
    p.mesh.vertices, 1e-6);
  EXPECT_LT(relativeError(gradient, fd), tolerance);
}

} // namespace

TEST(SmallestEigenpair, AccurateForNearlyRepeatedEigenvalues)
{
  // A hinge-like matrix: eigenvalues 1e-12, 1 − 1e-9, 1 in a random orthonormal frame.
  std::mt19937 generator(5);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial)
  {
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        R(r, c) = normal(generator);
    const Eigen::HouseholderQR<Eigen::Matrix3d> qr(R);
    const Eigen::Matrix3d Q = qr.householderQ();
    const Eigen::Vector3d values(1.0, 1e-12, 1.0 - 1e-9);
    const Eigen::Matrix3d A = Q * values.asDiagonal() * Q.transpose();
    double lambda = 0.0;
    Eigen::Vector3d x;
    smallestEigenpair(A, lambda, x);
    EXPECT_NEAR(lambda, 1e-12, 1e-15);
    EXPECT_NEAR(x.norm(), 1.0, 1e-14);
    EXPECT_NEAR(std::abs(x.dot(Q.col(1))), 1.0, 1e-12); // the eigenvector, not just the value
    EXPECT_LT((A * x - lambda * x).norm(), 1e-14);
  }
}

TEST(CovarianceEnergy, MatchesTheDefinitionPerVertex)
{
  const Prepared p(perturbVertices(makeIcosphere(2), 0.02, 3));
  CovarianceEnergy energy(p.mesh.faces, p.stars);
  Eigen::VectorXd terms;
  const double total = energy.evaluate(p.mesh.vertices, nullptr, &terms);
  const Eigen::VectorXd reference = referenceLambda(p);
  EXPECT_LT((terms - reference).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_NEAR(total, reference.sum(), 1e-12);
}

TEST(CovarianceEnergy, RulingDirectionsAreEigenvectors)
{
  const Prepared p(perturbVertices(makeIcosphere(2), 0.02, 4));
  const NormalCovariance nc = computeNormalCovariance(p.mesh.vertices, p.mesh.faces, p.stars);
  const FaceGeometry g = computeFaceGeometry(p.mesh.vertices, p.mesh.faces);
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    for (Index s = p.stars.offsets[v]; s < p.stars.offsets[v + 1]; ++s)
    {
      const Eigen::Vector3d N = g.normals.row(p.stars.faces[s]).transpose();
      A += g.angles(p.stars.faces[s], p.stars.corner[s]) * N * N.transpose();
    }
    const Eigen::Vector3d x = nc.rulingDirection.row(v).transpose();
    EXPECT_NEAR(x.norm(), 1.0, 1e-12);
    EXPECT_LT((A * x - nc.smallestEigenvalue[v] * x).norm(), 1e-12);
  }
}

TEST(CovarianceEnergy, FoldedSheetHasRulingAlongTheFold)
{
  const Prepared p(makeFoldedSheet(8, 1.1));
  const NormalCovariance nc = computeNormalCovariance(p.mesh.vertices, p.mesh.faces, p.stars);
  // Interior vertices on the fold line x = 0.5: the ruling is the fold direction ±y.
  int checked = 0;
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    if (std::abs(p.mesh.vertices(v, 0) - 0.5) < 1e-12 && !p.stars.isBoundary(v))
    {
      EXPECT_NEAR(std::abs(nc.rulingDirection(v, 1)), 1.0, 1e-12);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 7);
}

TEST(CovarianceEnergy, ZeroOnDevelopableSurfaces)
{
  for (const TriangleMesh& mesh : { makeOpenCylinder(16, 6), makeOpenCone(14, 5),
         makeFoldedSheet(10, 1.3), makeNoisyDevelopableSheet(12, 8, 2.0, 0.0, 1) })
  {
    const Prepared p(mesh);
    CovarianceEnergy energy(p.mesh.faces, p.stars);
    Eigen::VectorXd terms;
    const double total = energy.evaluate(p.mesh.vertices, nullptr, &terms);
    EXPECT_LT(std::abs(total), 1e-12);
    EXPECT_LT(terms.cwiseAbs().maxCoeff(), 1e-13);
  }
}

TEST(CovarianceEnergy, PositiveOnSphereAndOmitsValenceThreeAndBoundary)
{
  const Prepared sphere(makeIcosphere(2));
  CovarianceEnergy energy(sphere.mesh.faces, sphere.stars);
  Eigen::VectorXd terms;
  EXPECT_GT(energy.evaluate(sphere.mesh.vertices, nullptr, &terms), 1e-3);
  EXPECT_GT(terms.minCoeff(), 0.0);

  // A cube's corners have valence 3 at n = 1: they carry no term although they are curved.
  const Prepared cube(makeCube(1));
  CovarianceEnergy cubeEnergy(cube.mesh.faces, cube.stars);
  Eigen::VectorXd cubeTerms;
  cubeEnergy.evaluate(cube.mesh.vertices, nullptr, &cubeTerms);
  for (Index v = 0; v < cube.mesh.numberOfVertices(); ++v)
  {
    if (cube.stars.faceDegree(v) < 4)
    {
      EXPECT_EQ(cubeTerms[v], 0.0);
    }
  }

  // Boundary vertices of a curved open patch carry no term.
  const Prepared cap(makeNoisyDevelopableSheet(6, 6, 1.0, 0.3, 9));
  CovarianceEnergy capEnergy(cap.mesh.faces, cap.stars);
  Eigen::VectorXd capTerms;
  capEnergy.evaluate(cap.mesh.vertices, nullptr, &capTerms);
  for (Index v = 0; v < cap.mesh.numberOfVertices(); ++v)
  {
    if (cap.stars.isBoundary(v))
    {
      EXPECT_EQ(capTerms[v], 0.0);
    }
  }
  EXPECT_GT(capTerms.sum(), 0.0);
}

TEST(CovarianceEnergy, ScaleInvariant)
{
  const Prepared p(perturbVertices(makeIcosphere(1), 0.05, 8));
  CovarianceEnergy energy(p.mesh.faces, p.stars);
  const double e1 = energy.evaluate(p.mesh.vertices, nullptr, nullptr);
  const double e2 = energy.evaluate(37.5 * p.mesh.vertices, nullptr, nullptr);
  EXPECT_NEAR(e1, e2, 1e-12 * e1);
}

TEST(CovarianceEnergy, GradientMatchesFiniteDifferencesOnRandomClosedMeshes)
{
  for (unsigned seed : { 1u, 2u, 3u })
  {
    expectGradientMatches(Prepared(perturbVertices(makeIcosphere(1), 0.06, seed)), 1e-6);
  }
  expectGradientMatches(Prepared(perturbVertices(makeTorus(10, 7), 0.04, 4)), 1e-6);
}

TEST(CovarianceEnergy, GradientMatchesFiniteDifferencesOnRandomOpenMeshes)
{
  expectGradientMatches(Prepared(makeNoisyDevelopableSheet(6, 5, 1.5, 0.25, 5)), 1e-6);
  expectGradientMatches(Prepared(perturbVertices(makeOpenCylinder(8, 3), 0.05, 6)), 1e-6);
}

TEST(CovarianceEnergy, ResultsDoNotDependOnTheThreadCount)
{
#ifdef _OPENMP
  const Prepared p(perturbVertices(makeIcosphere(3), 0.01, 12));
  CovarianceEnergy energy(p.mesh.faces, p.stars);
  const int saved = omp_get_max_threads();
  Eigen::MatrixX3d g1, g2;
  omp_set_num_threads(1);
  const double e1 = energy.evaluate(p.mesh.vertices, &g1, nullptr);
  omp_set_num_threads(2);
  const double e2 = energy.evaluate(p.mesh.vertices, &g2, nullptr);
  omp_set_num_threads(saved);
  EXPECT_EQ(e1, e2);
  EXPECT_EQ(g1, g2);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

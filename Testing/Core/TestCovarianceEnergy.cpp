#include "developability/energy/CovarianceEnergy.h"
#include "developability/energy/EnergyAssembly.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/mesh/ProceduralMeshes.h"

#include "TestUtilities.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <vector>
#include <limits>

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

// The closed-form + Jacobi solver against Eigen's iterative QR solver on matrices that stress
// it: random covariances of vertex stars (flat, hinge, cone-like), exact and nearly repeated
// eigenvalues in random frames, rank 0/1/2, diagonal and permuted diagonal, scales 1e-150 … 1e150.
TEST(SmallestEigenpair, MatchesTheIterativeSolverOnHardMatrices)
{
  std::mt19937 generator(11);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Matrix3d> matrices;
  auto randomFrame = [&]()
  {
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        R(r, c) = normal(generator);
    return Eigen::Matrix3d(Eigen::HouseholderQR<Eigen::Matrix3d>(R).householderQ());
  };
  const std::vector<Eigen::Vector3d> spectra = { { 0, 0, 0 }, { 1, 1, 1 }, { 0, 0, 1 },
    { 0, 1, 1 }, { 0, 1, 2 }, { 1e-12, 1, 1 - 1e-9 }, { 1e-16, 1e-16, 1 }, { 1e-8, 2e-8, 1 },
    { 1, 1 + 1e-12, 2 }, { 3, 3 + 1e-7, 3 + 2e-7 }, { 0, 1e-300, 1 } };
  for (const Eigen::Vector3d& spectrum : spectra)
  {
    matrices.push_back(spectrum.asDiagonal());
    for (int k = 0; k < 20; ++k)
    {
      const Eigen::Matrix3d Q = randomFrame();
      matrices.push_back(Q * spectrum.asDiagonal() * Q.transpose());
    }
  }
  matrices.push_back((Eigen::Matrix3d() << 0, 0, 0, 0, 2, 0, 0, 0, 1).finished());
  for (int k = 0; k < 3000; ++k) // stars of six normals with spreads 1 … 1e-6, half of them hinges
  {
    const double spread = std::pow(10.0, -(k % 7));
    const Eigen::Vector3d axis = Eigen::Vector3d(normal(generator), normal(generator),
      normal(generator)).normalized();
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    for (int j = 0; j < 6; ++j)
    {
      Eigen::Vector3d N = axis +
        spread * Eigen::Vector3d(normal(generator), normal(generator), normal(generator));
      if (k % 2 == 1 && j % 2 == 1)
      {
        N += Eigen::Vector3d(0.3, 0.5, 0.1);
      }
      A += (1.0 + 0.1 * normal(generator)) * N.normalized() * N.normalized().transpose();
    }
    matrices.push_back(A);
  }
  const size_t unscaled = matrices.size();
  for (size_t k = 0; k < unscaled; k += 7)
  {
    matrices.push_back(1e150 * matrices[k]);
    matrices.push_back(1e-150 * matrices[k]);
  }
  for (const Eigen::Matrix3d& A : matrices)
  {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> reference(A);
    double lambda = 0.0;
    Eigen::Vector3d x;
    smallestEigenpair(A, lambda, x);
    const double size = std::max(A.norm(), std::numeric_limits<double>::min());
    ASSERT_NEAR(lambda, reference.eigenvalues()[0], 1e-14 * size) << A;
    ASSERT_NEAR(x.norm(), 1.0, 1e-14) << A;
    ASSERT_LT((A * x - lambda * x).norm(), 1e-14 * size) << A;
    // Where λ_min is simple (gap above 1e-6 |A|), the eigenvector itself, up to sign.
    const double gap = reference.eigenvalues()[1] - reference.eigenvalues()[0];
    if (gap > 1e-6 * size)
    {
      ASSERT_NEAR(std::abs(x.dot(reference.eigenvectors().col(0))), 1.0, 1e-12 * size / gap) << A;
    }
  }
  // A power-of-two scale is exact: the same eigenvector and the eigenvalue times the scale, bit
  // for bit, also where the scale's exponent leaves the fast path (|exponent| ≥ 1000).
  for (size_t k = 0; k < unscaled; k += 5)
  {
    double lambda = 0.0;
    Eigen::Vector3d x;
    smallestEigenpair(matrices[k], lambda, x);
    for (const int e : { -1000, -990, -20, 20, 990, 1000 })
    {
      const Eigen::Matrix3d scaled = std::ldexp(1.0, e) * matrices[k];
      const double smallestEntry =
        (matrices[k].array() == 0.0).select(1.0, scaled.cwiseAbs()).minCoeff();
      if (smallestEntry < std::numeric_limits<double>::min())
      {
        continue; // a subnormal entry: not an exact copy of the matrix
      }
      double scaledLambda = 0.0;
      Eigen::Vector3d scaledX;
      smallestEigenpair(scaled, scaledLambda, scaledX);
      ASSERT_EQ(scaledLambda, std::ldexp(lambda, e)) << e << "\n" << matrices[k];
      ASSERT_EQ(scaledX, x) << e;
    }
  }
  // Subnormal entries only: still an eigenpair, to the precision left.
  {
    const Eigen::Matrix3d tiny = 1e-310 * matrices[87]; // spectrum (0, 1, 2), rotated
    double lambda = 0.0;
    Eigen::Vector3d x;
    smallestEigenpair(tiny, lambda, x);
    ASSERT_GT(tiny.cwiseAbs().maxCoeff(), 0.0);
    ASSERT_NEAR(x.norm(), 1.0, 1e-14);
    double unscaledLambda = 0.0; // ≈ 0, a simple eigenvalue
    Eigen::Vector3d unscaledX;
    smallestEigenpair(matrices[87], unscaledLambda, unscaledX);
    ASSERT_NEAR(std::abs(x.dot(unscaledX)), 1.0, 1e-9);
    ASSERT_LE(std::abs(lambda), 1e-310 * 1e-9);
  }
  // Side by side (smallestEigenpairs) the results are those of one matrix at a time, bit for bit,
  // whatever the neighbours: special lanes mixed in, a count that is not a multiple of the lanes.
  {
    std::vector<Eigen::Matrix3d> mixed(matrices.begin(), matrices.end());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double infinity = std::numeric_limits<double>::infinity();
    for (const Eigen::Matrix3d& special :
      { Eigen::Matrix3d(Eigen::Matrix3d::Zero()), Eigen::Matrix3d(Eigen::Matrix3d::Constant(nan)),
        Eigen::Matrix3d(Eigen::Matrix3d::Identity() * infinity),
        Eigen::Matrix3d(1e-310 * matrices[87]),
        Eigen::Matrix3d(std::ldexp(1.0, 1010) * matrices[90]),
        Eigen::Matrix3d(Eigen::Matrix3d::Identity()) })
    {
      mixed.insert(mixed.begin() + static_cast<long>(mixed.size() / 3), special);
      mixed.insert(mixed.begin() + 5, special);
    }
    mixed.push_back(matrices[1]); // an odd count
    std::vector<double> lambdas(mixed.size());
    std::vector<Eigen::Vector3d> vectors(mixed.size());
    smallestEigenpairs(
      mixed.data(), static_cast<Index>(mixed.size()), lambdas.data(), vectors.data());
    for (size_t k = 0; k < mixed.size(); ++k)
    {
      double lambda = 0.0;
      Eigen::Vector3d x;
      smallestEigenpair(mixed[k], lambda, x);
      if (std::isnan(lambda))
      {
        ASSERT_TRUE(std::isnan(lambdas[k])) << k;
        continue;
      }
      ASSERT_EQ(lambdas[k], lambda) << k << "\n" << mixed[k];
      ASSERT_EQ(vectors[k], x) << k;
    }
  }
  // Non-finite input gives a non-finite eigenvalue (detected by the flow), never a hang.
  double lambda = 0.0;
  Eigen::Vector3d x;
  smallestEigenpair(Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN()), lambda, x);
  EXPECT_FALSE(std::isfinite(lambda));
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

TEST(CovarianceEnergy, GradientEqualsThePerCornerAssemblyOfEquations7To10)
{
  // The energy sums its gradient per face through the edges' N × E; here every owner corner is
  // assembled on its own by VertexTermGradient from ∂λ/∂N = 2θ (xᵀN) x and ∂λ/∂θ = (xᵀN)².
  for (const TriangleMesh& mesh : { perturbVertices(makeIcosphere(2), 0.05, 21),
         makeNoisyDevelopableSheet(7, 6, 1.5, 0.3, 22), perturbVertices(makeTorus(9, 6), 0.05, 23) })
  {
    const Prepared p(mesh);
    CovarianceEnergy energy(p.mesh.faces, p.stars);
    Eigen::MatrixX3d gradient;
    energy.evaluate(p.mesh.vertices, &gradient, nullptr);
    const FaceGeometry geometry = computeFaceGeometry(p.mesh.vertices, p.mesh.faces);
    const NormalCovariance covariance =
      computeNormalCovariance(p.mesh.vertices, p.mesh.faces, p.stars);
    VertexTermGradient reference;
    reference.reset(p.mesh.numberOfFaces());
    for (Index f = 0; f < p.mesh.numberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const Index v = p.mesh.faces(f, c);
        if (!hasEnergyTerm(p.stars, v))
        {
          continue;
        }
        const Eigen::Vector3d x = covariance.rulingDirection.row(v).transpose();
        const double xN = x.dot(geometry.normals.row(f).transpose());
        FaceSensitivity sensitivity;
        sensitivity.normal = 2.0 * geometry.angles(f, c) * xN * x;
        sensitivity.cornerAngle = xN * xN;
        reference.setFaceContribution(f, c, sensitivity, p.mesh.vertices, p.mesh.faces, geometry);
      }
    }
    Eigen::MatrixX3d expected;
    reference.gather(p.stars, expected);
    const double scale = expected.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_LT((gradient - expected).cwiseAbs().maxCoeff(), 1e-13 * scale);
  }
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

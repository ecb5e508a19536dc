#include "developability/energy/CovarianceMaxEnergy.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/mesh/ProceduralMeshes.h"

#include "TestUtilities.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

using namespace developability;
using developability::testing::finiteDifferenceGradient;
using Prepared = developability::testing::PreparedMesh;
using developability::testing::relativeError;

namespace
{

using Normals = std::vector<Eigen::Vector3d>;

/// φ(u) = max_f ⟨u, N_f⟩² (paper App. B.4), zero normals included (they add 0).
double objective(const Normals& normals, const Eigen::Vector3d& u)
{
  double maximum = 0.0;
  for (const Eigen::Vector3d& N : normals)
  {
    const double projection = u.dot(N);
    maximum = std::max(maximum, projection * projection);
  }
  return maximum;
}

/// One candidate of the naive enumeration: the circumcentre of a triple of sites and φ there.
struct NaiveCandidate
{
  double value;
  Eigen::Vector3d direction;
};

/// Every triple of distinct sites of {±N_f} (both signs, all orders collapsed to p < q < r), its
/// plain circumcentre (b − a) × (c − a) normalized, skipped when |w| < 1e-12, and φ there.
std::vector<NaiveCandidate> naiveCandidates(const Normals& normals)
{
  Normals sites;
  for (const Eigen::Vector3d& N : normals)
  {
    if (N.squaredNorm() > 0.0)
    {
      sites.push_back(N);
      sites.push_back(-N);
    }
  }
  std::vector<NaiveCandidate> candidates;
  const size_t n = sites.size();
  for (size_t p = 0; p < n; ++p)
    for (size_t q = p + 1; q < n; ++q)
      for (size_t r = q + 1; r < n; ++r)
      {
        const Eigen::Vector3d w = (sites[q] - sites[p]).cross(sites[r] - sites[p]);
        if (w.norm() < 1e-12)
        {
          continue;
        }
        const Eigen::Vector3d u = w.normalized();
        candidates.push_back({ objective(normals, u), u });
      }
  return candidates;
}

/// min φ over the naive candidates; 0 when there is none (all normals parallel: φ(u) = 0 for u ⟂
/// N).
double naiveLambda(const Normals& normals)
{
  const std::vector<NaiveCandidate> candidates = naiveCandidates(normals);
  double best = candidates.empty() ? 0.0 : std::numeric_limits<double>::infinity();
  for (const NaiveCandidate& c : candidates)
  {
    best = std::min(best, c.value);
  }
  return best;
}

/// True when the minimizer is a unique Voronoi vertex with a margin: every candidate at another
/// point is worse by more than @p margin, and exactly three faces attain φ within @p margin there.
bool hasUniqueMinimizer(const Normals& normals, double margin)
{
  const std::vector<NaiveCandidate> candidates = naiveCandidates(normals);
  size_t bestIndex = 0;
  for (size_t k = 1; k < candidates.size(); ++k)
  {
    if (candidates[k].value < candidates[bestIndex].value)
    {
      bestIndex = k;
    }
  }
  const NaiveCandidate& best = candidates[bestIndex];
  for (const NaiveCandidate& c : candidates)
  {
    const bool samePoint = std::abs(c.direction.dot(best.direction)) > 1.0 - 1e-9;
    if (!samePoint && c.value < best.value + margin)
    {
      return false;
    }
  }
  int attaining = 0;
  for (const Eigen::Vector3d& N : normals)
  {
    const double projection = best.direction.dot(N);
    attaining += projection * projection > best.value - margin ? 1 : 0;
  }
  return attaining == 3;
}

/// min φ over a Fibonacci lattice of the sphere, refined around the best samples by a zooming
/// grid search: a (21 × 21) grid on the tangent plane of half-width r around the current best
/// point, recentred on the grid's best point, r shrinking by 0.6 per level.
double sampledMinimum(const Normals& normals, int latticeSize = 20000, int seeds = 12)
{
  std::vector<std::pair<double, Eigen::Vector3d>> samples;
  samples.reserve(latticeSize);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < latticeSize; ++k)
  {
    const double z = 1.0 - (2.0 * k + 1.0) / latticeSize;
    const double radius = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d u(radius * std::cos(golden * k), radius * std::sin(golden * k), z);
    samples.emplace_back(objective(normals, u), u);
  }
  std::partial_sort(samples.begin(), samples.begin() + seeds, samples.end(),
    [](const auto& x, const auto& y) { return x.first < y.first; });
  const double spacing = std::sqrt(4.0 * M_PI / latticeSize);
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  double best = samples[0].first;
  for (int s = 0; s < seeds; ++s)
  {
    Eigen::Vector3d u = samples[s].second;
    double value = samples[s].first;
    for (double halfWidth = 2.0 * spacing; halfWidth > 1e-13; halfWidth *= 0.8)
    {
      const Eigen::Vector3d t1 =
        Eigen::AngleAxisd(angle(generator), u).toRotationMatrix() * u.unitOrthogonal();
      const Eigen::Vector3d t2 = u.cross(t1);
      Eigen::Vector3d bestU = u;
      for (int i = -10; i <= 10; ++i)
      {
        for (int j = -10; j <= 10; ++j)
        {
          const Eigen::Vector3d trial = (u + (halfWidth / 10.0) * (i * t1 + j * t2)).normalized();
          const double trialValue = objective(normals, trial);
          if (trialValue < value)
          {
            value = trialValue;
            bestU = trial;
          }
        }
      }
      u = bestU;
    }
    best = std::min(best, value);
  }
  return best;
}

Normals randomNormals(std::mt19937& generator, int count)
{
  std::normal_distribution<double> normal;
  Normals normals(count);
  for (Eigen::Vector3d& N : normals)
  {
    N = Eigen::Vector3d(normal(generator), normal(generator), normal(generator)).normalized();
  }
  return normals;
}

/// The unit normals of the star of v, in star order, from the face geometry.
Normals starNormals(const Prepared& p, const FaceGeometry& g, Index v)
{
  Normals normals;
  for (Index s = p.stars.offsets[v]; s < p.stars.offsets[v + 1]; ++s)
  {
    normals.push_back(g.normals.row(p.stars.faces[s]).transpose());
  }
  return normals;
}

/// The unit normals of the faces containing v, found by scanning all faces (not the stars).
Normals scannedNormals(const Prepared& p, const FaceGeometry& g, Index v)
{
  Normals normals;
  for (Index f = 0; f < p.mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (p.mesh.faces(f, c) == v)
      {
        normals.push_back(g.normals.row(f).transpose());
      }
    }
  }
  return normals;
}

bool ownsTerm(const Prepared& p, Index v)
{
  return !p.stars.isBoundary(v) && p.stars.faceDegree(v) >= 4;
}

bool everyTermHasUniqueMinimizer(const Prepared& p, double margin)
{
  const FaceGeometry g = computeFaceGeometry(p.mesh.vertices, p.mesh.faces);
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    if (ownsTerm(p, v) && !hasUniqueMinimizer(scannedNormals(p, g, v), margin))
    {
      return false;
    }
  }
  return true;
}

/// perturbVertices(base, amplitude, seed) for the first seed ≥ @p firstSeed whose every vertex
/// term has a unique minimizer with margin @p margin. A central difference step h = 1e-6 changes
/// the candidate values of these meshes by ~1e-6 (|∂φ/∂f| ≲ 1), far below the default margin.
Prepared drawWithMargin(
  const TriangleMesh& base, double amplitude, unsigned firstSeed, double margin = 2e-5)
{
  for (unsigned seed = firstSeed; seed < firstSeed + 200; ++seed)
  {
    Prepared p(perturbVertices(base, amplitude, seed));
    if (everyTermHasUniqueMinimizer(p, margin))
    {
      return p;
    }
  }
  ADD_FAILURE() << "no random mesh with a unique minimizer at every vertex";
  return Prepared(perturbVertices(base, amplitude, firstSeed));
}

double gradientError(const Prepared& p)
{
  EXPECT_TRUE(everyTermHasUniqueMinimizer(p, 2e-5));
  CovarianceMaxEnergy energy(p.mesh.faces, p.stars);
  Eigen::MatrixX3d gradient;
  energy.evaluate(p.mesh.vertices, &gradient, nullptr);
  const Eigen::MatrixX3d fd = finiteDifferenceGradient([&](const Eigen::MatrixX3d& x)
    { return energy.evaluate(x, nullptr, nullptr); },
    p.mesh.vertices, 1e-6);
  return relativeError(gradient, fd);
}

/// The relative error of ∂λ^max/∂N_f (addMaximalCovarianceNormalGradient) against central
/// differences with respect to each normal as a free vector of R³.
double normalGradientError(const Normals& normals)
{
  const int count = static_cast<int>(normals.size());
  const MaximalCovarianceSolution solution = minimizeMaximalCovariance(normals.data(), count);
  Normals gradient(count, Eigen::Vector3d::Zero());
  addMaximalCovarianceNormalGradient(normals.data(), solution, gradient.data());
  Eigen::VectorXd analytic(3 * count), numeric(3 * count);
  Normals probe = normals;
  const double h = 1e-7;
  for (int f = 0; f < count; ++f)
  {
  for (int c = 0; c < 3; ++c)
  {
    probe[f][c] = normals[f][c] + h;
    const double plus = minimizeMaximalCovariance(probe.data(), count).value;
    probe[f][c] = normals[f][c] - h;
    const double minus = minimizeMaximalCovariance(probe.data(), count).value;
    probe[f][c] = normals[f][c];
    numeric[3 * f + c] = (plus - minus) / (2.0 * h);
    analytic[3 * f + c] = gradient[f][c];
  }
  }
  return relativeError(analytic, numeric);
}

} // namespace

TEST(MaximalCovariance, MatchesNaiveTripleEnumerationOnRandomNormals)
{
  std::mt19937 generator(1);
  for (int trial = 0; trial < 300; ++trial)
  {
    const Normals normals = randomNormals(generator, 4 + trial % 7);
    const MaximalCovarianceSolution solution =
      minimizeMaximalCovariance(normals.data(), static_cast<int>(normals.size()));
    const double reference = naiveLambda(normals);
    EXPECT_LE(std::abs(solution.value - reference), 1e-9 * reference) << "trial " << trial;
    EXPECT_NEAR(solution.direction.norm(), 1.0, 1e-15);
    EXPECT_EQ(objective(normals, solution.direction), solution.value); // φ(v) exactly
    EXPECT_GT(solution.value, 0.0);
  }
}

TEST(MaximalCovariance, NotAboveTheDenseSphereSamplingMinimum)
{
  std::mt19937 generator(2);
  for (int trial = 0; trial < 40; ++trial)
  {
    const Normals normals = randomNormals(generator, 4 + trial % 6);
    const double value =
      minimizeMaximalCovariance(normals.data(), static_cast<int>(normals.size())).value;
    const double sampled = sampledMinimum(normals);
    EXPECT_LE(value, sampled + 1e-14) << "trial " << trial;
    EXPECT_GE(value, sampled - 1e-9) << "trial " << trial;
  }
}

TEST(MaximalCovariance, ZeroForHingeAndFlatStars)
{
  std::mt19937 generator(3);
  for (int trial = 0; trial < 50; ++trial)
  {
    const Normals pair = randomNormals(generator, 2);
    // Hinge: normals in two directions (repeated exactly, and with either orientation).
    const Normals hinge = { pair[0], pair[0], pair[1], -pair[0], pair[1], pair[1] };
    const MaximalCovarianceSolution h = minimizeMaximalCovariance(hinge.data(), 6);
    EXPECT_LE(h.value, 1e-12);
    EXPECT_NEAR(std::abs(h.direction.dot(pair[0].cross(pair[1]).normalized())), 1.0, 1e-12);
    // Flat with all normals bitwise equal or opposite: every triple is redundant; fallback u ⟂ N.
    const Normals flat = { pair[0], pair[0], -pair[0], pair[0], pair[0] };
    const MaximalCovarianceSolution f = minimizeMaximalCovariance(flat.data(), 5);
    EXPECT_LE(f.value, 1e-12);
    EXPECT_EQ(f.siteNormal[2], -1);
    EXPECT_NEAR(f.direction.norm(), 1.0, 1e-15);
    // Flat with normals equal up to rounding (a rotated plane): the triples (N, N', −N'') give 0.
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.3 + trial, pair[1]).toRotationMatrix();
    Normals rounded;
    for (int k = 0; k < 6; ++k)
    {
      const Eigen::Vector3d rotated = rotation * (pair[0] * (1.0 + k * 1e-16));
      rounded.push_back(rotated.normalized());
    }
    EXPECT_LE(minimizeMaximalCovariance(rounded.data(), 6).value, 1e-12);
  }
  // Zero normals (zero-area faces) are no sites; a star with no site has λ = 0 and no maximizer.
  const Normals withZeros = { Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(),
    Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX() };
  const MaximalCovarianceSolution z = minimizeMaximalCovariance(withZeros.data(), 4);
  EXPECT_LE(z.value, 1e-30);
  EXPECT_NE(z.siteNormal[0], 0);
  EXPECT_NE(z.siteNormal[0], 2);
  const Normals none(5, Eigen::Vector3d::Zero());
  const MaximalCovarianceSolution n = minimizeMaximalCovariance(none.data(), 5);
  EXPECT_EQ(n.value, 0.0);
  EXPECT_EQ(n.maximizingNormal, -1);
}

TEST(MaximalCovariance, NormalGradientMatchesFiniteDifferences)
{
  std::mt19937 generator(4);
  int tested = 0;
  while (tested < 40)
  {
    const Normals normals = randomNormals(generator, 4 + tested % 5);
    if (!hasUniqueMinimizer(normals, 1e-3))
    {
      continue;
    }
    ++tested;
    EXPECT_LT(normalGradientError(normals), 1e-6);
  }
}

// Stars above kEnumeratedStarSize faces take their candidates from the hull of the sites: the
// same λ as the naive enumeration on general, cone-like (cocircular), repeated and hinge stars.
TEST(MaximalCovariance, LargeStarsMatchTheNaiveEnumeration)
{
  std::mt19937 generator(11);
  std::normal_distribution<double> noise;
  for (int trial = 0; trial < 24; ++trial)
  {
    const int count = kEnumeratedStarSize + 1 + (trial * 7) % 30;
    Normals normals;
    const int kind = trial % 4;
    if (kind == 0)
    {
      normals = randomNormals(generator, count); // general position
    }
    else if (kind == 1 || kind == 2)
    {
      // A cone apex: normals on one circle (exactly, or within 1e-6), around a random axis.
      const Eigen::Vector3d axis = randomNormals(generator, 1)[0];
      const Eigen::Vector3d u = axis.unitOrthogonal();
      const Eigen::Vector3d v = axis.cross(u);
      const double tilt = 0.3 + 0.1 * trial;
      for (int k = 0; k < count; ++k)
      {
        const double angle = 2.0 * 3.141592653589793 * k / count;
        Eigen::Vector3d n =
          std::cos(tilt) * axis + std::sin(tilt) * (std::cos(angle) * u + std::sin(angle) * v);
        if (kind == 2)
        {
          n += 1e-6 * Eigen::Vector3d(noise(generator), noise(generator), noise(generator));
        }
        normals.push_back(n.normalized());
      }
    }
    else
    {
      // Repeated normals (flat parts of the star) and a few others.
      const Normals few = randomNormals(generator, 5);
      for (int k = 0; k < count; ++k)
      {
        normals.push_back(k % 3 == 0 ? few[k % 5] : few[0]);
      }
    }
    const MaximalCovarianceSolution solution =
      minimizeMaximalCovariance(normals.data(), static_cast<int>(normals.size()));
    const double reference = naiveLambda(normals);
    EXPECT_LE(std::abs(solution.value - reference), 1e-9 * std::max(reference, 1e-12))
      << "trial " << trial << " kind " << kind << " count " << count;
    EXPECT_NEAR(solution.direction.norm(), 1.0, 1e-15);
    EXPECT_EQ(objective(normals, solution.direction), solution.value); // φ(v) exactly
  }
  // A hinge of many faces (normals on a great circle): λ = 0 at its pole.
  const Normals pair = randomNormals(generator, 2);
  Normals hinge;
  for (int k = 0; k < 40; ++k)
  {
    const double t = 0.05 * k;
    hinge.push_back((
      std::cos(t) * pair[0] + std::sin(t) * (pair[1] - pair[1].dot(pair[0]) * pair[0]).normalized())
                      .normalized());
  }
  EXPECT_LE(minimizeMaximalCovariance(hinge.data(), 40).value, 1e-12);
}

TEST(MaximalCovariance, LargeStarGradientMatchesFiniteDifferences)
{
  std::mt19937 generator(12);
  int tested = 0;
  while (tested < 6)
  {
    const Normals normals = randomNormals(generator, kEnumeratedStarSize + 2 + 3 * tested);
    if (!hasUniqueMinimizer(normals, 1e-3))
    {
      continue;
    }
    ++tested;
    EXPECT_LT(normalGradientError(normals), 1e-6);
  }
}

TEST(CovarianceMaxEnergy, MatchesTheNaiveEnumerationPerVertex)
{
  // Random meshes, and a cube (flat, hinge and corner stars with repeated normals).
  for (const TriangleMesh& mesh : { perturbVertices(makeIcosphere(2), 0.02, 3),
         perturbVertices(makeTorus(12, 8), 0.03, 4), makeNoisyDevelopableSheet(8, 6, 1.5, 0.2, 5),
         perturbVertices(makeOpenCylinder(8, 3), 0.05, 7), makeCube(3) })
  {
    const Prepared p(mesh);
    CovarianceMaxEnergy energy(p.mesh.faces, p.stars);
    Eigen::VectorXd terms;
    const double total = energy.evaluate(p.mesh.vertices, nullptr, &terms);
    const FaceGeometry g = computeFaceGeometry(p.mesh.vertices, p.mesh.faces);
    double referenceTotal = 0.0;
    for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
    {
      if (!ownsTerm(p, v))
      {
        EXPECT_EQ(terms[v], 0.0);
        continue;
      }
      const double reference = naiveLambda(scannedNormals(p, g, v));
      referenceTotal += reference;
      EXPECT_LE(std::abs(terms[v] - reference), 1e-9 * reference + 1e-15) << "vertex " << v;
      // The reported direction attains the reported value exactly.
      const Eigen::Vector3d direction = energy.minimizingDirections().row(v).transpose();
      EXPECT_EQ(objective(starNormals(p, g, v), direction), terms[v]);
    }
    EXPECT_NEAR(total, referenceTotal, 1e-9 * referenceTotal + 1e-13);
  }
}

TEST(CovarianceMaxEnergy, NotAboveTheDenseSphereSamplingMinimumPerVertex)
{
  const Prepared p(perturbVertices(makeIcosphere(1), 0.05, 6));
  CovarianceMaxEnergy energy(p.mesh.faces, p.stars);
  Eigen::VectorXd terms;
  energy.evaluate(p.mesh.vertices, nullptr, &terms);
  const FaceGeometry g = computeFaceGeometry(p.mesh.vertices, p.mesh.faces);
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    const double sampled = sampledMinimum(scannedNormals(p, g, v));
    EXPECT_LE(terms[v], sampled + 1e-14) << "vertex " << v;
    EXPECT_GE(terms[v], sampled - 1e-9) << "vertex " << v;
  }
}

TEST(CovarianceMaxEnergy, ZeroOnDevelopableSurfaces)
{
  for (const TriangleMesh& mesh :
    { makeOpenCylinder(16, 6), makeOpenCone(14, 5), makeFoldedSheet(10, 1.3),
      makeFoldedSheet(8, 0.0), makeNoisyDevelopableSheet(12, 8, 2.0, 0.0, 1) })
  {
    const Prepared p(mesh);
    CovarianceMaxEnergy energy(p.mesh.faces, p.stars);
    Eigen::VectorXd terms;
    Eigen::MatrixX3d gradient;
    const double total = energy.evaluate(p.mesh.vertices, &gradient, &terms);
    EXPECT_LE(std::abs(total), 1e-12);
    EXPECT_LE(terms.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_TRUE(gradient.allFinite());
  }
}

TEST(CovarianceMaxEnergy, PositiveOnIcospheres)
{
  for (int subdivisions = 0; subdivisions <= 2; ++subdivisions)
  {
    const Prepared p(makeIcosphere(subdivisions));
    CovarianceMaxEnergy energy(p.mesh.faces, p.stars);
    Eigen::VectorXd terms;
    energy.evaluate(p.mesh.vertices, nullptr, &terms);
    EXPECT_GT(terms.minCoeff(), 0.0) << "subdivisions " << subdivisions;
  }
}

TEST(CovarianceMaxEnergy, OmitsValenceThreeAndBoundaryVertices)
{
  const Prepared cube(makeCube(1));
  CovarianceMaxEnergy cubeEnergy(cube.mesh.faces, cube.stars);
  Eigen::VectorXd cubeTerms;
  cubeEnergy.evaluate(cube.mesh.vertices, nullptr, &cubeTerms);
  for (Index v = 0; v < cube.mesh.numberOfVertices(); ++v)
  {
    if (cube.stars.faceDegree(v) < 4)
    {
      EXPECT_EQ(cubeTerms[v], 0.0);
    }
  }
  const Prepared cap(makeNoisyDevelopableSheet(6, 6, 1.0, 0.3, 9));
  CovarianceMaxEnergy capEnergy(cap.mesh.faces, cap.stars);
  Eigen::VectorXd capTerms;
  capEnergy.evaluate(cap.mesh.vertices, nullptr, &capTerms);
  for (Index v = 0; v < cap.mesh.numberOfVertices(); ++v)
  {
    if (cap.stars.isBoundary(v))
    {
      EXPECT_EQ(capTerms[v], 0.0);
      EXPECT_EQ(capEnergy.minimizingDirections().row(v).norm(), 0.0);
    }
  }
  EXPECT_GT(capTerms.sum(), 0.0);
}

TEST(CovarianceMaxEnergy, ScaleInvariant)
{
  const Prepared p(perturbVertices(makeIcosphere(1), 0.05, 8));
  CovarianceMaxEnergy energy(p.mesh.faces, p.stars);
  const double e1 = energy.evaluate(p.mesh.vertices, nullptr, nullptr);
  const double e2 = energy.evaluate(37.5 * p.mesh.vertices, nullptr, nullptr);
  EXPECT_NEAR(e1, e2, 1e-12 * e1);
}

TEST(CovarianceMaxEnergy, GradientMatchesFiniteDifferencesOnRandomClosedMeshes)
{
  for (unsigned seed : { 1u, 100u, 200u })
  {
    EXPECT_LT(gradientError(drawWithMargin(makeIcosphere(1), 0.06, seed)), 1e-6);
  }
  EXPECT_LT(gradientError(drawWithMargin(makeTorus(10, 7), 0.04, 4)), 1e-6);
}

TEST(CovarianceMaxEnergy, GradientMatchesFiniteDifferencesOnRandomOpenMeshes)
{
  EXPECT_LT(
    gradientError(drawWithMargin(makeNoisyDevelopableSheet(6, 5, 1.5, 0.0, 5), 0.08, 5)), 1e-6);
  EXPECT_LT(
    gradientError(drawWithMargin(makeNoisyDevelopableSheet(7, 6, 0.5, 0.0, 6), 0.06, 6)), 1e-6);
}

TEST(CovarianceMaxEnergy, NegativeSubgradientIsADescentDirection)
{
  const std::vector<TriangleMesh> meshes = { perturbVertices(makeIcosphere(1), 0.06, 21),
    perturbVertices(makeIcosphere(2), 0.02, 22), perturbVertices(makeTorus(10, 7), 0.04, 23),
    makeNoisyDevelopableSheet(8, 6, 1.5, 0.25, 24), perturbVertices(makeCube(3), 0.05, 25),
    makeNoisyDevelopableSheet(10, 8, 2.0, 0.01, 26),
    perturbVertices(makeOpenCylinder(12, 4), 0.005, 27) };
  for (const TriangleMesh& mesh : meshes)
  {
    const Prepared p(mesh);
    CovarianceMaxEnergy energy(p.mesh.faces, p.stars);
    Eigen::MatrixX3d gradient;
    const double e0 = energy.evaluate(p.mesh.vertices, &gradient, nullptr);
    ASSERT_GT(gradient.norm(), 0.0);
    for (double displacement : { 1e-4, 1e-6 })
    {
      const double t = displacement / gradient.rowwise().norm().maxCoeff();
      const double e1 = energy.evaluate(p.mesh.vertices - t * gradient, nullptr, nullptr);
      EXPECT_LT(e1, e0) << "max displacement " << displacement;
    }
  }
}

TEST(CovarianceMaxEnergy, ResultsDoNotDependOnTheThreadCount)
{
#ifdef _OPENMP
  const Prepared p(perturbVertices(makeIcosphere(3), 0.01, 12));
  CovarianceMaxEnergy energy(p.mesh.faces, p.stars);
  const int saved = omp_get_max_threads();
  Eigen::MatrixX3d g1, g2;
  Eigen::VectorXd t1, t2;
  omp_set_num_threads(1);
  const double e1 = energy.evaluate(p.mesh.vertices, &g1, &t1);
  omp_set_num_threads(2);
  const double e2 = energy.evaluate(p.mesh.vertices, &g2, &t2);
  omp_set_num_threads(saved);
  EXPECT_EQ(e1, e2);
  EXPECT_EQ(t1, t2);
  EXPECT_EQ(g1, g2);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

TEST(CovarianceMaxEnergy, FiniteWithDegenerateTriangles)
{
  const Prepared p(perturbVertices(makeIcosphere(1), 0.03, 31));
  CovarianceMaxEnergy energy(p.mesh.faces, p.stars);
  const Eigen::Vector3i face = p.mesh.faces.row(0).transpose();
  // Nearly degenerate: corner 2 almost on the edge (corner 0, corner 1).
  Eigen::MatrixX3d nearly = p.mesh.vertices;
  const Eigen::Vector3d x0 = nearly.row(face[0]).transpose();
  const Eigen::Vector3d x1 = nearly.row(face[1]).transpose();
  nearly.row(face[2]) = (0.5 * (x0 + x1) + 1e-10 * (x1 - x0).unitOrthogonal()).transpose();
  // Exactly zero area: corner 2 moved onto corner 0.
  Eigen::MatrixX3d zero = p.mesh.vertices;
  zero.row(face[2]) = zero.row(face[0]);
  for (const Eigen::MatrixX3d* x : { &nearly, &zero })
  {
    Eigen::MatrixX3d gradient;
    Eigen::VectorXd terms;
    const double total = energy.evaluate(*x, &gradient, &terms);
    EXPECT_TRUE(std::isfinite(total));
    EXPECT_TRUE(terms.allFinite());
    EXPECT_TRUE(gradient.allFinite());
    EXPECT_TRUE(energy.minimizingDirections().allFinite());
  }
}

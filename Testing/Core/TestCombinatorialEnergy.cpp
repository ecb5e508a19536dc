#include "developability/energy/CombinatorialEnergy.h"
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
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

using namespace developability;
using developability::testing::finiteDifferenceGradient;
using Prepared = developability::testing::PreparedMesh;
using developability::testing::relativeError;

namespace
{

// --- Brute force, from the definitions (eq. 1, 2, 5), independent of the energy classes --------

/// Unit normal of face f from its own cross product; (0,0,0) for an exactly zero-area face (the
/// convention the energies document).
Eigen::Vector3d naiveNormal(const TriangleMesh& mesh, Index f)
{
  const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0)).transpose();
  const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1)).transpose();
  const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2)).transpose();
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

/// Normals of the star of v in the halfedge mesh's own cyclic order.
std::vector<Eigen::Vector3d> naiveStarNormals(const Prepared& p, Index v)
{
  std::vector<Eigen::Vector3d> normals;
  for (const Index f : p.connectivity.vertexStarFaces(v))
  {
    normals.push_back(naiveNormal(p.mesh, f));
  }
  return normals;
}

/// Every bipartition of a cyclic star of k faces into two contiguous arcs of ≥ 1 face, each
/// listed once, as the pair of position lists (F_1 holds position 0).
std::vector<std::pair<std::vector<int>, std::vector<int>>> contiguousBipartitions(int k)
{
  std::map<std::uint64_t, std::pair<std::vector<int>, std::vector<int>>> byMask;
  for (int start = 0; start < k; ++start)
  {
    for (int length = 1; length < k; ++length)
    {
      std::uint64_t mask = 0;
      for (int j = 0; j < length; ++j)
      {
        mask |= std::uint64_t(1) << ((start + j) % k);
      }
      if (!(mask & 1u))
      {
        continue; // the complementary arc holds position 0: the same partition
      }
      std::vector<int> first, second;
      for (int t = 0; t < k; ++t)
      {
        ((mask >> t) & 1u ? first : second).push_back(t);
      }
      byMask[mask] = { first, second };
    }
  }
  std::vector<std::pair<std::vector<int>, std::vector<int>>> partitions;
  for (const auto& entry : byMask)
  {
    partitions.push_back(entry.second);
  }
  return partitions;
}

/// (1/n) Σ_σ |N_σ − N̄|² over an arc (one region's part of eq. 1, first line).
double deviationTerm(const std::vector<Eigen::Vector3d>& normals, const std::vector<int>& arc)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const int t : arc)
  {
    mean += normals[t];
  }
  mean /= static_cast<double>(arc.size());
  double sum = 0.0;
  for (const int t : arc)
  {
    sum += (normals[t] - mean).squaredNorm();
  }
  return sum / static_cast<double>(arc.size());
}

/// (1/n²) Σ_{σ1,σ2} |N_σ1 − N_σ2|² over ordered pairs of an arc (eq. 1, second line).
double pairwiseTerm(const std::vector<Eigen::Vector3d>& normals, const std::vector<int>& arc)
{
  double sum = 0.0;
  for (const int a : arc)
  {
    for (const int b : arc)
    {
      sum += (normals[a] - normals[b]).squaredNorm();
    }
  }
  return sum / static_cast<double>(arc.size() * arc.size());
}

/// max_{σ1,σ2} |N_σ1 − N_σ2|² over an arc (eq. 5).
double arcWidth(const std::vector<Eigen::Vector3d>& normals, const std::vector<int>& arc)
{
  double width = 0.0;
  for (const int a : arc)
  {
    for (const int b : arc)
    {
      width = std::max(width, (normals[a] - normals[b]).squaredNorm());
    }
  }
  return width;
}

bool hasTerm(const Prepared& p, Index v)
{
  return !p.stars.isBoundary(v) && p.stars.faceDegree(v) >= 4;
}

/// π(P) for every bipartition of the star of v (eq. 1, first line).
std::vector<double> allPi(const Prepared& p, Index v)
{
  const std::vector<Eigen::Vector3d> normals = naiveStarNormals(p, v);
  std::vector<double> values;
  for (const auto& partition : contiguousBipartitions(static_cast<int>(normals.size())))
  {
    values.push_back(
      deviationTerm(normals, partition.first) + deviationTerm(normals, partition.second));
  }
  return values;
}

/// E_i^P = min_P π(P) (eq. 2) at every vertex; 0 where a vertex has no term.
Eigen::VectorXd naiveCombinatorial(const Prepared& p)
{
  Eigen::VectorXd terms = Eigen::VectorXd::Zero(p.mesh.numberOfVertices());
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    if (hasTerm(p, v))
    {
      const std::vector<double> values = allPi(p, v);
      terms[v] = *std::min_element(values.begin(), values.end());
    }
  }
  return terms;
}

/// min_P π^max(P) (eq. 5) at every vertex; 0 where a vertex has no term.
Eigen::VectorXd naiveCombinatorialMax(const Prepared& p)
{
  Eigen::VectorXd terms = Eigen::VectorXd::Zero(p.mesh.numberOfVertices());
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    if (!hasTerm(p, v))
    {
      continue;
    }
    const std::vector<Eigen::Vector3d> normals = naiveStarNormals(p, v);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& partition : contiguousBipartitions(static_cast<int>(normals.size())))
    {
      best = std::min(
        best, std::max(arcWidth(normals, partition.first), arcWidth(normals, partition.second)));
    }
    terms[v] = best;
  }
  return terms;
}

// --- Margins: points where the (min / max) energies are differentiable -------------------------

/// True when at every vertex the minimizing partition of π beats every other by more than δ.
bool combinatorialMinimumIsIsolated(const Prepared& p, double delta)
{
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    if (!hasTerm(p, v))
    {
      continue;
    }
    std::vector<double> values = allPi(p, v);
    std::sort(values.begin(), values.end());
    if (values[1] - values[0] <= delta)
    {
      return false;
    }
  }
  return true;
}

/// True when at every vertex a single pair (σ1, σ2) is active in min_P π^max: it is the only pair
/// with |N_σ1 − N_σ2|² ≥ E_i − δ in any arc of any partition with π^max ≤ E_i + δ. Then, under
/// perturbations changing every squared distance by less than δ/2, E_i = |N_σ1 − N_σ2|² locally.
bool combinatorialMaxActivePairIsIsolated(const Prepared& p, double delta)
{
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    if (!hasTerm(p, v))
    {
      continue;
    }
    const std::vector<Eigen::Vector3d> normals = naiveStarNormals(p, v);
    const auto partitions = contiguousBipartitions(static_cast<int>(normals.size()));
    double energy = std::numeric_limits<double>::infinity();
    for (const auto& partition : partitions)
    {
      energy = std::min(
        energy, std::max(arcWidth(normals, partition.first), arcWidth(normals, partition.second)));
    }
    std::set<std::pair<int, int>> activePairs;
    for (const auto& partition : partitions)
    {
      if (std::max(arcWidth(normals, partition.first), arcWidth(normals, partition.second)) >
        energy + delta)
      {
        continue;
      }
      for (const std::vector<int>* arc : { &partition.first, &partition.second })
      {
        for (const int a : *arc)
        {
          for (const int b : *arc)
          {
            if (a < b && (normals[a] - normals[b]).squaredNorm() >= energy - delta)
            {
              activePairs.insert({ a, b });
            }
          }
        }
      }
    }
    if (activePairs.size() != 1)
    {
      return false;
    }
  }
  return true;
}

/// The first mesh of makeMesh(seed), seed = 1, 2, ..., that satisfies @p isolated (at most 40).
bool findDifferentiableMesh(const std::function<TriangleMesh(std::uint32_t)>& makeMesh,
  const std::function<bool(const Prepared&)>& isolated, TriangleMesh& mesh)
{
  for (std::uint32_t seed = 1; seed <= 40; ++seed)
  {
    const Prepared candidate(makeMesh(seed));
    if (isolated(candidate))
    {
      mesh = candidate.mesh;
      return true;
    }
  }
  return false;
}

/// The random meshes of the gradient tests, by seed.
std::vector<std::function<TriangleMesh(std::uint32_t)>> randomMeshFamilies()
{
  return {
    [](std::uint32_t seed) { return perturbVertices(makeIcosphere(1), 0.06, seed); },
    [](std::uint32_t seed) { return perturbVertices(makeTorus(10, 7), 0.04, seed); },
    [](std::uint32_t seed) { return makeNoisyDevelopableSheet(6, 5, 1.5, 0.25, seed); },
  };
}

template <class Energy>
void expectGradientMatchesFiniteDifferences(const TriangleMesh& mesh)
{
  const Prepared p(mesh);
  Energy energy(p.mesh.faces, p.stars);
  Eigen::MatrixX3d gradient;
  energy.evaluate(p.mesh.vertices, &gradient, nullptr);
  const Eigen::MatrixX3d fd = finiteDifferenceGradient([&](const Eigen::MatrixX3d& x)
    { return energy.evaluate(x, nullptr, nullptr); },
    p.mesh.vertices, 1e-6);
  EXPECT_GT(fd.norm(), 0.0);
  EXPECT_LT(relativeError(gradient, fd), 1e-6);
}

template <class Energy>
void expectSubgradientDescends(const TriangleMesh& mesh)
{
  const Prepared p(mesh);
  Energy energy(p.mesh.faces, p.stars);
  Eigen::MatrixX3d gradient;
  const double e0 = energy.evaluate(p.mesh.vertices, &gradient, nullptr);
  ASSERT_GT(gradient.norm(), 0.0);
  // A step moving no vertex by more than 1e-7.
  const double t = 1e-7 / gradient.rowwise().norm().maxCoeff();
  const Eigen::MatrixX3d moved = p.mesh.vertices - t * gradient;
  EXPECT_LT(energy.evaluate(moved, nullptr, nullptr), e0);
}

template <class Energy>
void expectZeroOnDevelopableSurfaces()
{
  for (const TriangleMesh& mesh :
    { makeOpenCylinder(16, 6), makeOpenCone(14, 5), makeFoldedSheet(10, 1.3) })
  {
    const Prepared p(mesh);
    Energy energy(p.mesh.faces, p.stars);
    Eigen::VectorXd terms;
    const double total = energy.evaluate(p.mesh.vertices, nullptr, &terms);
    EXPECT_LE(std::abs(total), 1e-12);
    EXPECT_LE(terms.cwiseAbs().maxCoeff(), 1e-12);
  }
}

template <class Energy>
void expectPositiveOnSpheres()
{
  for (int subdivisions = 0; subdivisions <= 2; ++subdivisions)
  {
    const Prepared p(makeIcosphere(subdivisions));
    Energy energy(p.mesh.faces, p.stars);
    Eigen::VectorXd terms;
    energy.evaluate(p.mesh.vertices, nullptr, &terms);
    for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
    {
      ASSERT_TRUE(hasTerm(p, v));
      EXPECT_GT(terms[v], 0.0) << "vertex " << v << " of icosphere " << subdivisions;
    }
  }
}

template <class Energy>
void expectOmittedVerticesHaveNoTerm()
{
  for (const TriangleMesh& mesh : { makeCube(1), makeNoisyDevelopableSheet(6, 6, 1.0, 0.3, 9) })
  {
    const Prepared p(mesh);
    Energy energy(p.mesh.faces, p.stars);
    Eigen::VectorXd terms;
    energy.evaluate(p.mesh.vertices, nullptr, &terms);
    double sum = 0.0;
    for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
    {
      if (!hasTerm(p, v))
      {
        EXPECT_EQ(terms[v], 0.0);
      }
      sum += terms[v];
    }
    EXPECT_GT(sum, 0.0);
  }
}

template <class Energy>
void expectThreadCountIndependence()
{
#ifdef _OPENMP
  const Prepared p(perturbVertices(makeIcosphere(3), 0.01, 12));
  Energy energy(p.mesh.faces, p.stars);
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

/// A noisy sphere with one nearly degenerate face (a vertex pushed to 1e-10 of its opposite edge)
/// and one exactly zero-area pair of faces (an edge collapsed onto one point).
std::vector<TriangleMesh> degenerateMeshes()
{
  std::vector<TriangleMesh> meshes;
  TriangleMesh nearly = perturbVertices(makeIcosphere(2), 0.01, 21);
  {
    const Eigen::Vector3i f = nearly.faces.row(7).transpose();
    const Eigen::Vector3d a = nearly.vertices.row(f[1]).transpose();
    const Eigen::Vector3d b = nearly.vertices.row(f[2]).transpose();
    const Eigen::Vector3d towards = nearly.vertices.row(f[0]).transpose() - 0.5 * (a + b);
    nearly.vertices.row(f[0]) = (0.5 * (a + b) + 1e-10 * towards.normalized()).transpose();
  }
  meshes.push_back(nearly);
  TriangleMesh collapsed = perturbVertices(makeIcosphere(2), 0.01, 22);
  collapsed.vertices.row(collapsed.faces(11, 0)) = collapsed.vertices.row(collapsed.faces(11, 1));
  meshes.push_back(collapsed);
  return meshes;
}

template <class Energy>
void expectFiniteOnDegenerateStars(const std::function<Eigen::VectorXd(const Prepared&)>& naive)
{
  for (const TriangleMesh& mesh : degenerateMeshes())
  {
    const Prepared p(mesh);
    Energy energy(p.mesh.faces, p.stars);
    Eigen::MatrixX3d gradient;
    Eigen::VectorXd terms;
    const double total = energy.evaluate(p.mesh.vertices, &gradient, &terms);
    EXPECT_TRUE(std::isfinite(total));
    EXPECT_TRUE(terms.allFinite());
    EXPECT_TRUE(gradient.allFinite());
    const Eigen::VectorXd reference = naive(p);
    EXPECT_LE((terms - reference).cwiseAbs().maxCoeff(), 1e-9 * reference.cwiseAbs().maxCoeff());
  }
  // The collapsed mesh really has zero-area faces (normal 0 in FaceGeometry).
  const FaceGeometry g =
    computeFaceGeometry(degenerateMeshes()[1].vertices, degenerateMeshes()[1].faces);
  EXPECT_EQ((g.areas.array() == 0.0).count(), 2);
}

template <class Energy>
void expectStaleGradientSlotsAreOverwritten()
{
  const Prepared p(perturbVertices(makeIcosphere(2), 0.05, 31));
  const TriangleMesh other = perturbVertices(makeIcosphere(2), 0.05, 32);
  Energy reused(p.mesh.faces, p.stars);
  Energy fresh(p.mesh.faces, p.stars);
  Eigen::MatrixX3d g1, g2;
  reused.evaluate(other.vertices, &g1, nullptr);
  reused.evaluate(p.mesh.vertices, &g1, nullptr);
  fresh.evaluate(p.mesh.vertices, &g2, nullptr);
  EXPECT_EQ(g1, g2);
}

} // namespace

// --- The definitions --------------------------------------------------------------------------

TEST(CombinatorialEnergy, BipartitionsAreTheContiguousArcPairs)
{
  for (int k = 2; k <= 12; ++k)
  {
    const auto partitions = contiguousBipartitions(k);
    EXPECT_EQ(static_cast<int>(partitions.size()), k * (k - 1) / 2);
    for (const auto& partition : partitions)
    {
      EXPECT_GE(partition.first.size(), 1u);
      EXPECT_GE(partition.second.size(), 1u);
      EXPECT_EQ(static_cast<int>(partition.first.size() + partition.second.size()), k);
    }
  }
}

TEST(CombinatorialEnergy, SecondLineOfEquationOneIsTwiceTheFirst)
{
  const Prepared p(perturbVertices(makeIcosphere(1), 0.08, 41));
  int checked = 0;
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    const std::vector<Eigen::Vector3d> normals = naiveStarNormals(p, v);
    for (const auto& partition : contiguousBipartitions(static_cast<int>(normals.size())))
    {
      for (const std::vector<int>* arc : { &partition.first, &partition.second })
      {
        const double first = deviationTerm(normals, *arc);
        EXPECT_NEAR(pairwiseTerm(normals, *arc), 2.0 * first, 1e-14);
        checked += first > 1e-6 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(CombinatorialEnergy, MatchesBruteForcePerVertex)
{
  for (const TriangleMesh& mesh :
    { perturbVertices(makeIcosphere(2), 0.03, 3), perturbVertices(makeTorus(12, 8), 0.05, 4),
      makeNoisyDevelopableSheet(8, 7, 1.5, 0.3, 5), perturbVertices(makeCube(3), 0.1, 6) })
  {
    const Prepared p(mesh);
    CombinatorialEnergy energy(p.mesh.faces, p.stars);
    Eigen::VectorXd terms;
    const double total = energy.evaluate(p.mesh.vertices, nullptr, &terms);
    const Eigen::VectorXd reference = naiveCombinatorial(p);
    ASSERT_GT(reference.minCoeff() + reference.maxCoeff(), 0.0);
    for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
    {
      EXPECT_LE(std::abs(terms[v] - reference[v]), 1e-9 * std::abs(reference[v])) << "vertex " << v;
    }
    EXPECT_NEAR(total, reference.sum(), 1e-9 * reference.sum());
  }
}

TEST(CombinatorialMaxEnergy, MatchesBruteForcePerVertex)
{
  for (const TriangleMesh& mesh :
    { perturbVertices(makeIcosphere(2), 0.03, 3), perturbVertices(makeTorus(12, 8), 0.05, 4),
      makeNoisyDevelopableSheet(8, 7, 1.5, 0.3, 5), perturbVertices(makeCube(3), 0.1, 6) })
  {
    const Prepared p(mesh);
    CombinatorialMaxEnergy energy(p.mesh.faces, p.stars);
    Eigen::VectorXd terms;
    const double total = energy.evaluate(p.mesh.vertices, nullptr, &terms);
    const Eigen::VectorXd reference = naiveCombinatorialMax(p);
    ASSERT_GT(reference.maxCoeff(), 0.0);
    for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
    {
      EXPECT_LE(std::abs(terms[v] - reference[v]), 1e-9 * std::abs(reference[v])) << "vertex " << v;
    }
    EXPECT_NEAR(total, reference.sum(), 1e-9 * reference.sum());
  }
}

TEST(CombinatorialEnergy, MatchesBruteForceOnAHighValenceStar)
{
  // A wheel: one interior vertex of 40 faces (arcs cross the start of the star order).
  const int k = 40;
  TriangleMesh wheel;
  wheel.vertices.resize(k + 1, 3);
  wheel.faces.resize(k, 3);
  wheel.vertices.row(0) = Eigen::RowVector3d(0.0, 0.0, 0.3);
  for (int i = 0; i < k; ++i)
  {
    const double phi = 2.0 * M_PI * i / k;
    wheel.vertices.row(i + 1) = Eigen::RowVector3d(std::cos(phi), std::sin(phi), 0.0);
    wheel.faces.row(i) = Eigen::RowVector3i(0, i + 1, (i + 1) % k + 1);
  }
  const Prepared p(perturbVertices(wheel, 0.05, 8));
  ASSERT_TRUE(hasTerm(p, 0));
  Eigen::VectorXd terms, maxTerms;
  CombinatorialEnergy(p.mesh.faces, p.stars).evaluate(p.mesh.vertices, nullptr, &terms);
  CombinatorialMaxEnergy(p.mesh.faces, p.stars).evaluate(p.mesh.vertices, nullptr, &maxTerms);
  const Eigen::VectorXd reference = naiveCombinatorial(p);
  const Eigen::VectorXd maxReference = naiveCombinatorialMax(p);
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    EXPECT_LE(std::abs(terms[v] - reference[v]), 1e-9 * std::abs(reference[v]));
    EXPECT_LE(std::abs(maxTerms[v] - maxReference[v]), 1e-9 * std::abs(maxReference[v]));
  }
}

TEST(CombinatorialEnergy, ZeroOnDevelopableSurfaces)
{
  expectZeroOnDevelopableSurfaces<CombinatorialEnergy>();
}

TEST(CombinatorialMaxEnergy, ZeroOnDevelopableSurfaces)
{
  expectZeroOnDevelopableSurfaces<CombinatorialMaxEnergy>();
}

TEST(CombinatorialEnergy, PositiveOnSpheres)
{
  expectPositiveOnSpheres<CombinatorialEnergy>();
}

TEST(CombinatorialMaxEnergy, PositiveOnSpheres)
{
  expectPositiveOnSpheres<CombinatorialMaxEnergy>();
}

TEST(CombinatorialEnergy, OmitsValenceThreeAndBoundaryVertices)
{
  expectOmittedVerticesHaveNoTerm<CombinatorialEnergy>();
}

TEST(CombinatorialMaxEnergy, OmitsValenceThreeAndBoundaryVertices)
{
  expectOmittedVerticesHaveNoTerm<CombinatorialMaxEnergy>();
}

TEST(CombinatorialEnergy, ScaleInvariant)
{
  const Prepared p(perturbVertices(makeIcosphere(1), 0.05, 8));
  CombinatorialEnergy energy(p.mesh.faces, p.stars);
  CombinatorialMaxEnergy maxEnergy(p.mesh.faces, p.stars);
  const double e1 = energy.evaluate(p.mesh.vertices, nullptr, nullptr);
  EXPECT_NEAR(e1, energy.evaluate(37.5 * p.mesh.vertices, nullptr, nullptr), 1e-12 * e1);
  const double m1 = maxEnergy.evaluate(p.mesh.vertices, nullptr, nullptr);
  EXPECT_NEAR(m1, maxEnergy.evaluate(37.5 * p.mesh.vertices, nullptr, nullptr), 1e-12 * m1);
}

// --- Gradients --------------------------------------------------------------------------------

TEST(CombinatorialEnergy, GradientMatchesFiniteDifferencesAwayFromTies)
{
  for (const auto& family : randomMeshFamilies())
  {
    TriangleMesh mesh;
    ASSERT_TRUE(findDifferentiableMesh(
      family, [](const Prepared& p) { return combinatorialMinimumIsIsolated(p, 1e-4); }, mesh));
    expectGradientMatchesFiniteDifferences<CombinatorialEnergy>(mesh);
  }
}

TEST(CombinatorialMaxEnergy, GradientMatchesFiniteDifferencesAwayFromTies)
{
  for (const auto& family : randomMeshFamilies())
  {
    TriangleMesh mesh;
    ASSERT_TRUE(findDifferentiableMesh(
      family, [](const Prepared& p) { return combinatorialMaxActivePairIsIsolated(p, 1e-4); },
      mesh));
    expectGradientMatchesFiniteDifferences<CombinatorialMaxEnergy>(mesh);
  }
}

TEST(CombinatorialEnergy, NegativeSubgradientDescends)
{
  for (std::uint32_t seed = 51; seed <= 55; ++seed)
  {
    for (const auto& family : randomMeshFamilies())
    {
      expectSubgradientDescends<CombinatorialEnergy>(family(seed));
    }
  }
}

TEST(CombinatorialMaxEnergy, NegativeSubgradientDescends)
{
  for (std::uint32_t seed = 51; seed <= 55; ++seed)
  {
    for (const auto& family : randomMeshFamilies())
    {
      expectSubgradientDescends<CombinatorialMaxEnergy>(family(seed));
    }
  }
}

TEST(CombinatorialEnergy, StaleGradientSlotsAreOverwritten)
{
  expectStaleGradientSlotsAreOverwritten<CombinatorialEnergy>();
}

TEST(CombinatorialMaxEnergy, StaleGradientSlotsAreOverwritten)
{
  expectStaleGradientSlotsAreOverwritten<CombinatorialMaxEnergy>();
}

// --- Robustness -------------------------------------------------------------------------------

TEST(CombinatorialEnergy, ResultsDoNotDependOnTheThreadCount)
{
  expectThreadCountIndependence<CombinatorialEnergy>();
}

TEST(CombinatorialMaxEnergy, ResultsDoNotDependOnTheThreadCount)
{
  expectThreadCountIndependence<CombinatorialMaxEnergy>();
}

TEST(CombinatorialEnergy, FiniteWithDegenerateTriangles)
{
  expectFiniteOnDegenerateStars<CombinatorialEnergy>(naiveCombinatorial);
}

TEST(CombinatorialMaxEnergy, FiniteWithDegenerateTriangles)
{
  expectFiniteOnDegenerateStars<CombinatorialMaxEnergy>(naiveCombinatorialMax);
}



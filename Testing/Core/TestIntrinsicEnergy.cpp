#include "developability/mesh/HalfedgeMesh.h"
#include "developability/energy/IntrinsicEnergy.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/mesh/ProceduralMeshes.h"

#include "TestUtilities.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <vector>

using namespace developability;
using developability::testing::finiteDifferenceGradient;
using Prepared = developability::testing::PreparedMesh;
using developability::testing::relativeError;

namespace
{

std::unique_ptr<DevelopabilityEnergy> makeIntrinsicEnergy(EnergyType type, const Prepared& p)
{
  if (type == EnergyType::IntrinsicCovariance)
  {
    return std::make_unique<IntrinsicCovarianceEnergy>(p.mesh.faces, p.stars);
  }
  return std::make_unique<IntrinsicMaxWidthEnergy>(p.mesh.faces, p.stars);
}

const EnergyType intrinsicTypes[] = { EnergyType::IntrinsicCovariance,
  EnergyType::IntrinsicMaxWidth };

/// The log-mapped normals of vertex v recomputed naively from the definition (App. B.5): faces
/// found by scanning the face list, normals and areas from cross products, N_i the normalized sum
/// of area vectors, Ñ = φ v in 3D then expressed in a Gram–Schmidt basis of the tangent plane.
/// Also returns the corner angles θ_v^f (acos of the normalized edge dot product).
void referenceLogMap(
  const Prepared& p, Index v, std::vector<Eigen::Vector2d>& points, std::vector<double>& angles)
{
  points.clear();
  angles.clear();
  std::vector<Eigen::Vector3d> normals;
  Eigen::Vector3d areaVectorSum = Eigen::Vector3d::Zero();
  for (Index f = 0; f < p.mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (p.mesh.faces(f, c) != v)
      {
        continue;
      }
      const Eigen::Vector3d fi = p.mesh.vertices.row(p.mesh.faces(f, c)).transpose();
      const Eigen::Vector3d fj = p.mesh.vertices.row(p.mesh.faces(f, (c + 1) % 3)).transpose();
      const Eigen::Vector3d fk = p.mesh.vertices.row(p.mesh.faces(f, (c + 2) % 3)).transpose();
      const Eigen::Vector3d cross = (fj - fi).cross(fk - fi);
      areaVectorSum += 0.5 * cross;
      normals.push_back(cross.normalized());
      angles.push_back(std::acos((fj - fi).normalized().dot((fk - fi).normalized())));
    }
  }
  const Eigen::Vector3d Ni = areaVectorSum.normalized();
  const Eigen::Vector3d seed = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Vector3d t1 = (seed - seed.dot(Ni) * Ni).normalized();
  const Eigen::Vector3d t2 = Ni.cross(t1);
  for (const Eigen::Vector3d& N : normals)
  {
    const double phi = std::atan2(Ni.cross(N).norm(), Ni.dot(N));
    const Eigen::Vector3d tangential = N - N.dot(Ni) * Ni;
    const Eigen::Vector3d logN = tangential.norm() > 0.0
      ? Eigen::Vector3d(phi * tangential.normalized())
      : Eigen::Vector3d::Zero();
    points.emplace_back(t1.dot(logN), t2.dot(logN));
  }
}

double referenceIntrinsicCovariance(
  const std::vector<Eigen::Vector2d>& points, const std::vector<double>& angles)
{
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  for (size_t f = 0; f < points.size(); ++f)
  {
    A += angles[f] * points[f] * points[f].transpose();
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(A).eigenvalues()[0];
}

/// Width of the points in unit direction u.
double widthAlong(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& u)
{
  double largest = -std::numeric_limits<double>::infinity();
  double smallest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& x : points)
  {
    largest = std::max(largest, x.dot(u));
    smallest = std::min(smallest, x.dot(u));
  }
  return largest - smallest;
}

/// Minimum width of the convex hull, naively: over hull edges (pairs with every point on one side
/// of their line), the largest distance of a point from the edge line.
double referenceHullMinimumWidth(const std::vector<Eigen::Vector2d>& points)
{
  double best = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < points.size(); ++a)
  {
    for (size_t b = 0; b < points.size(); ++b)
    {
      const Eigen::Vector2d w = points[b] - points[a];
      if (a == b || w.norm() < 1e-12)
      {
        continue;
      }
      const Eigen::Vector2d normal = Eigen::Vector2d(-w[1], w[0]).normalized();
      double farthest = 0.0;
      bool hullEdge = true;
      for (const Eigen::Vector2d& x : points)
      {
        const double distance = (x - points[a]).dot(normal);
        hullEdge = hullEdge && distance >= -1e-14;
        farthest = std::max(farthest, distance);
      }
      if (hullEdge)
      {
        best = std::min(best, farthest);
      }
    }
  }
  return std::isfinite(best) ? best : 0.0;
}

/// Minimum over a dense sweep u(α) = (cos α, sin α), α ∈ [0, π), of the width.
double sweptMinimumWidth(const std::vector<Eigen::Vector2d>& points, int samples)
{
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s < samples; ++s)
  {
    const double alpha = M_PI * s / samples;
    best = std::min(best, widthAlong(points, Eigen::Vector2d(std::cos(alpha), std::sin(alpha))));
  }
  return best;
}

/// Smallest margins over the term vertices of p: between the smallest and second smallest pair
/// width, and between the extreme point opposite the minimizing edge and the runner-up.
void maxWidthMargins(const Prepared& p, double& pairMargin, double& extremeMargin)
{
  pairMargin = extremeMargin = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector2d> points;
  std::vector<double> angles;
  for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
  {
    if (!hasEnergyTerm(p.stars, v))
    {
      continue;
    }
    referenceLogMap(p, v, points, angles);
    std::vector<std::pair<double, Eigen::Vector2d>> widths;
    size_t start = 0;
    for (size_t a = 0; a < points.size(); ++a)
    {
      for (size_t b = a + 1; b < points.size(); ++b)
      {
        const Eigen::Vector2d w = points[b] - points[a];
        const Eigen::Vector2d u = Eigen::Vector2d(-w[1], w[0]).normalized();
        widths.emplace_back(widthAlong(points, u), u);
        if (widths.back().first <= widths[start].first)
        {
          start = widths.size() - 1;
        }
      }
    }
    std::vector<double> sortedWidths;
    for (const auto& entry : widths)
    {
      sortedWidths.push_back(entry.first);
    }
    std::sort(sortedWidths.begin(), sortedWidths.end());
    pairMargin = std::min(pairMargin, sortedWidths[1] - sortedWidths[0]);
    // Projections on the minimizing direction: two points share the edge's value; the extreme on
    // the other side must be unique.
    const Eigen::Vector2d u = widths[start].second;
    std::vector<double> projections;
    for (const Eigen::Vector2d& x : points)
    {
      projections.push_back(x.dot(u));
    }
    std::sort(projections.begin(), projections.end());
    const size_t k = projections.size();
    const bool edgeAtMinimum =
      projections[1] - projections[0] < projections[k - 1] - projections[k - 2];
    extremeMargin = std::min(extremeMargin,
      edgeAtMinimum ? projections[k - 1] - projections[k - 2] : projections[1] - projections[0]);
  }
}

void expectGradientMatches(EnergyType type, const Prepared& p, double tolerance, double h = 1e-6)
{
  const auto energy = makeIntrinsicEnergy(type, p);
  Eigen::MatrixX3d gradient;
  energy->evaluate(p.mesh.vertices, &gradient, nullptr);
  const Eigen::MatrixX3d fd = finiteDifferenceGradient([&](const Eigen::MatrixX3d& x)
    { return energy->evaluate(x, nullptr, nullptr); },
    p.mesh.vertices, h);
  EXPECT_LT(relativeError(gradient, fd), tolerance) << energyTypeName(type);
}

/// A random mesh from @p make (called with increasing seeds) whose max-width configuration has
/// unique minimizing pairs and extreme points with a margin at every term vertex.
template <class MakeMesh>
Prepared drawWithMargins(MakeMesh make, double margin)
{
  for (std::uint32_t seed = 1; seed < 400; ++seed)
  {
    Prepared p(make(seed));
    double pairMargin = 0.0, extremeMargin = 0.0;
    maxWidthMargins(p, pairMargin, extremeMargin);
    if (pairMargin > margin && extremeMargin > margin)
    {
      return p;
    }
  }
  ADD_FAILURE() << "no mesh with the requested margins";
  return Prepared(make(0));
}

} // namespace

TEST(SmallestWeightedScatterEigenpair, MatchesDenseSolverAndStaysAccurateNearCollinear)
{
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial)
  {
    Eigen::Matrix2Xd points(2, 6);
    Eigen::VectorXd weights(6);
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    for (int j = 0; j < 6; ++j)
    {
      points.col(j) = Eigen::Vector2d(uniform(generator), uniform(generator));
      weights[j] = 1.0 + uniform(generator);
      A += weights[j] * points.col(j) * points.col(j).transpose();
    }
    double lambda = 0.0;
    Eigen::Vector2d u;
    smallestWeightedScatterEigenpair(points, weights, lambda, u);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(A);
    EXPECT_NEAR(lambda, solver.eigenvalues()[0], 1e-14 * solver.eigenvalues()[1]);
    EXPECT_NEAR(u.norm(), 1.0, 1e-15);
    EXPECT_LT((A * u - lambda * u).norm(), 1e-14 * solver.eigenvalues()[1]);
  }
  // Exactly collinear points (exact cross products) give exactly 0; nearly collinear points
  // (offsets ε off the line) keep the relative accuracy of λ ~ ε², checked in long double.
  Eigen::Matrix2Xd line(2, 4);
  line << 0.5, -1.0, 2.0, 0.25, 1.0, -2.0, 4.0, 0.5;
  double lambda = 1.0;
  Eigen::Vector2d u;
  smallestWeightedScatterEigenpair(line, Eigen::Vector4d(1.0, 0.5, 0.7, 1.1), lambda, u);
  EXPECT_EQ(lambda, 0.0);
  EXPECT_NEAR(std::abs(u.dot(Eigen::Vector2d(2.0, -1.0).normalized())), 1.0, 1e-15);
  const double epsilon = 1e-7;
  Eigen::Matrix2Xd nearLine = line;
  nearLine.row(1) += Eigen::RowVector4d(epsilon, -2.0 * epsilon, 0.5 * epsilon, -epsilon);
  const Eigen::Vector4d weights(1.0, 0.5, 0.7, 1.1);
  smallestWeightedScatterEigenpair(nearLine, weights, lambda, u);
  Eigen::Matrix<long double, 2, 2> A = Eigen::Matrix<long double, 2, 2>::Zero();
  for (int j = 0; j < 4; ++j)
  {
    const Eigen::Matrix<long double, 2, 1> x = nearLine.col(j).cast<long double>();
    A += static_cast<long double>(weights[j]) * x * x.transpose();
  }
  const long double det = A(0, 0) * A(1, 1) - A(0, 1) * A(0, 1);
  const long double reference = det / (A.trace() - det / A.trace()); // λ_min = det / λ_max
  EXPECT_GT(lambda, 0.0);
  EXPECT_NEAR(lambda, static_cast<double>(reference), 1e-5 * static_cast<double>(reference));
}

TEST(ComputeMinimumWidth, SimpleShapes)
{
  // Rectangle 2 × 0.5: width 0.5, perpendicular to the long side.
  Eigen::Matrix2Xd rectangle(2, 4);
  rectangle << 0.0, 2.0, 2.0, 0.0, 0.0, 0.0, 0.5, 0.5;
  MinimumWidth2D w = computeMinimumWidth(rectangle);
  EXPECT_NEAR(w.squaredWidth, 0.25, 1e-15);
  EXPECT_NEAR(std::abs(w.direction[1]), 1.0, 1e-15);
  // Triangle: the smallest altitude. Right triangle with legs 3, 4: altitude onto the hypotenuse
  // 12/5.
  Eigen::Matrix2Xd triangle(2, 3);
  triangle << 0.0, 3.0, 0.0, 0.0, 0.0, 4.0;
  w = computeMinimumWidth(triangle);
  EXPECT_NEAR(w.squaredWidth, 2.4 * 2.4, 1e-14);
  // Points on a line through 0 (a hinge) and coincident points (a flat vertex).
  Eigen::Matrix2Xd line(2, 5);
  line << 0.5, -1.0, 0.5, 2.0, -1.0, 1.0, -2.0, 1.0, 4.0, -2.0;
  EXPECT_EQ(computeMinimumWidth(line).squaredWidth, 0.0);
  const Eigen::Matrix2Xd same = Eigen::Matrix2Xd::Constant(2, 5, 0.3);
  w = computeMinimumWidth(same);
  EXPECT_EQ(w.squaredWidth, 0.0);
  EXPECT_EQ(w.edgeStart, -1);
  EXPECT_EQ(computeMinimumWidth(Eigen::Matrix2Xd(2, 0)).squaredWidth, 0.0);
}

TEST(IntrinsicEnergy, TypesAndInterface)
{
  const Prepared p(makeIcosphere(1));
  EXPECT_EQ(
    IntrinsicCovarianceEnergy(p.mesh.faces, p.stars).type(), EnergyType::IntrinsicCovariance);
  EXPECT_EQ(IntrinsicMaxWidthEnergy(p.mesh.faces, p.stars).type(), EnergyType::IntrinsicMaxWidth);
  for (EnergyType type : intrinsicTypes)
  {
    const auto energy = makeIntrinsicEnergy(type, p);
    EXPECT_ANY_THROW(energy->evaluate(Eigen::MatrixX3d::Zero(3, 3), nullptr, nullptr));
  }
}

TEST(IntrinsicCovarianceEnergy, MatchesTheDefinitionPerVertex)
{
  for (const TriangleMesh& mesh : { perturbVertices(makeIcosphere(2), 0.03, 3),
         perturbVertices(makeTorus(12, 8), 0.05, 4), makeNoisyDevelopableSheet(8, 6, 1.2, 0.3, 2) })
  {
    const Prepared p(mesh);
    IntrinsicCovarianceEnergy energy(p.mesh.faces, p.stars);
    Eigen::VectorXd terms;
    const double total = energy.evaluate(p.mesh.vertices, nullptr, &terms);
    std::vector<Eigen::Vector2d> points;
    std::vector<double> angles;
    double referenceTotal = 0.0;
    for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
    {
      if (p.stars.isBoundary(v) || p.stars.faceDegree(v) < 4)
      {
        EXPECT_EQ(terms[v], 0.0);
        continue;
      }
      referenceLogMap(p, v, points, angles);
      const double reference = referenceIntrinsicCovariance(points, angles);
      EXPECT_GT(reference, 0.0);
      EXPECT_LE(std::abs(terms[v] - reference), 1e-9 * reference) << "vertex " << v;
      referenceTotal += reference;
    }
    EXPECT_NEAR(total, referenceTotal, 1e-9 * referenceTotal);
  }
}

TEST(IntrinsicMaxWidthEnergy, MatchesTheDefinitionPerVertex)
{
  for (const TriangleMesh& mesh : { perturbVertices(makeIcosphere(2), 0.03, 3),
         perturbVertices(makeTorus(12, 8), 0.05, 4), makeNoisyDevelopableSheet(8, 6, 1.2, 0.3, 2) })
  {
    const Prepared p(mesh);
    IntrinsicMaxWidthEnergy energy(p.mesh.faces, p.stars);
    Eigen::VectorXd terms;
    const double total = energy.evaluate(p.mesh.vertices, nullptr, &terms);
    std::vector<Eigen::Vector2d> points;
    std::vector<double> angles;
    double referenceTotal = 0.0;
    for (Index v = 0; v < p.mesh.numberOfVertices(); ++v)
    {
      if (p.stars.isBoundary(v) || p.stars.faceDegree(v) < 4)
      {
        EXPECT_EQ(terms[v], 0.0);
        continue;
      }
      referenceLogMap(p, v, points, angles);
      // Exact reference over hull edges.
      const double width = referenceHullMinimumWidth(points);
      EXPECT_GT(width, 0.0);
      EXPECT_LE(std::abs(terms[v] - width * width), 1e-9 * width * width) << "vertex " << v;
      referenceTotal += width * width;
      // Dense sweep of directions: never below the minimum, and within the sampling error.
      const double swept = sweptMinimumWidth(points, 100000);
      EXPECT_GE(swept, std::sqrt(terms[v]) * (1.0 - 1e-12));
      EXPECT_LE(swept - std::sqrt(terms[v]), 1e-3 * swept);
      // The value equals the width along the reported direction (on the reference points).
      Eigen::Matrix2Xd packed(2, static_cast<Eigen::Index>(points.size()));
      for (size_t j = 0; j < points.size(); ++j)
      {
        packed.col(static_cast<Eigen::Index>(j)) = points[j];
      }
      const MinimumWidth2D reported = computeMinimumWidth(packed);
      EXPECT_NEAR(reported.direction.norm(), 1.0, 1e-15);
      const double along = widthAlong(points, reported.direction);
      EXPECT_LE(std::abs(along * along - terms[v]), 1e-9 * terms[v]);
      EXPECT_LE(std::abs(reported.squaredWidth - terms[v]), 1e-9 * terms[v]);
    }
    EXPECT_NEAR(total, referenceTotal, 1e-9 * referenceTotal);
  }
}

TEST(IntrinsicEnergy, ZeroOnDevelopableSurfaces)
{
  for (const TriangleMesh& mesh : { makeOpenCylinder(16, 6), makeOpenCone(14, 5),
         makeFoldedSheet(10, 1.3), makeNoisyDevelopableSheet(12, 8, 2.0, 0.0, 1) })
  {
    const Prepared p(mesh);
    for (EnergyType type : intrinsicTypes)
    {
      const auto energy = makeIntrinsicEnergy(type, p);
      Eigen::VectorXd terms;
      Eigen::MatrixX3d gradient;
      const double total = energy->evaluate(p.mesh.vertices, &gradient, &terms);
      EXPECT_LE(std::abs(total), 1e-12) << energyTypeName(type);
      EXPECT_LE(terms.cwiseAbs().maxCoeff(), 1e-12) << energyTypeName(type);
      // Hinge and flat vertices are minima: the gradient vanishes there too.
      EXPECT_LE(gradient.cwiseAbs().maxCoeff(), 1e-10) << energyTypeName(type);
    }
  }
}

TEST(IntrinsicEnergy, PositiveOnSpheresAndOmitsValenceThreeAndBoundary)
{
  for (int subdivisions = 0; subdivisions <= 2; ++subdivisions)
  {
    const Prepared sphere(makeIcosphere(subdivisions));
    for (EnergyType type : intrinsicTypes)
    {
      const auto energy = makeIntrinsicEnergy(type, sphere);
      Eigen::VectorXd terms;
      energy->evaluate(sphere.mesh.vertices, nullptr, &terms);
      EXPECT_GT(terms.minCoeff(), 0.0) << energyTypeName(type) << " " << subdivisions;
    }
  }
  const Prepared cube(makeCube(1));
  const Prepared cap(makeNoisyDevelopableSheet(6, 6, 1.0, 0.3, 9));
  for (EnergyType type : intrinsicTypes)
  {
    Eigen::VectorXd terms;
    makeIntrinsicEnergy(type, cube)->evaluate(cube.mesh.vertices, nullptr, &terms);
    for (Index v = 0; v < cube.mesh.numberOfVertices(); ++v)
    {
      if (cube.stars.faceDegree(v) < 4)
      {
        EXPECT_EQ(terms[v], 0.0);
      }
    }
    makeIntrinsicEnergy(type, cap)->evaluate(cap.mesh.vertices, nullptr, &terms);
    for (Index v = 0; v < cap.mesh.numberOfVertices(); ++v)
    {
      if (cap.stars.isBoundary(v))
      {
        EXPECT_EQ(terms[v], 0.0);
      }
    }
    EXPECT_GT(terms.sum(), 0.0);
  }
}

TEST(IntrinsicEnergy, ScaleInvariant)
{
  const Prepared p(perturbVertices(makeIcosphere(1), 0.05, 8));
  for (EnergyType type : intrinsicTypes)
  {
    const auto energy = makeIntrinsicEnergy(type, p);
    const double e1 = energy->evaluate(p.mesh.vertices, nullptr, nullptr);
    const double e2 = energy->evaluate(37.5 * p.mesh.vertices, nullptr, nullptr);
    EXPECT_NEAR(e1, e2, 1e-12 * e1);
  }
}

TEST(IntrinsicCovarianceEnergy, GradientMatchesFiniteDifferences)
{
  for (unsigned seed : { 1u, 2u, 3u })
  {
    expectGradientMatches(EnergyType::IntrinsicCovariance,
      Prepared(perturbVertices(makeIcosphere(1), 0.06, seed)), 1e-6);
  }
  expectGradientMatches(
    EnergyType::IntrinsicCovariance, Prepared(perturbVertices(makeTorus(10, 7), 0.04, 4)), 1e-6);
  expectGradientMatches(
    EnergyType::IntrinsicCovariance, Prepared(makeNoisyDevelopableSheet(6, 5, 1.5, 0.25, 5)), 1e-6);
  expectGradientMatches(EnergyType::IntrinsicCovariance,
    Prepared(perturbVertices(makeOpenCylinder(8, 3), 0.05, 6)), 1e-6);
}

TEST(IntrinsicEnergy, GradientAccurateForNearlyFlatStars)
{
  // Normals within a few 1e-3 rad of the vertex normal (φ/sin φ and the tangent frame near φ = 0):
  // an irregular planar sheet (in-plane noise) with its heights flattened by 1e-2. (A regular grid
  // with tiny noise would not do for the max width: opposite edges of its stars are nearly
  // parallel, so the minimizing pair is nearly tied.)
  const auto nearlyFlat = [](std::uint32_t seed)
  {
    TriangleMesh mesh = makeNoisyDevelopableSheet(6, 5, 0.0, 0.25, seed);
    mesh.vertices.col(2) *= 1e-2;
    return mesh;
  };
  for (EnergyType type : intrinsicTypes)
  {
    const Prepared p = drawWithMargins(nearlyFlat, 1e-6);
    expectGradientMatches(type, p, 1e-6, 1e-8);
  }
}

TEST(IntrinsicMaxWidthEnergy, GradientMatchesFiniteDifferencesWithUniqueMaximizers)
{
  const double margin = 2e-4; // radians, far above the O(1e-5) changes of a finite-difference step
  expectGradientMatches(EnergyType::IntrinsicMaxWidth,
    drawWithMargins(
      [](std::uint32_t seed) { return perturbVertices(makeIcosphere(1), 0.06, seed); }, margin),
    1e-6);
  expectGradientMatches(EnergyType::IntrinsicMaxWidth,
    drawWithMargins([](std::uint32_t seed)
      { return perturbVertices(makeIcosphere(1), 0.06, seed + 100); },
      margin),
    1e-6);
  expectGradientMatches(EnergyType::IntrinsicMaxWidth,
    drawWithMargins(
      [](std::uint32_t seed) { return perturbVertices(makeTorus(10, 7), 0.04, seed); }, margin),
    1e-6);
  expectGradientMatches(EnergyType::IntrinsicMaxWidth,
    drawWithMargins(
      [](std::uint32_t seed) { return makeNoisyDevelopableSheet(6, 5, 1.5, 0.25, seed); }, margin),
    1e-6);
}

TEST(IntrinsicEnergy, NegativeGradientIsADescentDirection)
{
  std::vector<TriangleMesh> meshes;
  for (std::uint32_t seed = 1; seed <= 4; ++seed)
  {
    meshes.push_back(perturbVertices(makeIcosphere(1), 0.06, seed));
    meshes.push_back(perturbVertices(makeTorus(10, 7), 0.04, seed));
    meshes.push_back(makeNoisyDevelopableSheet(7, 6, 1.5, 0.25, seed));
  }
  for (const TriangleMesh& mesh : meshes)
  {
    const Prepared p(mesh);
    for (EnergyType type : intrinsicTypes)
    {
      const auto energy = makeIntrinsicEnergy(type, p);
      Eigen::MatrixX3d gradient;
      const double e0 = energy->evaluate(p.mesh.vertices, &gradient, nullptr);
      ASSERT_GT(gradient.norm(), 0.0);
      // Steps moving a vertex by at most 1e-5 and 1e-6.
      for (double displacement : { 1e-5, 1e-6 })
      {
        const double t = displacement / gradient.cwiseAbs().maxCoeff();
        const double e1 = energy->evaluate(p.mesh.vertices - t * gradient, nullptr, nullptr);
        EXPECT_LT(e1, e0) << energyTypeName(type);
        // First-order decrease: at least half of t |g|².
        EXPECT_LT(e1 - e0, -0.5 * t * gradient.squaredNorm()) << energyTypeName(type);
      }
    }
  }
}

TEST(IntrinsicEnergy, ResultsDoNotDependOnTheThreadCount)
{
#ifdef _OPENMP
  const Prepared p(perturbVertices(makeIcosphere(3), 0.01, 12));
  const int saved = omp_get_max_threads();
  for (EnergyType type : intrinsicTypes)
  {
    const auto energy = makeIntrinsicEnergy(type, p);
    Eigen::MatrixX3d g1, g2;
    Eigen::VectorXd t1, t2;
    omp_set_num_threads(1);
    const double e1 = energy->evaluate(p.mesh.vertices, &g1, &t1);
    omp_set_num_threads(2);
    const double e2 = energy->evaluate(p.mesh.vertices, &g2, &t2);
    EXPECT_EQ(e1, e2);
    EXPECT_EQ(t1, t2);
    EXPECT_EQ(g1, g2);
  }
  omp_set_num_threads(saved);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

TEST(IntrinsicEnergy, FiniteWithDegenerateTriangles)
{
  const Prepared base(perturbVertices(makeIcosphere(1), 0.03, 21));
  const Eigen::Vector3i face = base.mesh.faces.row(0).transpose();
  const Eigen::Vector3d fi = base.mesh.vertices.row(face[0]).transpose();
  const Eigen::Vector3d fj = base.mesh.vertices.row(face[1]).transpose();
  // Nearly degenerate: corner k moved to 1e-11 off the midpoint of edge ij (a sliver).
  TriangleMesh sliver = base.mesh;
  const Eigen::Vector3d offset = (fj - fi).cross(fi).normalized();
  sliver.vertices.row(face[2]) = (0.5 * (fi + fj) + 1e-11 * offset).transpose();
  // Exactly zero area: corner k on top of corner i (both faces of edge ik vanish).
  TriangleMesh collapsed = base.mesh;
  collapsed.vertices.row(face[2]) = fi.transpose();
  for (const TriangleMesh& mesh : { sliver, collapsed })
  {
    const Prepared p(mesh);
    const FaceGeometry geometry = computeFaceGeometry(p.mesh.vertices, p.mesh.faces);
    EXPECT_LT(geometry.areas[0], 1e-10);
    for (EnergyType type : intrinsicTypes)
    {
      const auto energy = makeIntrinsicEnergy(type, p);
      Eigen::MatrixX3d gradient;
      Eigen::VectorXd terms;
      const double total = energy->evaluate(p.mesh.vertices, &gradient, &terms);
      EXPECT_TRUE(std::isfinite(total)) << energyTypeName(type);
      EXPECT_TRUE(terms.allFinite()) << energyTypeName(type);
      EXPECT_TRUE(gradient.allFinite()) << energyTypeName(type);
      EXPECT_GT(total, 0.0);
    }
  }
}

TEST(IntrinsicEnergy, FiniteWithFoldedStarsAndCollapsedMeshes)
{
  // A flat sheet (z = 0 exactly) with one vertex dragged across its neighbour: some faces flip,
  // their normals are exactly −N_i (the log map's cut locus) at the neighbour.
  TriangleMesh folded = makeFoldedSheet(6, 0.0);
  ASSERT_EQ(folded.vertices.col(2).cwiseAbs().maxCoeff(), 0.0);
  const Prepared flat(folded);
  Index center = -1;
  for (Index v = 0; v < flat.mesh.numberOfVertices() && center < 0; ++v)
  {
    if (hasEnergyTerm(flat.stars, v))
    {
      center = v;
    }
  }
  ASSERT_GE(center, 0);
  const Index f0 = flat.stars.faces[flat.stars.offsets[center]];
  const Index corner = flat.stars.corner[flat.stars.offsets[center]];
  const Index neighbour = flat.mesh.faces(f0, (corner + 1) % 3);
  const Eigen::RowVector3d c = folded.vertices.row(center);
  folded.vertices.row(neighbour) = c + 0.6 * (c - folded.vertices.row(neighbour));
  // Every vertex at one point: every face has zero area, N_i is undefined everywhere.
  TriangleMesh collapsed = makeIcosphere(1);
  collapsed.vertices.setConstant(0.25);
  for (const TriangleMesh& mesh : { folded, collapsed })
  {
    const Prepared p(mesh);
    for (EnergyType type : intrinsicTypes)
    {
      const auto energy = makeIntrinsicEnergy(type, p);
      Eigen::MatrixX3d gradient;
      Eigen::VectorXd terms;
      const double total = energy->evaluate(p.mesh.vertices, &gradient, &terms);
      EXPECT_TRUE(std::isfinite(total)) << energyTypeName(type);
      EXPECT_TRUE(terms.allFinite()) << energyTypeName(type);
      EXPECT_TRUE(gradient.allFinite()) << energyTypeName(type);
      if (&mesh == &collapsed)
      {
        EXPECT_EQ(total, 0.0);
        EXPECT_EQ(gradient.cwiseAbs().maxCoeff(), 0.0);
      }
    }
  }
  // The two flipped faces at the centre are left out; at the collapsed mesh the frames are invalid.
  const Prepared foldedPrepared(folded);
  LogMappedStarNormals logMap(foldedPrepared.mesh.faces, foldedPrepared.stars);
  const IntrinsicStarFrame frame = logMap.map(
    center, computeFaceGeometry(foldedPrepared.mesh.vertices, foldedPrepared.mesh.faces));
  EXPECT_TRUE(frame.valid);
  EXPECT_EQ(frame.pointCount, foldedPrepared.stars.faceDegree(center) - 2);
  const Prepared collapsedPrepared(collapsed);
  LogMappedStarNormals collapsedMap(collapsedPrepared.mesh.faces, collapsedPrepared.stars);
  EXPECT_FALSE(
    collapsedMap
      .map(0, computeFaceGeometry(collapsedPrepared.mesh.vertices, collapsedPrepared.mesh.faces))
      .valid);
}


// The rulings tracer on developable surfaces whose rulings are known: on an open cylinder every
// traced line is an axis-parallel generator spanning the whole height (direction error < 1e-6);
// on a cone frustum every segment points at the apex (< 1e-6) at every resolution; a seam (high
// energy) ends the lines, disagreeing rulings carry none, and bad input is refused.

#include "developability/Errors.h"
#include "developability/mesh/ProceduralMeshes.h"
#include "developability/rulings/Rulings.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace developability;

namespace
{

/// The largest angle (radians) between a segment of a traced line and @p generatorAt(midpoint).
template <class Generator>
double worstDirectionError(const RulingsResult& result, Generator generatorAt)
{
  double worst = 0.0;
  for (const RulingLine& line : result.lines)
  {
    for (size_t k = 1; k < line.points.size(); ++k)
    {
      const Eigen::Vector3d step = line.points[k] - line.points[k - 1];
      if (step.norm() < 1e-12)
      {
        continue;
      }
      const Eigen::Vector3d g = generatorAt(0.5 * (line.points[k] + line.points[k - 1]));
      const double c = std::min(1.0, std::abs(step.normalized().dot(g.normalized())));
      worst = std::max(worst, std::acos(c));
    }
  }
  return worst;
}

} // namespace

TEST(Rulings, CylinderLinesAreTheGeneratorsAcrossTheWholeHeight)
{
  const TriangleMesh cylinder = makeOpenCylinder(64, 16, 1.0, 2.0);
  Eigen::MatrixX3d rulings(cylinder.numberOfVertices(), 3);
  rulings.rowwise() = Eigen::RowVector3d(0.0, 0.0, 1.0);
  for (Index v = 0; v < cylinder.numberOfVertices(); v += 2)
  {
    rulings.row(v) *= -1.0; // the sign is arbitrary
  }
  const Eigen::VectorXd energy = Eigen::VectorXd::Zero(cylinder.numberOfVertices());
  const RulingsResult result = traceRulings(cylinder, rulings, energy, nullptr, RulingsOptions());
  ASSERT_GE(result.lines.size(), 64u) << "at least one line per column of quads";
  EXPECT_EQ(result.usableTriangles, cylinder.numberOfFaces());
  for (const RulingLine& line : result.lines)
  {
    EXPECT_NEAR(line.length, 2.0, 1e-9) << "from one boundary circle to the other";
    EXPECT_LT(line.chordDeviation, 1e-9);
    ASSERT_EQ(line.faces.size() + 1, line.points.size()) << "one triangle per segment";
    for (size_t k = 0; k < line.faces.size(); ++k)
    {
      // The segment's midpoint lies in its triangle's plane and within the triangle's bounds.
      const Eigen::Vector3d mid = 0.5 * (line.points[k] + line.points[k + 1]);
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
      for (int c = 0; c < 3; ++c)
      {
        const Eigen::Vector3d x = cylinder.vertices.row(cylinder.faces(line.faces[k], c));
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
      }
      EXPECT_TRUE(
        (mid.array() >= lo.array() - 1e-9).all() && (mid.array() <= hi.array() + 1e-9).all())
        << "segment " << k << " is not in triangle " << line.faces[k];
    }
  }
  EXPECT_LT(
    worstDirectionError(result, [](const Eigen::Vector3d&) { return Eigen::Vector3d(0, 0, 1); }),
    1e-6);
  // Neighbouring lines at least half a spacing apart.
  const double spacing = RulingsOptions().spacing * std::sqrt(12.0);
  for (size_t a = 0; a < result.lines.size(); ++a)
  {
    for (size_t b = a + 1; b < result.lines.size(); ++b)
    {
      const Eigen::Vector3d pa = result.lines[a].points.front(),
                            pb = result.lines[b].points.front();
      EXPECT_GT(std::hypot(pa.x() - pb.x(), pa.y() - pb.y()), 0.5 * spacing);
    }
  }
}

TEST(Rulings, ConeLinesAreTheGeneratorsThroughTheApex)
{
  // The frustum from radius 1 at z = 0 to 0.4 at z = 1.5: its apex is at z = 1.5 / 0.6 = 2.5.
  const Eigen::Vector3d apex(0.0, 0.0, 2.5);
  const auto generator = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(p - apex); };
  for (const int segments : { 32, 64, 256 })
  {
    const TriangleMesh cone = makeOpenCone(segments, 12);
    Eigen::MatrixX3d rulings(cone.numberOfVertices(), 3);
    for (Index v = 0; v < cone.numberOfVertices(); ++v)
    {
      rulings.row(v) = (Eigen::Vector3d(cone.vertices.row(v)) - apex).normalized().transpose();
    }
    const RulingsResult result = traceRulings(
      cone, rulings, Eigen::VectorXd::Zero(cone.numberOfVertices()), nullptr, RulingsOptions());
    ASSERT_GT(result.lines.size(), 20u);
    const double error = worstDirectionError(result, generator);
    double deviation = 0.0, shortest = 1e9;
    for (const RulingLine& line : result.lines)
    {
      deviation = std::max(deviation, line.chordDeviation);
      shortest = std::min(shortest, line.length);
    }
    std::printf("cone, %d segments: %zu lines, direction error %.3g rad, chord deviation %.3g, "
                "shortest %.3g\n",
      segments, result.lines.size(), error, deviation, shortest);
    EXPECT_LT(error, 1e-6);
    EXPECT_LT(deviation, 1e-9) << "straight: the segments of one line are on one generator";
  }
}

TEST(Rulings, SeamsEndTheLinesAndDisagreeingRulingsCarryNone)
{
  const TriangleMesh cylinder = makeOpenCylinder(32, 16, 1.0, 2.0);
  Eigen::MatrixX3d rulings(cylinder.numberOfVertices(), 3);
  rulings.rowwise() = Eigen::RowVector3d(0.0, 0.0, 1.0);
  Eigen::VectorXd energy = Eigen::VectorXd::Zero(cylinder.numberOfVertices());
  // A seam: the ring of vertices at mid-height (row 8) has a large energy.
  for (Index i = 0; i < 32; ++i)
  {
    energy[32 * 8 + i] = 1.0;
  }
  const RulingsResult result = traceRulings(cylinder, rulings, energy, nullptr, RulingsOptions());
  ASSERT_FALSE(result.lines.empty());
  for (const RulingLine& line : result.lines)
  {
    EXPECT_LE(line.length, 1.0 - 2.0 / 16.0 + 1e-9) << "a line crosses the seam";
    for (const Eigen::Vector3d& p : line.points)
    {
      EXPECT_FALSE(p.z() > 1.0 - 2.0 / 16.0 + 1e-9 && p.z() < 1.0 + 2.0 / 16.0 - 1e-9);
    }
  }
  // Rulings turned by 90° on alternate rows: no triangle's corners agree.
  for (Index v = 0; v < cylinder.numberOfVertices(); ++v)
  {
    const Eigen::Vector3d p = cylinder.vertices.row(v);
    if ((v / 32) % 2 == 1)
    {
      rulings.row(v) = Eigen::RowVector3d(-p.y(), p.x(), 0.0).normalized();
    }
  }
  const RulingsResult none = traceRulings(cylinder, rulings,
    Eigen::VectorXd::Zero(cylinder.numberOfVertices()), nullptr, RulingsOptions());
  EXPECT_EQ(none.usableTriangles, 0);
  EXPECT_TRUE(none.lines.empty());
}

TEST(Rulings, FlatRegionsHaveNone)
{
  // A plane has no rulings (every line in it is straight): whatever the ruling array says, no
  // triangle is bent, so none carries a line; bent a little, a cylinder of radius 100 neither.
  const TriangleMesh wide = makeOpenCylinder(2000, 4, 100.0, 2.0);
  Eigen::MatrixX3d rulings(wide.numberOfVertices(), 3);
  rulings.rowwise() = Eigen::RowVector3d(0.0, 0.0, 1.0);
  const RulingsResult none = traceRulings(
    wide, rulings, Eigen::VectorXd::Zero(wide.numberOfVertices()), nullptr, RulingsOptions());
  EXPECT_EQ(none.usableTriangles, 0) << "turned by 0.18° per segment, under bentAngle";
  EXPECT_TRUE(none.lines.empty());
}

TEST(Rulings, BadInputIsRefused)
{
  const TriangleMesh cylinder = makeOpenCylinder(8, 2);
  const Eigen::MatrixX3d rulings = Eigen::MatrixX3d::Zero(cylinder.numberOfVertices(), 3);
  const Eigen::VectorXd energy = Eigen::VectorXd::Zero(cylinder.numberOfVertices());
  EXPECT_THROW(traceRulings(cylinder, rulings.topRows(3), energy, nullptr, RulingsOptions()),
    InvalidInputError);
  RulingsOptions zero;
  zero.spacing = 0.0;
  EXPECT_THROW(traceRulings(cylinder, rulings, energy, nullptr, zero), InvalidInputError);
  const std::vector<Index> patchId(3, 0);
  EXPECT_THROW(
    traceRulings(cylinder, rulings, energy, &patchId, RulingsOptions()), InvalidInputError);
  // Zero rulings (as on a boundary): no line, no error.
  EXPECT_TRUE(traceRulings(cylinder, rulings, energy, nullptr, RulingsOptions()).lines.empty());
}

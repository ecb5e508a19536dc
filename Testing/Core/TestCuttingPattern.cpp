// The cutting pattern's score lines are the traced rulings mapped into the layout: on a cylinder
// and a cone frustum, each cut open along one generator and unrolled exactly, every score line is
// one straight segment — the cylinder's of the full height and vertical, the cone's pointing at
// the unrolled apex — one per traced ruling, in the SVG and as LINEs on the DXF's SCORE layer.

#include "developability/Errors.h"
#include "developability/pattern/CuttingPattern.h"
#include "developability/rulings/Rulings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace developability;

namespace
{

/// A surface of revolution cut open along the generator at angle 0 (its first and last columns
/// are copies), with its exact unrolling: (segments + 1) × (rings + 1) points, radius and height
/// from @p radiusAt(s) and @p heightAt(s) for s in [0, 1], the layout from @p unroll(φ, s).
template <class Radius, class Height, class Unroll>
CuttingPatternInput unrolledSurface(
  int segments, int rings, Radius radiusAt, Height heightAt, Unroll unroll, double apexHeight)
{
  CuttingPatternInput input;
  auto id = [&](int i, int j) { return static_cast<long long>(j * (segments + 1) + i); };
  for (int j = 0; j <= rings; ++j)
  {
    const double s = static_cast<double>(j) / rings;
    for (int i = 0; i <= segments; ++i)
    {
      const double phi = 2.0 * M_PI * i / segments;
      const double r = radiusAt(s);
      const std::array<double, 3> x = { r * std::cos(phi), r * std::sin(phi), heightAt(s) };
      input.surfacePoints.push_back(x);
      input.layout.push_back(unroll(phi, s));
      // The generator's direction: towards the apex (at infinity for the cylinder).
      std::array<double, 3> g = std::isfinite(apexHeight)
        ? std::array<double, 3>{ -x[0], -x[1], apexHeight - x[2] }
        : std::array<double, 3>{ 0.0, 0.0, 1.0 };
      const double length = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      const double sign = (i + j) % 2 == 0 ? 1.0 : -1.0; // the sign is arbitrary
      input.rulingDirection.push_back(
        { sign * g[0] / length, sign * g[1] / length, sign * g[2] / length });
    }
  }
  for (int j = 0; j < rings; ++j)
  {
    for (int i = 0; i < segments; ++i)
    {
      input.triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      input.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  input.patchId.assign(input.triangles.size(), 0);
  return input;
}

/// The points of every <path class="score-line" d="M x,y L x,y …"> of an SVG document.
std::vector<std::vector<std::array<double, 2>>> scoreLinePaths(const std::string& svg)
{
  std::vector<std::vector<std::array<double, 2>>> paths;
  for (size_t at = svg.find("class=\"score-line\""); at != std::string::npos;
       at = svg.find("class=\"score-line\"", at + 1))
  {
    const size_t begin = svg.find(" d=\"", at) + 4;
    const size_t end = svg.find('"', begin);
    std::string d = svg.substr(begin, end - begin);
    for (char& c : d)
    {
      c = (c == 'M' || c == 'L' || c == ',') ? ' ' : c;
    }
    std::istringstream numbers(d);
    std::vector<std::array<double, 2>> points;
    double x = 0.0, y = 0.0;
    while (numbers >> x >> y)
    {
      points.push_back({ x, y });
    }
    paths.push_back(points);
  }
  return paths;
}

/// The number of LINE entities on the DXF layer SCORE.
int scoreLinesInDxf(const std::string& dxf)
{
  int count = 0;
  for (size_t at = dxf.find("\nLINE\n"); at != std::string::npos; at = dxf.find("\nLINE\n", at + 1))
  {
    const size_t layer = dxf.find("\n8\n", at);
    count += dxf.compare(layer + 3, 6, "SCORE\n") == 0 ? 1 : 0;
  }
  return count;
}

/// The number of rulings traceRulings() finds on the pattern's surface with @p options.
size_t tracedRulings(const CuttingPatternInput& input, const RulingsOptions& options)
{
  TriangleMesh mesh;
  const Index n = static_cast<Index>(input.surfacePoints.size());
  mesh.vertices.resize(n, 3);
  Eigen::MatrixX3d rulings(n, 3);
  for (Index p = 0; p < n; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      mesh.vertices(p, c) = input.surfacePoints[p][c];
      rulings(p, c) = input.rulingDirection[p][c];
    }
  }
  mesh.faces.resize(static_cast<Index>(input.triangles.size()), 3);
  for (size_t t = 0; t < input.triangles.size(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      mesh.faces(static_cast<Index>(t), c) = static_cast<Index>(input.triangles[t][c]);
    }
  }
  return traceRulings(mesh, rulings, Eigen::VectorXd::Zero(n), nullptr, options).lines.size();
}

} // namespace

TEST(CuttingPattern, CylinderScoreLinesAreVerticalLinesOfTheFullHeight)
{
  const double height = 2.0;
  const CuttingPatternInput cylinder = unrolledSurface(
    48, 12, [](double) { return 1.0; }, [&](double s) { return height * s; },
    [&](double phi, double s) {
      return std::array<double, 2>{ phi, height * s };
    },
    std::numeric_limits<double>::infinity());
  CuttingPatternOptions options;
  options.scoreLines = true;
  options.labels = false;
  options.scale = 10.0; // 10 mm per input unit
  std::ostringstream svg, dxf;
  const CuttingPatternSummary summary = writeCuttingPatternSvg(cylinder, options, svg);
  writeCuttingPatternDxf(cylinder, options, dxf);
  const auto paths = scoreLinePaths(svg.str());
  ASSERT_GE(paths.size(), 20u);
  EXPECT_EQ(paths.size(), static_cast<size_t>(summary.scoreLines));
  EXPECT_EQ(paths.size(), tracedRulings(cylinder, options.rulings)) << "one per traced ruling";
  EXPECT_EQ(scoreLinesInDxf(dxf.str()), summary.scoreLines) << "straight: one LINE each";
  for (const auto& points : paths)
  {
    ASSERT_EQ(points.size(), 2u) << "a straight line";
    EXPECT_NEAR(points[0][0], points[1][0], 1e-6) << "vertical";
    EXPECT_NEAR(std::abs(points[1][1] - points[0][1]), height * options.scale, 1e-6)
      << "from one cut edge (the boundary circles) to the other";
  }
}

TEST(CuttingPattern, ConeScoreLinesPointAtTheUnrolledApex)
{
  // The frustum from radius 1 at z = 0 to 0.4 at z = 1.5, apex at z = 2.5; unrolled, a point at
  // slant distance ρ from the apex and angle φ goes to ρ (cos φ sin α, sin φ sin α) (sin α the
  // ratio of radius to slant distance), so its generators meet at the origin of the layout.
  const double slant = std::hypot(1.0, 2.5), sine = 1.0 / slant;
  const CuttingPatternInput cone = unrolledSurface(
    64, 10, [](double s) { return 1.0 - 0.6 * s; }, [](double s) { return 1.5 * s; },
    [&](double phi, double s)
    {
      const double rho = slant * (1.0 - 0.6 * s);
      return std::array<double, 2>{ rho * std::cos(phi * sine), rho * std::sin(phi * sine) };
    },
    2.5);
  CuttingPatternOptions options;
  options.scoreLines = true;
  options.labels = false;
  options.scale = 1.0;
  std::ostringstream svg, dxf;
  const CuttingPatternSummary summary = writeCuttingPatternSvg(cone, options, svg);
  writeCuttingPatternDxf(cone, options, dxf);
  const auto paths = scoreLinePaths(svg.str());
  ASSERT_GE(paths.size(), 20u);
  EXPECT_EQ(paths.size(), tracedRulings(cone, options.rulings));
  EXPECT_EQ(scoreLinesInDxf(dxf.str()), summary.scoreLines);
  // The apex in the SVG's page coordinates: the intersection of the first line with a line far
  // from parallel to it; every line passes through it.
  ASSERT_EQ(paths[0].size(), 2u);
  const auto direction = [](const std::vector<std::array<double, 2>>& p)
  {
    const double dx = p[1][0] - p[0][0], dy = p[1][1] - p[0][1], l = std::hypot(dx, dy);
    return std::array<double, 2>{ dx / l, dy / l };
  };
  const auto d0 = direction(paths[0]);
  size_t other = 1;
  double best = 1.0;
  for (size_t k = 1; k < paths.size(); ++k)
  {
    const auto d = direction(paths[k]);
    if (std::abs(d0[0] * d[0] + d0[1] * d[1]) < best)
    {
      best = std::abs(d0[0] * d[0] + d0[1] * d[1]);
      other = k;
    }
  }
  const auto d1 = direction(paths[other]);
  const double cross = d0[0] * d1[1] - d0[1] * d1[0];
  ASSERT_GT(std::abs(cross), 0.1);
  const double t = ((paths[other][0][0] - paths[0][0][0]) * d1[1] -
                     (paths[other][0][1] - paths[0][0][1]) * d1[0]) /
    cross;
  const std::array<double, 2> apex = { paths[0][0][0] + t * d0[0], paths[0][0][1] + t * d0[1] };
  for (const auto& points : paths)
  {
    ASSERT_EQ(points.size(), 2u) << "a straight line";
    const auto d = direction(points);
    const double offset =
      std::abs((apex[0] - points[0][0]) * d[1] - (apex[1] - points[0][1]) * d[0]);
    EXPECT_LT(offset, 1e-5 * slant) << "a score line misses the unrolled apex by " << offset;
  }
}

#include "developability/mesh/ProceduralMeshes.h"

#include "developability/Errors.h"

#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace developability
{
namespace
{

TriangleMesh fromLists(
  const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3i>& triangles)
{
  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Index>(points.size()), 3);
  for (size_t v = 0; v < points.size(); ++v)
  {
    mesh.vertices.row(static_cast<Index>(v)) = points[v].transpose();
  }
  mesh.faces.resize(static_cast<Index>(triangles.size()), 3);
  for (size_t f = 0; f < triangles.size(); ++f)
  {
    mesh.faces.row(static_cast<Index>(f)) = triangles[f].transpose();
  }
  return mesh;
}

/// Grid of (nu+1)×(nv+1) points p(u, v); quads split along alternating diagonals, optionally
/// periodic in u and/or v.
TriangleMesh makeGrid(int nu, int nv, bool periodicU, bool periodicV,
  const std::function<Eigen::Vector3d(int, int)>& point, bool alternate = true)
{
  const int pu = periodicU ? nu : nu + 1;
  const int pv = periodicV ? nv : nv + 1;
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<size_t>(pu) * pv);
  for (int j = 0; j < pv; ++j)
  {
    for (int i = 0; i < pu; ++i)
    {
      points.push_back(point(i, j));
    }
  }
  auto id = [&](int i, int j) { return (j % pv) * pu + (i % pu); };
  std::vector<Eigen::Vector3i> triangles;
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (!alternate || (i + j) % 2 == 0)
      {
        triangles.emplace_back(a, b, c);
        triangles.emplace_back(a, c, d);
      }
      else
      {
        triangles.emplace_back(a, b, d);
        triangles.emplace_back(b, c, d);
      }
    }
  }
  return fromLists(points, triangles);
}

void requirePositive(int value, const char* what)
{
  if (value <= 0)
  {
    throw InvalidInputError(std::string(what) + " must be positive");
  }
}

} // namespace

TriangleMesh makeIcosphere(int subdivisions)
{
  if (subdivisions < 0)
  {
    throw InvalidInputError("makeIcosphere: subdivisions must be non-negative");
  }
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> points = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
    { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 },
    { -t, 0, -1 }, { -t, 0, 1 } };
  for (auto& p : points)
  {
    p.normalize();
  }
  std::vector<Eigen::Vector3i> triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  for (int s = 0; s < subdivisions; ++s)
  {
    std::map<std::pair<int, int>, int> midpoint;
    auto split = [&](int a, int b)
    {
      const auto key = std::minmax(a, b);
      const auto it = midpoint.find(key);
      if (it != midpoint.end())
      {
        return it->second;
      }
      points.push_back((points[a] + points[b]).normalized());
      const int m = static_cast<int>(points.size()) - 1;
      midpoint.emplace(key, m);
      return m;
    };
    std::vector<Eigen::Vector3i> refined;
    refined.reserve(triangles.size() * 4);
    for (const auto& tri : triangles)
    {
      const int ab = split(tri[0], tri[1]);
      const int bc = split(tri[1], tri[2]);
      const int ca = split(tri[2], tri[0]);
      refined.emplace_back(tri[0], ab, ca);
      refined.emplace_back(tri[1], bc, ab);
      refined.emplace_back(tri[2], ca, bc);
      refined.emplace_back(ab, bc, ca);
    }
    triangles.swap(refined);
  }
  return fromLists(points, triangles);
}

TriangleMesh makeOpenCylinder(int segments, int rings, double radius, double height)
{
  return makeOpenCone(segments, rings, radius, radius, height);
}

TriangleMesh makeOpenCone(
  int segments, int rings, double bottomRadius, double topRadius, double height)
{
  requirePositive(segments - 2, "segments - 2");
  requirePositive(rings, "rings");
  return makeGrid(segments, rings, true, false,
    [&](int i, int j)
    {
      const double phi = 2.0 * M_PI * i / segments;
      const double s = static_cast<double>(j) / rings;
      const double r = (1.0 - s) * bottomRadius + s * topRadius;
      return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), s * height);
    });
}

TriangleMesh makeCylinderConeAssembly(int segments, int cylinderRings, int coneRings,
  double radius, double cylinderHeight, double topRadius, double coneHeight)
{
  requirePositive(segments - 2, "segments - 2");
  requirePositive(cylinderRings, "cylinderRings");
  requirePositive(coneRings, "coneRings");
  return makeGrid(segments, cylinderRings + coneRings, true, false,
    [&](int i, int j)
    {
      const double phi = 2.0 * M_PI * i / segments;
      double r = radius;
      double z = cylinderHeight * j / cylinderRings;
      if (j > cylinderRings)
      {
        const double s = static_cast<double>(j - cylinderRings) / coneRings;
        r = (1.0 - s) * radius + s * topRadius;
        z = cylinderHeight + s * coneHeight;
      }
      return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
    });
}

TriangleMesh makeFoldedSheet(int n, double foldAngle)
{
  requirePositive(n, "n");
  if (n % 2 != 0)
  {
    throw InvalidInputError("makeFoldedSheet: n must be even so that x = 0.5 is a grid line");
  }
  return makeGrid(n, n, false, false,
    [&](int i, int j)
    {
      const double x = static_cast<double>(i) / n;
      const double y = static_cast<double>(j) / n;
      if (x <= 0.5)
      {
        return Eigen::Vector3d(x, y, 0.0);
      }
      const double d = x - 0.5;
      return Eigen::Vector3d(0.5 + d * std::cos(foldAngle), y, d * std::sin(foldAngle));
    });
}

TriangleMesh makeNoisyDevelopableSheet(
  int nu, int nv, double bendAngle, double noise, std::uint32_t seed)
{
  requirePositive(nu, "nu");
  requirePositive(nv, "nv");
  const double width = 2.0;
  const double radius = bendAngle > 0.0 ? width / bendAngle : 0.0;
  TriangleMesh sheet = makeGrid(nu, nv, false, false,
    [&](int i, int j)
    {
      const double s = width * (static_cast<double>(i) / nu - 0.5);
      const double y = 2.0 * static_cast<double>(j) / nv;
      if (radius == 0.0)
      {
        return Eigen::Vector3d(s, y, 0.0);
      }
      const double phi = s / radius; // arc length s on a circle of this radius: isometric bend
      return Eigen::Vector3d(radius * std::sin(phi), y, radius * (1.0 - std::cos(phi)));
    });
  const double edge = width / nu;
  return perturbVertices(sheet, noise * edge, seed);
}

TriangleMesh makeTorus(int majorSegments, int minorSegments, double majorRadius, double minorRadius)
{
  requirePositive(majorSegments - 2, "majorSegments - 2");
  requirePositive(minorSegments - 2, "minorSegments - 2");
  return makeGrid(majorSegments, minorSegments, true, true,
    [&](int i, int j)
    {
      const double u = 2.0 * M_PI * i / majorSegments;
      const double v = 2.0 * M_PI * j / minorSegments;
      const double r = majorRadius + minorRadius * std::cos(v);
      return Eigen::Vector3d(r * std::cos(u), r * std::sin(u), minorRadius * std::sin(v));
    });
}

TriangleMesh makeCube(int n)
{
  requirePositive(n, "n");
  // Six (n × n) grids, one per face, welded by merging coincident corner/edge points.
  TriangleMesh cube;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> triangles;
  // Each face: origin o and spanning vectors a, b with a × b pointing outward.
  const Eigen::Vector3d o[6] = { { -1, -1, 1 }, { -1, -1, -1 }, { 1, -1, -1 }, { -1, -1, -1 },
    { -1, 1, -1 }, { -1, -1, -1 } };
  const Eigen::Vector3d a[6] = { { 2, 0, 0 }, { 0, 2, 0 }, { 0, 2, 0 }, { 0, 0, 2 }, { 0, 0, 2 },
    { 2, 0, 0 } };
  const Eigen::Vector3d b[6] = { { 0, 2, 0 }, { 2, 0, 0 }, { 0, 0, 2 }, { 0, 2, 0 }, { 2, 0, 0 },
    { 0, 0, 2 } };
  for (int side = 0; side < 6; ++side)
  {
    const TriangleMesh grid = makeGrid(n, n, false, false,
      [&](int i, int j)
      {
        return Eigen::Vector3d(o[side] + a[side] * (static_cast<double>(i) / n) +
          b[side] * (static_cast<double>(j) / n));
      });
    const int base = static_cast<int>(points.size());
    for (Index v = 0; v < grid.numberOfVertices(); ++v)
    {
      points.push_back(grid.vertices.row(v).transpose());
    }
    for (Index f = 0; f < grid.numberOfFaces(); ++f)
    {
      triangles.emplace_back(
        grid.faces(f, 0) + base, grid.faces(f, 1) + base, grid.faces(f, 2) + base);
    }
  }
  return mergeCoincidentVertices(fromLists(points, triangles)).mesh;
}

TriangleMesh makeSlabWithHoles(int holes, int n)
{
  if (holes < 0)
  {
    throw InvalidInputError("holes must be non-negative");
  }
  requirePositive(n, "n");
  // Unit cubes at (x, y, 0), x < 2·holes + 1, y < 3, without the hole cubes (2k + 1, 1); every
  // boundary square of the union becomes an (n × n) grid. Lattice points are computed as
  // integer / n so that shared points are bitwise equal and merge.
  const int lengthX = 2 * holes + 1;
  const auto occupied = [&](int x, int y, int z)
  { return x >= 0 && x < lengthX && y >= 0 && y < 3 && z == 0 && !(y == 1 && x % 2 == 1); };
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> triangles;
  for (int x = 0; x < lengthX; ++x)
  {
    for (int y = 0; y < 3; ++y)
    {
      if (!occupied(x, y, 0))
      {
        continue;
      }
      for (int axis = 0; axis < 3; ++axis)
      {
        for (int sign = -1; sign <= 1; sign += 2)
        {
          Eigen::Vector3i neighbour(x, y, 0);
          neighbour[axis] += sign;
          if (occupied(neighbour[0], neighbour[1], neighbour[2]))
          {
            continue;
          }
          // Square at cube coordinate axis = (x, y, 0)[axis] + (sign > 0), spanned by unit
          // lattice vectors a, b with a × b = sign · e_axis (outward).
          Eigen::Vector3i corner(x, y, 0);
          corner[axis] += sign > 0 ? 1 : 0;
          Eigen::Vector3i a = Eigen::Vector3i::Zero(), b = Eigen::Vector3i::Zero();
          a[(axis + (sign > 0 ? 1 : 2)) % 3] = 1;
          b[(axis + (sign > 0 ? 2 : 1)) % 3] = 1;
          const TriangleMesh grid = makeGrid(n, n, false, false,
            [&](int i, int j)
            {
              const Eigen::Vector3i lattice = corner * n + a * i + b * j;
              return Eigen::Vector3d(lattice.cast<double>() / static_cast<double>(n));
            });
          const int base = static_cast<int>(points.size());
          for (Index v = 0; v < grid.numberOfVertices(); ++v)
          {
            points.push_back(grid.vertices.row(v).transpose());
          }
          for (Index f = 0; f < grid.numberOfFaces(); ++f)
          {
            triangles.emplace_back(
              grid.faces(f, 0) + base, grid.faces(f, 1) + base, grid.faces(f, 2) + base);
          }
        }
      }
    }
  }
  return mergeCoincidentVertices(fromLists(points, triangles)).mesh;
}

TriangleMesh perturbVertices(const TriangleMesh& mesh, double amplitude, std::uint32_t seed)
{
  TriangleMesh noisy = mesh;
  std::mt19937 generator(seed);
  // Explicit mapping of 32-bit draws to [−1, 1] (std::uniform_real_distribution is not specified
  // bit-for-bit across standard libraries; this is).
  auto uniform = [&generator]() { return 2.0 * (generator() / 4294967295.0) - 1.0; };
  for (Index v = 0; v < noisy.numberOfVertices(); ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      noisy.vertices(v, c) += amplitude * uniform();
    }
  }
  return noisy;
}

} // namespace developability

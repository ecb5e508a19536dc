#include "developability/Errors.h"
#include "developability/Flatten.h"
#include "developability/HalfedgeMesh.h"
#include "developability/ProceduralMeshes.h"
#include "developability/SeamCut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace developability;

namespace
{

constexpr double pi = 3.14159265358979323846;

/// A (nu × nv) grid of quads (two triangles each, counter-clockwise seen from +normal) mapped by
/// @p place(s, t), s, t ∈ [0, 1]: a disk whenever @p place is injective.
template <typename Place>
TriangleMesh makeSheet(int nu, int nv, Place place)
{
  TriangleMesh sheet;
  sheet.vertices.resize((nu + 1) * (nv + 1), 3);
  for (int j = 0; j <= nv; ++j)
  {
    for (int i = 0; i <= nu; ++i)
    {
      sheet.vertices.row(j * (nu + 1) + i) =
        place(static_cast<double>(i) / nu, static_cast<double>(j) / nv).transpose();
    }
  }
  sheet.faces.resize(2 * nu * nv, 3);
  Index f = 0;
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const Index a = j * (nu + 1) + i, b = a + 1, c = a + nu + 1, d = c + 1;
      if ((i + j) % 2 == 0)
      {
        sheet.faces.row(f++) << a, b, d;
        sheet.faces.row(f++) << a, d, c;
      }
      else
      {
        sheet.faces.row(f++) << a, b, c;
        sheet.faces.row(f++) << b, d, c;
      }
    }
  }
  return sheet;
}

/// Largest relative difference between 3D edge lengths and layout edge lengths.
double worstEdgeLengthError(const TriangleMesh& mesh, const FlattenResult& r)
{
  double worst = 0.0;
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Index a = mesh.faces(f, c), b = mesh.faces(f, (c + 1) % 3);
      const double l3 = (mesh.vertices.row(a) - mesh.vertices.row(b)).norm();
      const double l2 = (r.layout.row(a) - r.layout.row(b)).norm();
      worst = std::max(worst, std::abs(l2 - l3) / l3);
    }
  }
  return worst;
}

} // namespace

TEST(Flatten, PlanarSheetMapsRigidly)
{
  const TriangleMesh sheet = makeSheet(12, 9,
    [](double s, double t)
    { return Eigen::Vector3d(2.0 * s + 0.3 * t * t, 1.5 * t + 0.2 * s * s, 0.0); });
  const FlattenResult r = flattenPieces(sheet);
  EXPECT_EQ(r.numberOfPieces, 1);
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_LT(worstEdgeLengthError(sheet, r), 1e-9);
  EXPECT_LT(r.maxAbsLogConformalFactor, 1e-9);
  EXPECT_NEAR(r.maxQuasiConformalDistortion, 1.0, 1e-9);
  EXPECT_LT(r.closingCorrection[0], 1e-12);
}

TEST(Flatten, DevelopableCylinderAndConeUnrollIsometrically)
{
  // A cylinder cut open along a generator (seam points duplicated), and a cone frustum sector.
  const TriangleMesh cylinder = makeSheet(40, 6,
    [](double s, double t)
    {
      const double angle = 2.0 * pi * s * 0.999;
      return Eigen::Vector3d(std::cos(angle), std::sin(angle), 1.5 * t);
    });
  const TriangleMesh cone = makeSheet(30, 8,
    [](double s, double t)
    {
      const double angle = 1.6 * pi * s, radius = 1.0 - 0.6 * t;
      return Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0.9 * t);
    });
  for (const TriangleMesh* mesh : { &cylinder, &cone })
  {
    const FlattenResult r = flattenPieces(*mesh);
    EXPECT_EQ(r.flippedTriangles, 0);
    EXPECT_LT(worstEdgeLengthError(*mesh, r), 1e-6);
    EXPECT_LT(r.maxAbsLogConformalFactor, 1e-6);
    EXPECT_LT(r.maxQuasiConformalDistortion - 1.0, 1e-6);
    for (Index f = 0; f < mesh->numberOfFaces(); ++f)
    {
      EXPECT_NEAR(r.areaDistortion[f], 1.0, 1e-6);
    }
  }
}

TEST(Flatten, SphericalCapMatchesTheScaledStereographicMap)
{
  // A cap of angular radius α on the unit sphere in polar coordinates (θ ≤ α). Its conformal map
  // to the plane with unit scale on the boundary is the stereographic projection scaled by
  // cos²(α/2): r(θ) = 2 cos²(α/2) tan(θ/2), so the boundary circle has radius sin α.
  const double alpha = 1.0;
  const int rings = 24, segments = 64;
  TriangleMesh cap;
  cap.vertices.resize(1 + rings * segments, 3);
  cap.vertices.row(0) << 0.0, 0.0, 1.0;
  for (int r = 1; r <= rings; ++r)
  {
    const double theta = alpha * r / rings;
    for (int s = 0; s < segments; ++s)
    {
      const double phi = 2.0 * pi * s / segments;
      cap.vertices.row(1 + (r - 1) * segments + s) << std::sin(theta) * std::cos(phi),
        std::sin(theta) * std::sin(phi), std::cos(theta);
    }
  }
  std::vector<Eigen::Vector3i> faces;
  for (int s = 0; s < segments; ++s)
  {
    faces.emplace_back(0, 1 + s, 1 + (s + 1) % segments);
  }
  for (int r = 1; r < rings; ++r)
  {
    for (int s = 0; s < segments; ++s)
    {
      const Index a = 1 + (r - 1) * segments + s, b = 1 + (r - 1) * segments + (s + 1) % segments;
      const Index c = a + segments, d = b + segments;
      faces.emplace_back(a, c, d);
      faces.emplace_back(a, d, b);
    }
  }
  cap.faces.resize(static_cast<Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
  {
    cap.faces.row(static_cast<Index>(f)) = faces[f].transpose();
  }
  const FlattenResult r = flattenPieces(cap);
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_LT(r.closingCorrection[0], 1e-3); // a conformal flattening closes by itself
  const Eigen::RowVector2d centre = r.layout.row(0);
  double worst = 0.0;
  for (int ring = 1; ring <= rings; ++ring)
  {
    const double theta = alpha * ring / rings;
    const double expected = 2.0 * std::pow(std::cos(alpha / 2.0), 2) * std::tan(theta / 2.0);
    for (int s = 0; s < segments; ++s)
    {
      const double radius = (r.layout.row(1 + (ring - 1) * segments + s) - centre).norm();
      worst = std::max(worst, std::abs(radius - expected) / std::sin(alpha));
    }
  }
  EXPECT_LT(worst, 5e-3); // discretization error at this resolution
  // Nearly conformal everywhere, shrunk inside (u < 0: a cap has more area than a flat disk with
  // its perimeter).
  EXPECT_LT(r.maxQuasiConformalDistortion, 1.1);
  EXPECT_LT(r.logConformalFactor[0], -0.1);
  EXPECT_NEAR(r.logConformalFactor[0], std::log(std::pow(std::cos(alpha / 2.0), 2)), 2e-2);
}

TEST(Flatten, SeveralPiecesAreLaidOutApart)
{
  const TriangleMesh a =
    makeSheet(6, 6, [](double s, double t) { return Eigen::Vector3d(s, t, s * t); });
  const TriangleMesh b =
    makeSheet(5, 8, [](double s, double t) { return Eigen::Vector3d(2 * s, t, 0.3 * s * s); });
  TriangleMesh both;
  both.vertices.resize(a.numberOfVertices() + b.numberOfVertices(), 3);
  both.vertices << a.vertices, b.vertices; // coincident positions do not matter: no merging
  both.faces.resize(a.numberOfFaces() + b.numberOfFaces(), 3);
  both.faces << a.faces, (b.faces.array() + a.numberOfVertices()).matrix();
  const FlattenResult r = flattenPieces(both);
  ASSERT_EQ(r.numberOfPieces, 2);
  EXPECT_EQ(r.flippedTriangles, 0);
  for (Index f = 0; f < both.numberOfFaces(); ++f)
  {
    EXPECT_EQ(r.patchId[f], f < a.numberOfFaces() ? 0 : 1);
  }
  const Eigen::RowVector2d loA = r.layout.topRows(a.numberOfVertices()).colwise().minCoeff();
  const Eigen::RowVector2d hiA = r.layout.topRows(a.numberOfVertices()).colwise().maxCoeff();
  const Eigen::RowVector2d loB = r.layout.bottomRows(b.numberOfVertices()).colwise().minCoeff();
  const Eigen::RowVector2d hiB = r.layout.bottomRows(b.numberOfVertices()).colwise().maxCoeff();
  const bool apart =
    hiA.x() < loB.x() || hiB.x() < loA.x() || hiA.y() < loB.y() || hiB.y() < loA.y();
  EXPECT_TRUE(apart);
}

TEST(Flatten, CutSphereFlattensWithoutFlips)
{
  const TriangleMesh sphere = perturbVertices(makeIcosphere(3), 0.005, 11);
  Eigen::VectorXd energy = Eigen::VectorXd::Zero(sphere.numberOfVertices());
  for (Index v = 0; v < sphere.numberOfVertices(); v += 37)
  {
    energy[v] = 1.0;
  }
  const SeamCutResult cut = cutAlongSeams(sphere, energy, Eigen::MatrixX3d());
  const FlattenResult r = flattenPieces(cut.mesh);
  EXPECT_EQ(r.numberOfPieces, cut.numberOfPieces);
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_TRUE(r.layout.allFinite());
  EXPECT_TRUE(std::isfinite(r.maxQuasiConformalDistortion));
}

TEST(Flatten, NonDisksAreRefusedByName)
{
  const TriangleMesh sphere = makeIcosphere(1);
  try
  {
    flattenPieces(sphere);
    FAIL() << "a closed sphere was accepted";
  }
  catch (const InvalidInputError& error)
  {
    EXPECT_NE(std::string(error.what()).find("piece 0"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("Euler characteristic 2"), std::string::npos);
  }
  const TriangleMesh cylinder = makeOpenCylinder(12, 3); // an annulus: two boundary loops
  EXPECT_THROW(flattenPieces(cylinder), InvalidInputError);
  FlattenOptions options;
  options.pieceMargin = -1.0;
  EXPECT_THROW(
    flattenPieces(
      makeSheet(2, 2, [](double s, double t) { return Eigen::Vector3d(s, t, 0); }), options),
    InvalidInputError);
}

TEST(Flatten, EmptyMeshGivesAnEmptyResult)
{
  const FlattenResult r = flattenPieces(TriangleMesh());
  EXPECT_EQ(r.numberOfPieces, 0);
  EXPECT_EQ(r.layout.rows(), 0);
}

namespace
{

/// Whether triangles (a0 a1 a2) and (b0 b1 b2) of the layout overlap with positive area (an edge
/// of one crosses an edge of the other properly, or one contains the other's centroid).
bool trianglesOverlap(
  const Eigen::MatrixX2d& layout, const Eigen::Vector3i& a, const Eigen::Vector3i& b)
{
  const auto cross =
    [](const Eigen::RowVector2d& o, const Eigen::RowVector2d& p, const Eigen::RowVector2d& q)
  { return (p.x() - o.x()) * (q.y() - o.y()) - (p.y() - o.y()) * (q.x() - o.x()); };
  const double eps = 1e-12;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      const Eigen::RowVector2d p = layout.row(a[i]), q = layout.row(a[(i + 1) % 3]);
      const Eigen::RowVector2d r = layout.row(b[j]), s = layout.row(b[(j + 1) % 3]);
      const double d1 = cross(p, q, r), d2 = cross(p, q, s), d3 = cross(r, s, p),
                   d4 = cross(r, s, q);
      if (((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) &&
        ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps)))
      {
        return true;
      }
    }
  }
  const auto inside = [&](const Eigen::Vector3i& t, const Eigen::RowVector2d& x)
  {
    const double c0 = cross(layout.row(t[0]), layout.row(t[1]), x);
    const double c1 = cross(layout.row(t[1]), layout.row(t[2]), x);
    const double c2 = cross(layout.row(t[2]), layout.row(t[0]), x);
    return (c0 > eps && c1 > eps && c2 > eps) || (c0 < -eps && c1 < -eps && c2 < -eps);
  };
  const Eigen::RowVector2d ca = (layout.row(a[0]) + layout.row(a[1]) + layout.row(a[2])) / 3.0;
  const Eigen::RowVector2d cb = (layout.row(b[0]) + layout.row(b[1]) + layout.row(b[2])) / 3.0;
  return inside(b, ca) || inside(a, cb);
}

/// A gently rising spiral ramp of 1.6 turns (radii 1 … 1.6, pitch 0.04 per radian): nearly
/// developable, so its flattening is close to its top view, which overlaps itself.
TriangleMesh makeSpiralRamp()
{
  return makeSheet(96, 4,
    [](double s, double t)
    {
      const double angle = 1.6 * 2.0 * pi * s, radius = 1.0 + 0.6 * t;
      return Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0.04 * angle);
    });
}

} // namespace

TEST(Flatten, OverlappingSpiralIsSplitIntoPiecesThatDoNotOverlap)
{
  const TriangleMesh ramp = makeSpiralRamp();
  FlattenOptions options;
  options.resolveOverlaps = false;
  const FlattenResult plain = flattenPieces(ramp, options);
  ASSERT_EQ(plain.numberOfPieces, 1);
  EXPECT_EQ(plain.overlappingPieces, 1);
  EXPECT_EQ(plain.flippedTriangles, 0);
  bool plainOverlaps = false; // the brute-force check below does see the overlap
  for (Index i = 0; i < ramp.numberOfFaces() && !plainOverlaps; ++i)
  {
    for (Index j = i + 1; j < ramp.numberOfFaces() && !plainOverlaps; ++j)
    {
      plainOverlaps = trianglesOverlap(
        plain.layout, ramp.faces.row(i).transpose(), ramp.faces.row(j).transpose());
    }
  }
  EXPECT_TRUE(plainOverlaps);

  const FlattenResult r = flattenPieces(ramp);
  EXPECT_GE(r.numberOfPieces, 2);
  EXPECT_EQ(r.overlappingPieces, 0);
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_GE(r.overlapSplits, 1);
  // The split duplicated vertices only: faces are the input's, copies sit at their originals.
  ASSERT_EQ(r.mesh.numberOfFaces(), ramp.numberOfFaces());
  for (Index f = 0; f < ramp.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(r.originalVertex[r.mesh.faces(f, c)], ramp.faces(f, c));
    }
  }
  for (Index w = 0; w < r.mesh.numberOfVertices(); ++w)
  {
    EXPECT_EQ(r.mesh.vertices.row(w), ramp.vertices.row(r.originalVertex[w]));
  }
  // Every piece is a disk, and no two of its triangles overlap in the layout (brute force).
  for (Index p = 0; p < r.numberOfPieces; ++p)
  {
    std::vector<Index> faces;
    for (Index f = 0; f < r.mesh.numberOfFaces(); ++f)
    {
      if (r.patchId[f] == p)
      {
        faces.push_back(f);
      }
    }
    for (size_t i = 0; i < faces.size(); ++i)
    {
      for (size_t j = i + 1; j < faces.size(); ++j)
      {
        const Eigen::Vector3i a = r.mesh.faces.row(faces[i]).transpose();
        const Eigen::Vector3i b = r.mesh.faces.row(faces[j]).transpose();
        ASSERT_FALSE(trianglesOverlap(r.layout, a, b))
          << "piece " << p << ": triangles " << faces[i] << " and " << faces[j] << " overlap";
      }
    }
  }
  // Nearly isometric still.
  EXPECT_LT(r.meanAbsLogConformalFactor, 0.01);
}

TEST(Flatten, LargePieceTakesTheLargeFactorizationPathAndStaysExact)
{
  // 240 × 240 quads: 57,121 vertices, over the size at which CHOLMOD (when built in) factorizes.
  const TriangleMesh sheet = makeSheet(240, 240,
    [](double s, double t) { return Eigen::Vector3d(3.0 * s, 2.0 * t + 0.1 * s * s, 0.0); });
  const FlattenResult r = flattenPieces(sheet);
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_LT(worstEdgeLengthError(sheet, r), 1e-8);
  EXPECT_LT(r.maxAbsLogConformalFactor, 1e-8);
}

#include "developability/Errors.h"
#include "developability/flatten/Flatten.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/cut/MeshCut.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/mesh/ProceduralMeshes.h"
#include "developability/cut/SeamCut.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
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

/// A cap of angular radius @p alpha on the unit sphere around +z: the pole (vertex 0), then
/// @p rings rings of @p segments vertices (ring r at polar angle α r / rings).
/// Plain BFF (step 5a off): the tests of the conformal map itself.
FlattenOptions withoutSlits()
{
  FlattenOptions options;
  options.distortionTolerance = 0.0;
  return options;
}

TriangleMesh makeSphericalCap(double alpha, int rings, int segments)
{
  TriangleMesh cap;  cap.vertices.resize(1 + rings * segments, 3);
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
  return cap;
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
  const TriangleMesh cap = makeSphericalCap(alpha, rings, segments);
  const FlattenResult r = flattenPieces(cap, withoutSlits());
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

namespace
{

/// Two sheets of one mesh, apart: a 6 × 6 saddle and a 5 × 8 parabolic sheet (its vertices after
/// the first's).
TriangleMesh firstSheet()
{
  return makeSheet(6, 6, [](double s, double t) { return Eigen::Vector3d(s, t, s * t); });
}
TriangleMesh secondSheet()
{
  return makeSheet(5, 8, [](double s, double t) { return Eigen::Vector3d(2 * s, t, 0.3 * s * s); });
}
TriangleMesh twoSheets()
{
  const TriangleMesh a = firstSheet();
  const TriangleMesh b = secondSheet();
  TriangleMesh both;
  both.vertices.resize(a.numberOfVertices() + b.numberOfVertices(), 3);
  both.vertices << a.vertices, b.vertices;
  both.faces.resize(a.numberOfFaces() + b.numberOfFaces(), 3);
  both.faces << a.faces, (b.faces.array() + a.numberOfVertices()).matrix();
  return both;
}

} // namespace

TEST(Flatten, SeveralPiecesAreLaidOutApart)
{
  const TriangleMesh a = firstSheet();
  const TriangleMesh b = secondSheet();
  const TriangleMesh both = twoSheets(); // coincident positions do not matter: no merging
  const FlattenResult r = flattenPieces(both, withoutSlits());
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
  // One tree through the punctures (every vertex of the sphere is curved beyond the default
  // threshold, which would cut it into many patches).
  SeamCutOptions cutOptions;
  cutOptions.cutMode = CutMode::Punctures;
  cutOptions.angleDefectThreshold = 0.05;
  const SeamCutResult cut = cutAlongSeams(sphere, energy, Eigen::MatrixX3d(), cutOptions);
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

TEST(Flatten, LongSpiralIsSplitAtEveryCrossingIntoDisksThatDoNotOverlap)
{
  // A ramp of 3.2 turns: its layout winds over itself three times, so a piece has several
  // crossing boundary segments at once, all split in one pass (each next path ending on the
  // boundary or on one before it, never crossing it).
  const TriangleMesh ramp = makeSheet(192, 4,
    [](double s, double t)
    {
      const double angle = 3.2 * 2.0 * pi * s, radius = 1.0 + 0.6 * t;
      return Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0.04 * angle);
    });
  FlattenOptions options;
  options.mergePieces = false;
  options.distortionTolerance = 0.0;
  const FlattenResult r = flattenPieces(ramp, options);
  // A piece winding a full turn of the (nearly flat) ramp overlaps itself: at least 4 pieces.
  EXPECT_GE(r.numberOfPieces, 4);
  EXPECT_EQ(r.overlapSplits, r.numberOfPieces - 1);
  EXPECT_EQ(r.overlappingPieces, 0);
  EXPECT_EQ(r.flippedTriangles, 0);
  // Every piece is a disk (valid, one boundary loop, Euler characteristic 1) and no two of its
  // triangles overlap in the layout (brute force).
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
    ASSERT_FALSE(faces.empty());
    std::vector<Index> localOf(static_cast<size_t>(r.mesh.numberOfVertices()), -1);
    Eigen::MatrixX3i localFaces(static_cast<Index>(faces.size()), 3);
    Index nLocal = 0;
    for (size_t i = 0; i < faces.size(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        Index& local = localOf[r.mesh.faces(faces[i], c)];
        if (local < 0)
        {
          local = nLocal++;
        }
        localFaces(static_cast<Index>(i), c) = local;
      }
    }
    const HalfedgeMesh piece(localFaces, nLocal);
    EXPECT_NO_THROW(piece.validate());
    EXPECT_EQ(piece.numberOfBoundaryLoops(), 1) << "piece " << p;
    EXPECT_EQ(piece.eulerCharacteristic(), 1) << "piece " << p;
    for (size_t i = 0; i < faces.size(); ++i)
    {
      for (size_t j = i + 1; j < faces.size(); ++j)
      {
        ASSERT_FALSE(trianglesOverlap(
          r.layout, r.mesh.faces.row(faces[i]).transpose(), r.mesh.faces.row(faces[j]).transpose()))
          << "piece " << p << ": triangles " << faces[i] << " and " << faces[j] << " overlap";
      }
    }
  }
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

namespace
{

/// A 10 × 8 planar grid with a slit of 8 interior edges cut from the middle of its bottom side
/// straight up into the sheet (Seam Cut's kind of crack: the slit's end is one vertex, every
/// other slit vertex is duplicated), with @p tipHeight raising the slit's end vertex out of the
/// plane (a cone point whose angle defect grows with the height).
struct SlitSheet
{
  TriangleMesh sheet; ///< uncut
  TriangleMesh cut;
  std::vector<Index> originalVertex; ///< per vertex of cut: its vertex of sheet
  Index tip = -1;                    ///< the slit's end, in sheet
};

SlitSheet makeSlitSheet(double tipHeight)
{
  SlitSheet s;
  const int nu = 10, nv = 10;
  s.sheet = makeSheet(nu, nv, [](double u, double v) { return Eigen::Vector3d(u, v, 0.0); });
  const Index column = 5;
  s.tip = 8 * (nu + 1) + column;
  s.sheet.vertices(s.tip, 2) = tipHeight;
  const HalfedgeMesh connectivity(s.sheet.faces, s.sheet.numberOfVertices());
  std::vector<char> slit(static_cast<size_t>(connectivity.numberOfEdges()), 0);
  for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
  {
    const Index a = connectivity.tail(2 * e), b = connectivity.head(2 * e);
    const bool vertical = std::abs(a - b) == nu + 1;
    if (vertical && a % (nu + 1) == column && std::max(a, b) <= s.tip)
    {
      slit[e] = 1;
    }
  }
  const EdgeCutResult cut = cutAlongEdges(s.sheet, connectivity, slit);
  s.cut = cut.mesh;
  s.originalVertex = cut.originalVertex;
  return s;
}

} // namespace

TEST(Flatten, SlitPlanarSheetIsGluedBackIntoTheUncutSheet)
{
  const SlitSheet s = makeSlitSheet(0.0);
  ASSERT_EQ(s.cut.numberOfVertices(), s.sheet.numberOfVertices() + 8); // 8 slit points doubled
  // Without gluing the slit stays open: more vertices, one piece.
  FlattenOptions open;
  open.glueCracks = false;
  const FlattenResult kept = flattenPieces(s.cut, open);
  EXPECT_EQ(kept.mesh.numberOfVertices(), s.cut.numberOfVertices());
  EXPECT_EQ(kept.gluedCrackEdges, 0);

  // Copies known by coordinates (default) or by ids: the same result, the uncut sheet.
  const FlattenResult byCoordinates = flattenPieces(s.cut);
  const FlattenResult byIds = flattenPieces(s.cut, FlattenOptions(), s.originalVertex);
  for (const FlattenResult* r : { &byCoordinates, &byIds })
  {
    EXPECT_EQ(r->gluedCrackEdges, 8);
    EXPECT_NEAR(r->gluedCrackLength, 0.8, 1e-12);
    EXPECT_EQ(r->numberOfPieces, 1);
    EXPECT_EQ(r->flippedTriangles, 0);
    ASSERT_EQ(r->mesh.numberOfVertices(), s.sheet.numberOfVertices());
    ASSERT_EQ(r->mesh.numberOfFaces(), s.sheet.numberOfFaces());
    const HalfedgeMesh glued(r->mesh.faces, r->mesh.numberOfVertices());
    EXPECT_NO_THROW(glued.validate());
    EXPECT_EQ(glued.numberOfBoundaryLoops(), 1);
    EXPECT_EQ(glued.eulerCharacteristic(), 1);
    // Each glued point is the smaller of its copies; faces are those of the uncut sheet.
    for (Index v = 0; v < r->mesh.numberOfVertices(); ++v)
    {
      EXPECT_EQ(s.originalVertex[r->originalVertex[v]], v);
      EXPECT_EQ(r->mesh.vertices.row(v), s.sheet.vertices.row(v));
    }
    for (Index f = 0; f < s.sheet.numberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_EQ(s.originalVertex[r->originalVertex[r->mesh.faces(f, c)]], s.sheet.faces(f, c));
      }
    }
    EXPECT_LT(worstEdgeLengthError(r->mesh, *r), 1e-9); // rigid
  }
  EXPECT_EQ(byCoordinates.layout, byIds.layout);
  EXPECT_THROW(flattenPieces(s.cut, FlattenOptions(), std::vector<Index>(3, 0)), InvalidInputError);
  FlattenOptions negative;
  negative.crackTolerance = -0.1;
  EXPECT_THROW(flattenPieces(s.cut, negative), InvalidInputError);
}

TEST(Flatten, CrackEndingAtAConePointStaysOpen)
{
  // Raised far, the slit's end is a cone point (the flattening must open the slit to take its
  // angle defect); raised a little, the sides still lie on each other and are glued.
  const auto defectAtTip = [](const SlitSheet& s)
  {
    const FaceGeometry geometry = computeFaceGeometry(s.sheet.vertices, s.sheet.faces);
    double angleSum = 0.0;
    for (Index f = 0; f < s.sheet.numberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        angleSum += s.sheet.faces(f, c) == s.tip ? geometry.angles(f, c) : 0.0;
      }
    }
    return 2.0 * pi - angleSum;
  };
  const SlitSheet cone = makeSlitSheet(0.1);
  EXPECT_GT(defectAtTip(cone), 0.3);
  const FlattenResult open = flattenPieces(cone.cut, withoutSlits());
  EXPECT_EQ(open.gluedCrackEdges, 0);
  EXPECT_EQ(open.mesh.numberOfVertices(), cone.cut.numberOfVertices());
  EXPECT_EQ(open.flippedTriangles, 0);

  const SlitSheet bump = makeSlitSheet(0.001);
  EXPECT_LT(defectAtTip(bump), 1e-3);
  const FlattenResult glued = flattenPieces(bump.cut);
  EXPECT_EQ(glued.gluedCrackEdges, 8);
  EXPECT_EQ(glued.flippedTriangles, 0);
  // A zero tolerance glues nothing that does not coincide exactly.
  FlattenOptions exact;
  exact.crackTolerance = 0.0;
  EXPECT_EQ(flattenPieces(bump.cut, exact).gluedCrackEdges, 0);
}

namespace
{

/// A 30 × 30 sheet on [0, 1]² with a Gaussian bump of height @p height beside the middle column,
/// slit from its bottom side up that column for @p slitEdges edges; the copies of each slit point
/// from the slit's end downwards (first: the left copy).
struct BumpSlitSheet
{
  TriangleMesh cut;
  std::vector<Index> originalVertex;
  std::vector<std::pair<Index, Index>> copies;
};

BumpSlitSheet makeBumpSlitSheet(double height, int slitEdges)
{
  const int n = 30, column = n / 2;
  const TriangleMesh sheet = makeSheet(n, n,
    [height](double u, double v)
    {
      const double r2 = (u - 0.62) * (u - 0.62) + (v - 0.45) * (v - 0.45);
      return Eigen::Vector3d(u, v, height * std::exp(-r2 / 0.01));
    });
  const HalfedgeMesh connectivity(sheet.faces, sheet.numberOfVertices());
  std::vector<char> slit(static_cast<size_t>(connectivity.numberOfEdges()), 0);
  const Index tip = static_cast<Index>(slitEdges * (n + 1) + column);
  for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
  {
    const Index a = connectivity.tail(2 * e), b = connectivity.head(2 * e);
    if (std::abs(a - b) == n + 1 && a % (n + 1) == column && std::max(a, b) <= tip)
    {
      slit[e] = 1;
    }
  }
  const EdgeCutResult cut = cutAlongEdges(sheet, connectivity, slit);
  BumpSlitSheet s{ cut.mesh, cut.originalVertex, {} };
  for (int row = slitEdges - 1; row >= 0; --row)
  {
    const Index point = static_cast<Index>(row * (n + 1) + column);
    std::vector<Index> both;
    for (Index v = 0; v < s.cut.numberOfVertices(); ++v)
    {
      if (s.originalVertex[v] == point)
      {
        both.push_back(v);
      }
    }
    EXPECT_EQ(both.size(), 2u);
    // Left: the copy whose faces lie at smaller x.
    double xFirst = 0.0;
    for (Index f = 0; f < s.cut.numberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (s.cut.faces(f, c) == both[0])
        {
          xFirst += s.cut.vertices.row(s.cut.faces(f, 0)).x() +
            s.cut.vertices.row(s.cut.faces(f, 1)).x() + s.cut.vertices.row(s.cut.faces(f, 2)).x() -
            3.0 * s.cut.vertices(both[0], 0);
        }
      }
    }
    s.copies.emplace_back(xFirst < 0.0 ? both[0] : both[1], xFirst < 0.0 ? both[1] : both[0]);
  }
  return s;
}

/// Crack gluing's rule applied on the whole piece, round by round: flatten the sheet with the
/// first k pairs of copies glued, glue the next pairs while their copies lie within
/// @p tolerance × the seam edge of each other in that layout, again until none. Returns k.
Index zipOnTheWholePiece(const BumpSlitSheet& s, double tolerance)
{
  FlattenOptions plain = withoutSlits();
  plain.glueCracks = false;
  plain.resolveOverlaps = false;
  plain.mergePieces = false;
  const Index tip = [&]
  {
    // The slit's end: the vertex of the first pair's seam edge that is not copied.
    const HalfedgeMesh connectivity(s.cut.faces, s.cut.numberOfVertices());
    for (Index h = 0; h < connectivity.numberOfHalfedges(); ++h)
    {
      if (connectivity.isBoundaryHalfedge(h) && connectivity.head(h) == s.copies[0].first)
      {
        return connectivity.tail(h);
      }
    }
    return Index(-1);
  }();
  EXPECT_GE(tip, 0);
  Index glued = 0;
  for (;;)
  {
    TriangleMesh current = s.cut;
    for (Index f = 0; f < current.numberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        for (Index k = 0; k < glued; ++k)
        {
          if (current.faces(f, c) == s.copies[k].second)
          {
            current.faces(f, c) = s.copies[k].first;
          }
        }
      }
    }
    const FlattenResult r = flattenPieces(current, plain);
    std::vector<Index> outputOf(static_cast<size_t>(current.numberOfVertices()), -1);
    for (Index v = 0; v < r.mesh.numberOfVertices(); ++v)
    {
      outputOf[r.originalVertex[v]] = v;
    }
    Index next = glued;
    while (next < static_cast<Index>(s.copies.size()))
    {
      const auto [left, right] = s.copies[next];
      const Index before = next == 0 ? tip : s.copies[next - 1].first;
      const double edge = (s.cut.vertices.row(left) - s.cut.vertices.row(before)).norm();
      const double gap = (r.layout.row(outputOf[left]) - r.layout.row(outputOf[right])).norm();
      if (gap > tolerance * edge)
      {
        break;
      }
      ++next;
    }
    if (next == glued)
    {
      return glued;
    }
    glued = next;
  }
}

} // namespace

TEST(Flatten, CracksAreZippedAsFarAsOnTheWholePiece)
{
  // Crack gluing decides each next pair on a patch around the crack's end, whose log scale it
  // re-solves after each gluing; the answer must be the whole piece's. A bump beside the slit
  // makes the answer depend on the log scale: the slit closes only part of the way.
  for (const double height : { 0.0, 0.08, 0.15 })
  {
    const BumpSlitSheet s = makeBumpSlitSheet(height, 20);
    FlattenOptions options = withoutSlits();
    options.resolveOverlaps = false;
    options.mergePieces = false;
    const Index expected = zipOnTheWholePiece(s, options.crackTolerance);
    const FlattenResult r = flattenPieces(s.cut, options, s.originalVertex);
    std::printf("bump %.2f: %d of 20 pairs glued on the whole piece, %d by crack gluing\n", height,
      static_cast<int>(expected), static_cast<int>(r.gluedCrackEdges));
    EXPECT_EQ(r.gluedCrackEdges, expected) << height;
    EXPECT_EQ(r.flippedTriangles, 0);
    if (height > 0.0)
    {
      EXPECT_GT(expected, 0);
      EXPECT_LT(expected, 20) << "the bump must stop the zipping part of the way";
    }
  }
}

TEST(Flatten, BoundaryModesKeepTheirBoundaryQuantity)
{
  // A saddle (not developable, no symmetry that would make the two modes agree).
  const TriangleMesh saddle = makeSheet(14, 10,
    [](double u, double v)
    { return Eigen::Vector3d(1.2 * u, v, 0.8 * (u - 0.4) * (v - 0.6) + 0.2 * u * u); });
  const HalfedgeMesh connectivity(saddle.faces, saddle.numberOfVertices());
  const FaceGeometry geometry = computeFaceGeometry(saddle.vertices, saddle.faces);
  std::vector<double> angleSum(static_cast<size_t>(saddle.numberOfVertices()), 0.0);
  for (Index f = 0; f < saddle.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      angleSum[saddle.faces(f, c)] += geometry.angles(f, c);
    }
  }
  // Boundary halfedges run clockwise: next (counter-clockwise) of a vertex is the tail of the
  // boundary halfedge into it, previous the head of the one out of it.
  std::vector<Index> next(static_cast<size_t>(saddle.numberOfVertices()), -1), previous = next;
  for (Index h = 0; h < connectivity.numberOfHalfedges(); ++h)
  {
    if (connectivity.isBoundaryHalfedge(h))
    {
      next[connectivity.head(h)] = connectivity.tail(h);
      previous[connectivity.tail(h)] = connectivity.head(h);
    }
  }
  // Target turning of BoundaryAngles: k + (2π − Σk) · dual length / Σ dual length.
  std::vector<double> target(static_cast<size_t>(saddle.numberOfVertices()), 0.0);
  double curvatureSum = 0.0, dualSum = 0.0;
  const auto distance3D = [&](Index a, Index b)
  { return (saddle.vertices.row(a) - saddle.vertices.row(b)).norm(); };
  for (Index v = 0; v < saddle.numberOfVertices(); ++v)
  {
    if (next[v] >= 0)
    {
      curvatureSum += pi - angleSum[v];
      dualSum += 0.5 * (distance3D(previous[v], v) + distance3D(v, next[v]));
    }
  }
  for (Index v = 0; v < saddle.numberOfVertices(); ++v)
  {
    if (next[v] >= 0)
    {
      const double dual = 0.5 * (distance3D(previous[v], v) + distance3D(v, next[v]));
      target[v] = pi - angleSum[v] + (2.0 * pi - curvatureSum) * dual / dualSum;
    }
  }
  const auto worstErrors = [&](const FlattenResult& r)
  {
    double worstLength = 0.0, worstTurn = 0.0;
    for (Index b = 0; b < saddle.numberOfVertices(); ++b)
    {
      if (next[b] < 0)
      {
        continue;
      }
      const Index a = previous[b], c = next[b];
      const Eigen::RowVector2d in = r.layout.row(b) - r.layout.row(a);
      const Eigen::RowVector2d out = r.layout.row(c) - r.layout.row(b);
      worstLength = std::max(worstLength, std::abs(out.norm() - distance3D(b, c)) / distance3D(b, c));
      const double turn = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
      worstTurn = std::max(worstTurn, std::abs(turn - target[b]));
    }
    return std::make_pair(worstLength, worstTurn);
  };
  FlattenOptions lengths = withoutSlits(), angles = withoutSlits();
  angles.boundaryMode = BoundaryMode::BoundaryAngles;
  const FlattenResult byLengths = flattenPieces(saddle, lengths);
  const FlattenResult byAngles = flattenPieces(saddle, angles);
  const auto [lengthErrorL, turnErrorL] = worstErrors(byLengths);
  const auto [lengthErrorA, turnErrorA] = worstErrors(byAngles);
  std::printf("saddle: lengths mode: length error %.2e, turn error %.2e; angles mode: %.2e, %.2e\n",
    lengthErrorL, turnErrorL, lengthErrorA, turnErrorA);
  EXPECT_LT(lengthErrorL, 1e-3); // up to the closing correction
  EXPECT_LT(turnErrorA, 1e-9);   // exact: closing changes lengths only
  EXPECT_EQ(byLengths.flippedTriangles, 0);
  EXPECT_EQ(byAngles.flippedTriangles, 0);
  // Each mode gives up what the other keeps.
  EXPECT_GT(lengthErrorA, 10.0 * lengthErrorL);
  EXPECT_GT(turnErrorL, 1e-3);
  FlattenOptions invalid;
  invalid.boundaryMode = static_cast<BoundaryMode>(7);
  EXPECT_THROW(flattenPieces(saddle, invalid), InvalidInputError);
}

TEST(Flatten, DevelopableConeUnrollsIsometricallyByAngles)
{
  const TriangleMesh cone = makeSheet(30, 8,
    [](double s, double t)
    {
      const double angle = 1.6 * pi * s, radius = 1.0 - 0.6 * t;
      return Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0.9 * t);
    });
  FlattenOptions angles;
  angles.boundaryMode = BoundaryMode::BoundaryAngles;
  const FlattenResult r = flattenPieces(cone, angles);
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_LT(worstEdgeLengthError(cone, r), 1e-6);
  EXPECT_LT(r.maxAbsLogConformalFactor, 1e-6);
}

TEST(Flatten, ResultIsTheSameForAnyNumberOfThreads)
{
  const TriangleMesh sphere = perturbVertices(makeIcosphere(3), 0.01, 5);
  Eigen::VectorXd energy = Eigen::VectorXd::Zero(sphere.numberOfVertices());
  for (Index v = 0; v < sphere.numberOfVertices(); v += 9)
  {
    energy[v] = 1.0;
  }
  const SeamCutResult cut = cutAlongSeams(sphere, energy, Eigen::MatrixX3d());
  // Four copies side by side: four input pieces to share among the threads.
  TriangleMesh pieces;
  const Index nV = cut.mesh.numberOfVertices(), nF = cut.mesh.numberOfFaces();
  pieces.vertices.resize(4 * nV, 3);
  pieces.faces.resize(4 * nF, 3);
  for (Index k = 0; k < 4; ++k)
  {
    pieces.vertices.middleRows(k * nV, nV) = cut.mesh.vertices;
    pieces.vertices.middleRows(k * nV, nV).col(0).array() += 3.0 * k;
    pieces.faces.middleRows(k * nF, nF) = (cut.mesh.faces.array() + k * nV).matrix();
  }
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const FlattenResult one = flattenPieces(pieces);
  omp_set_num_threads(2);
  const FlattenResult two = flattenPieces(pieces);
  omp_set_num_threads(threads);
  EXPECT_GE(one.numberOfPieces, 4);
  EXPECT_EQ(one.layout, two.layout);
  EXPECT_EQ(one.mesh.faces, two.mesh.faces);
  EXPECT_EQ(one.patchId, two.patchId);
  EXPECT_EQ(one.gluedCrackEdges, two.gluedCrackEdges);
  std::printf("cut icosphere: %d pieces in, %d out, %d crack edges glued\n", cut.numberOfPieces,
    one.numberOfPieces, one.gluedCrackEdges);
}

TEST(Flatten, DistortionSlitsRelieveACurvedPiece)
{
  // A spherical cap of angular radius 0.6 (Ω > 0 at every interior vertex) flattens with a mean
  // |log σ| of several percent as one disk; slits from its worst point to the boundary let BFF
  // open the angle the curvature lacks there: every slit lowers the mean, the piece stays one
  // disk (or is split where a slit makes it overlap), no triangle flips.
  const TriangleMesh cap = makeSphericalCap(0.6, 16, 48);
  FlattenOptions off;
  off.distortionTolerance = 0.0;
  const FlattenResult plain = flattenPieces(cap, off);
  EXPECT_EQ(plain.distortionSlits, 0);
  EXPECT_EQ(plain.numberOfPieces, 1);
  FlattenOptions slit;
  EXPECT_EQ(slit.distortionTolerance, 0.001); // the documented default
  const FlattenResult slitResult = flattenPieces(cap, slit);
  EXPECT_GT(slitResult.distortionSlits, 0);
  EXPECT_LE(slitResult.distortionSlits, slit.maximumDistortionSlits);
  EXPECT_LT(slitResult.meanAbsLogConformalFactor, 0.5 * plain.meanAbsLogConformalFactor);
  EXPECT_LT(slitResult.maxAbsLogConformalFactor, plain.maxAbsLogConformalFactor);
  EXPECT_EQ(slitResult.flippedTriangles, 0);
  EXPECT_EQ(slitResult.overlappingPieces, 0);
  EXPECT_EQ(slitResult.numberOfPieces, 1 + slitResult.overlapSplits);
  // The slits are seams: more vertices (copies along them), every face kept, copies in place.
  EXPECT_GT(slitResult.mesh.numberOfVertices(), cap.numberOfVertices());
  EXPECT_EQ(slitResult.mesh.numberOfFaces(), cap.numberOfFaces());
  for (Index v = 0; v < slitResult.mesh.numberOfVertices(); ++v)
  {
    EXPECT_EQ(slitResult.mesh.vertices.row(v), cap.vertices.row(slitResult.originalVertex[v]));
  }
  // A budget of one slit stops after one.
  slit.maximumDistortionSlits = 1;
  EXPECT_EQ(flattenPieces(cap, slit).distortionSlits, 1);
  // Bad options are refused.
  FlattenOptions bad;
  bad.distortionTolerance = -1.0;
  EXPECT_THROW(flattenPieces(cap, bad), InvalidInputError);
  bad = FlattenOptions();
  bad.maximumDistortionSlits = -1;
  EXPECT_THROW(flattenPieces(cap, bad), InvalidInputError);
}

TEST(Flatten, DistortionSlitsSpreadAlongACurvedBand)
{
  // A long band of the unit sphere (longitude −2 … 2, latitude −0.3 … 0.3): its curvature is the
  // same everywhere, so its flattening is about as bad all along the middle. The slits (cut in
  // rounds of 1, 3, 9, … per flattening, each next one of a round outside the region the ones
  // before it relieve) must spread along the band and relieve both halves: copies of vertices
  // beyond longitude ±0.8 on both sides.
  const TriangleMesh band = makeSheet(80, 12,
    [](double s, double t)
    {
      const double longitude = 4.0 * (s - 0.5), latitude = 0.6 * (t - 0.5);
      return Eigen::Vector3d(std::cos(longitude) * std::cos(latitude),
        std::sin(longitude) * std::cos(latitude), std::sin(latitude));
    });
  FlattenOptions off;
  off.distortionTolerance = 0.0;
  const FlattenResult plain = flattenPieces(band, off);
  const FlattenResult slit = flattenPieces(band, FlattenOptions());
  std::vector<int> copies(static_cast<size_t>(band.numberOfVertices()), 0);
  for (const Index v : slit.originalVertex)
  {
    ++copies[v];
  }
  const auto slitBeyond = [&](double side)
  {
    for (Index v = 0; v < band.numberOfVertices(); ++v)
    {
      const double longitude = std::atan2(band.vertices(v, 1), band.vertices(v, 0));
      if (copies[v] > 1 && side * longitude > 0.8)
      {
        return true;
      }
    }
    return false;
  };
  std::printf("curved band: %d slits, %d pieces, mean |log σ| %.5f -> %.5f\n",
    static_cast<int>(slit.distortionSlits), static_cast<int>(slit.numberOfPieces),
    plain.meanAbsLogConformalFactor, slit.meanAbsLogConformalFactor);
  EXPECT_GE(slit.distortionSlits, 3);
  EXPECT_TRUE(slitBeyond(-1.0));
  EXPECT_TRUE(slitBeyond(1.0));
  EXPECT_LT(slit.meanAbsLogConformalFactor, 0.5 * plain.meanAbsLogConformalFactor);
  EXPECT_EQ(slit.flippedTriangles, 0);
  EXPECT_EQ(slit.overlappingPieces, 0);
}

TEST(Flatten, DevelopablePiecesGetNoDistortionSlit)
{
  // The cylinder with a cone, cut along its crease by Seam Cut: both pieces are flat inside and
  // unroll isometrically, so there is nothing to slit.
  const TriangleMesh assembly = makeCylinderConeAssembly(32, 6, 5);
  const SeamCutResult cut =
    cutAlongSeams(assembly, Eigen::VectorXd::Zero(assembly.numberOfVertices()), Eigen::MatrixX3d());
  ASSERT_EQ(cut.numberOfPieces, 2);
  const FlattenResult r = flattenPieces(cut.mesh, FlattenOptions(), cut.originalVertex);
  EXPECT_EQ(r.distortionSlits, 0);
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_LT(r.meanAbsLogConformalFactor, 1e-9);
  EXPECT_LT(r.maxAbsLogConformalFactor, 1e-9);
}

TEST(Flatten, CracksAlongAFoldAreNotGlued)
{
  // A sheet folded along x = 0.5, slit from its edge y = 0 halfway along the fold line: unfolded,
  // the slit's two sides lie on each other, so crack gluing would zip it closed. Across a gentle
  // fold that is right; across a fold of 170° (N·N = cos 170° < −0.9) it would put a fold no
  // sheet can make inside the piece, so that crack stays open.
  const int n = 8;
  for (const double degrees : { 30.0, 170.0 })
  {
    const TriangleMesh sheet = makeFoldedSheet(n, degrees * pi / 180.0);
    const HalfedgeMesh connectivity(sheet.faces, sheet.numberOfVertices());
    std::vector<char> slit(static_cast<size_t>(connectivity.numberOfEdges()), 0);
    const auto vertex = [n](int i, int j) { return static_cast<Index>(j * (n + 1) + i); };
    for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
    {
      const Index a = connectivity.tail(2 * e), b = connectivity.head(2 * e);
      for (int j = 0; j < n / 2; ++j)
      {
        if ((a == vertex(n / 2, j) && b == vertex(n / 2, j + 1)) ||
          (b == vertex(n / 2, j) && a == vertex(n / 2, j + 1)))
        {
          slit[e] = 1;
        }
      }
    }
    const EdgeCutResult cut = cutAlongEdges(sheet, connectivity, slit);
    ASSERT_EQ(cut.mesh.numberOfVertices(), sheet.numberOfVertices() + n / 2);
    FlattenOptions options = withoutSlits();
    options.resolveOverlaps = false;
    const FlattenResult r = flattenPieces(cut.mesh, options, cut.originalVertex);
    EXPECT_EQ(r.flippedTriangles, 0) << degrees;
    if (degrees < 90.0)
    {
      EXPECT_EQ(r.gluedCrackEdges, n / 2) << "the gentle fold's crack is zipped closed";
    }
    else
    {
      EXPECT_EQ(r.gluedCrackEdges, 0) << "the sharp fold's crack stays open";
    }
  }
}

namespace
{

/// Every piece of @p r (by patchId) is a topological disk: one boundary loop and
/// V − E + F = 1 over its own vertices and edges.
void expectEveryPieceIsADisk(const FlattenResult& r)
{
  const HalfedgeMesh connectivity(r.mesh.faces, r.mesh.numberOfVertices());
  std::vector<Index> vertices(static_cast<size_t>(r.numberOfPieces), 0);
  std::vector<Index> edges(static_cast<size_t>(r.numberOfPieces), 0);
  std::vector<Index> faces(static_cast<size_t>(r.numberOfPieces), 0);
  std::vector<Index> boundaryEdges(static_cast<size_t>(r.numberOfPieces), 0);
  for (Index f = 0; f < r.mesh.numberOfFaces(); ++f)
  {
    ++faces[r.patchId[f]];
  }
  std::vector<Index> pieceOfVertex(static_cast<size_t>(r.mesh.numberOfVertices()), -1);
  for (Index f = 0; f < r.mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      pieceOfVertex[r.mesh.faces(f, c)] = r.patchId[f];
    }
  }
  for (const Index p : pieceOfVertex)
  {
    if (p >= 0)
    {
      ++vertices[p];
    }
  }
  for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
  {
    const Index p = pieceOfVertex[connectivity.tail(2 * e)];
    ++edges[p];
    boundaryEdges[p] += connectivity.isBoundaryEdge(e) ? 1 : 0;
  }
  for (Index p = 0; p < r.numberOfPieces; ++p)
  {
    EXPECT_EQ(vertices[p] - edges[p] + faces[p], 1) << "piece " << p;
    EXPECT_GT(boundaryEdges[p], 0) << "piece " << p;
  }
}

/// The faces of a cube of makeCube(n), each a piece of its own (cut along the cube's edges).
EdgeCutResult cubeFacesApart(int n)
{
  const TriangleMesh cube = makeCube(n);
  const FaceGeometry geometry = computeFaceGeometry(cube.vertices, cube.faces);
  const HalfedgeMesh connectivity(cube.faces, cube.numberOfVertices());
  std::vector<char> cubeEdge(static_cast<size_t>(connectivity.numberOfEdges()), 0);
  for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
  {
    cubeEdge[e] = geometry.normals.row(connectivity.face(2 * e))
                      .dot(geometry.normals.row(connectivity.face(2 * e + 1))) < 0.5;
  }
  return cutAlongEdges(cube, connectivity, cubeEdge);
}

} // namespace

TEST(Flatten, CubeFacesMergeIntoANet)
{
  // Six flat squares that meet along the cube's edges: along an edge their layouts fit (the
  // angles at its inner points add up to 2π), at the corners they do not (3π/2), so piece
  // merging joins them along whole cube edges, five times, into one net of the cube, isometric
  // and without overlap. Each merge welds the n + 1 points of one cube edge.
  const int n = 4;
  const EdgeCutResult apart = cubeFacesApart(n);
  ASSERT_EQ(apart.mesh.numberOfVertices(), 6 * (n + 1) * (n + 1));
  const FlattenResult r = flattenPieces(apart.mesh, FlattenOptions(), apart.originalVertex);
  EXPECT_EQ(r.numberOfPieces, 1);
  EXPECT_EQ(r.mergedPieces, 5);
  EXPECT_EQ(r.mesh.numberOfVertices(), 6 * (n + 1) * (n + 1) - 5 * (n + 1));
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_EQ(r.overlappingPieces, 0);
  EXPECT_LT(worstEdgeLengthError(r.mesh, r), 1e-9);
  expectEveryPieceIsADisk(r);
  // Welded points are copies of one cube point.
  for (Index v = 0; v < r.mesh.numberOfVertices(); ++v)
  {
    EXPECT_EQ(r.mesh.vertices.row(v), apart.mesh.vertices.row(r.originalVertex[v]));
  }

  // Off: the six squares stay apart.
  FlattenOptions separate;
  separate.mergePieces = false;
  const FlattenResult kept = flattenPieces(apart.mesh, separate, apart.originalVertex);
  EXPECT_EQ(kept.numberOfPieces, 6);
  EXPECT_EQ(kept.mergedPieces, 0);
  EXPECT_EQ(kept.mesh.numberOfVertices(), apart.mesh.numberOfVertices());
}

TEST(Flatten, CreasedAssemblyIsJoinedAlongOneCreaseEdgeOnly)
{
  // The cylinder and the cone meet at a crease whose points are curved (their layout angles add
  // up to less than 2π): joining along more than one crease edge would bend the pattern, so the
  // two pieces are joined along exactly one edge, and stay isometric.
  const TriangleMesh assembly = makeCylinderConeAssembly(32, 6, 5);
  const SeamCutResult cut =
    cutAlongSeams(assembly, Eigen::VectorXd::Zero(assembly.numberOfVertices()), Eigen::MatrixX3d());
  ASSERT_EQ(cut.numberOfPieces, 2);
  const FlattenResult r = flattenPieces(cut.mesh, FlattenOptions(), cut.originalVertex);
  EXPECT_EQ(r.numberOfPieces, 1);
  EXPECT_EQ(r.mergedPieces, 1);
  EXPECT_EQ(r.gluedCrackEdges, 0);
  EXPECT_EQ(r.mesh.numberOfVertices(), cut.mesh.numberOfVertices() - 2);
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_EQ(r.overlappingPieces, 0);
  EXPECT_LT(r.maxAbsLogConformalFactor, 1e-9);
  expectEveryPieceIsADisk(r);
}

TEST(Flatten, MergingKeepsACurvedPatternFreeOfOverlapsAndFlips)
{
  // A bumpy sphere cut into many patches: the merges never flip a triangle, never make a piece
  // overlap itself and keep every piece a disk; the rigid stage leaves the distortion where it
  // was, the second stage keeps it within its budget.
  const TriangleMesh sphere = perturbVertices(makeIcosphere(3), 0.005, 11);
  const SeamCutResult cut = cutAlongSeams(
    sphere, Eigen::VectorXd::Zero(sphere.numberOfVertices()), Eigen::MatrixX3d());
  ASSERT_GT(cut.numberOfPieces, 2);
  FlattenOptions separate;
  separate.mergePieces = false;
  const FlattenResult before = flattenPieces(cut.mesh, separate, cut.originalVertex);
  FlattenOptions rigidOnly;
  rigidOnly.mergeDistortionBudget = 0.0;
  const FlattenResult rigid = flattenPieces(cut.mesh, rigidOnly, cut.originalVertex);
  const FlattenResult r = flattenPieces(cut.mesh, FlattenOptions(), cut.originalVertex);
  for (const FlattenResult* merged : { &rigid, &r })
  {
    EXPECT_GT(merged->mergedPieces, 0);
    EXPECT_EQ(merged->numberOfPieces, before.numberOfPieces - merged->mergedPieces);
    EXPECT_EQ(merged->flippedTriangles, 0);
    EXPECT_EQ(merged->overlappingPieces, 0);
    expectEveryPieceIsADisk(*merged);
  }
  EXPECT_LE(rigid.maxQuasiConformalDistortion,
    std::max(before.maxQuasiConformalDistortion, std::exp(2.0 * FlattenOptions().distortionTolerance)) *
      (1.0 + 1e-12));
  EXPECT_LE(rigid.meanAbsLogConformalFactor, before.meanAbsLogConformalFactor + 1e-3);
  EXPECT_LE(r.numberOfPieces, rigid.numberOfPieces);
  EXPECT_LE(r.meanAbsLogConformalFactor, FlattenOptions().mergeDistortionBudget);
  std::printf("bumpy sphere: %d pieces cut, %d flattened without merging, %d merged rigidly into "
              "%d, %d in all into %d; mean |log σ| %.5f -> %.5f -> %.5f, max QC %.4f -> %.4f -> "
              "%.4f\n",
    static_cast<int>(cut.numberOfPieces), static_cast<int>(before.numberOfPieces),
    static_cast<int>(rigid.mergedPieces), static_cast<int>(rigid.numberOfPieces),
    static_cast<int>(r.mergedPieces), static_cast<int>(r.numberOfPieces),
    before.meanAbsLogConformalFactor, rigid.meanAbsLogConformalFactor,
    r.meanAbsLogConformalFactor, before.maxQuasiConformalDistortion,
    rigid.maxQuasiConformalDistortion, r.maxQuasiConformalDistortion);
}

TEST(Flatten, PiecesAreNotJoinedAcrossAFold)
{
  // A sheet folded along x = 0.5 and cut apart along the fold: unfolded, the two halves fit
  // along the whole fold line. Across a gentle fold they are joined back into the sheet; across
  // a fold of 170° (N·N < −0.9) the joined piece would hold a fold no sheet can make, so they
  // stay apart.
  const int n = 8;
  for (const double degrees : { 30.0, 170.0 })
  {
    const TriangleMesh sheet = makeFoldedSheet(n, degrees * pi / 180.0);
    const HalfedgeMesh connectivity(sheet.faces, sheet.numberOfVertices());
    std::vector<char> fold(static_cast<size_t>(connectivity.numberOfEdges()), 0);
    for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
    {
      const Index a = connectivity.tail(2 * e), b = connectivity.head(2 * e);
      fold[e] = a % (n + 1) == n / 2 && b % (n + 1) == n / 2;
    }
    const EdgeCutResult cut = cutAlongEdges(sheet, connectivity, fold);
    ASSERT_EQ(cut.mesh.numberOfVertices(), sheet.numberOfVertices() + n + 1);
    const FlattenResult r = flattenPieces(cut.mesh, FlattenOptions(), cut.originalVertex);
    EXPECT_EQ(r.flippedTriangles, 0) << degrees;
    EXPECT_LT(worstEdgeLengthError(r.mesh, r), 1e-9) << degrees;
    if (degrees < 90.0)
    {
      EXPECT_EQ(r.numberOfPieces, 1) << "the gentle fold's seam is joined";
      EXPECT_EQ(r.mesh.numberOfVertices(), sheet.numberOfVertices());
    }
    else
    {
      EXPECT_EQ(r.numberOfPieces, 2) << "the sharp fold's seam stays open";
      EXPECT_EQ(r.mergedPieces, 0);
    }
  }
}

TEST(Flatten, SmallPieceOnACurvedSeamIsFlattenedAgainWithItsNeighbour)
{
  // A saddle sheet with a small corner piece cut off along a path through saddle points: no run
  // of the seam fits rigidly (the layouts' angles overlap at its points), so the first stage
  // leaves two pieces; the second welds the small piece along the whole seam and flattens the
  // union again, which stays within mergeDistortionBudget.
  const int n = 24; // the small piece: 2 × 2 cells, under 1 % of the sheet
  const TriangleMesh sheet = makeSheet(
    n, n, [](double s, double t) { return Eigen::Vector3d(s, t, 0.15 * (s * s - t * t)); });
  const HalfedgeMesh connectivity(sheet.faces, sheet.numberOfVertices());
  const auto inCorner = [&](Index f)
  {
    const Eigen::RowVector3d centre = (sheet.vertices.row(sheet.faces(f, 0)) +
      sheet.vertices.row(sheet.faces(f, 1)) + sheet.vertices.row(sheet.faces(f, 2))) / 3.0;
    return centre.x() > 0.5 && centre.x() < 0.5 + 2.0 / n && centre.y() < 2.0 / n;
  };
  std::vector<char> seam(static_cast<size_t>(connectivity.numberOfEdges()), 0);
  for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
  {
    seam[e] = !connectivity.isBoundaryEdge(e) &&
      inCorner(connectivity.face(2 * e)) != inCorner(connectivity.face(2 * e + 1));
  }
  const EdgeCutResult cut = cutAlongEdges(sheet, connectivity, seam);
  FlattenOptions options; // the merging alone: no distortion slits, no overlap splits
  options.distortionTolerance = 0.0;
  options.resolveOverlaps = false;
  FlattenOptions rigidOnly = options;
  rigidOnly.mergeDistortionBudget = 0.0;
  const FlattenResult first = flattenPieces(cut.mesh, rigidOnly, cut.originalVertex);
  ASSERT_EQ(first.numberOfPieces, 2) << "the seam fits rigidly after all";
  EXPECT_EQ(first.mergedPieces, 0);
  const FlattenResult r = flattenPieces(cut.mesh, options, cut.originalVertex);
  EXPECT_EQ(r.numberOfPieces, 1);
  EXPECT_EQ(r.mergedPieces, 1);
  EXPECT_EQ(r.mesh.numberOfVertices(), sheet.numberOfVertices());
  EXPECT_EQ(r.flippedTriangles, 0);
  EXPECT_EQ(r.overlappingPieces, 0);
  EXPECT_LE(r.meanAbsLogConformalFactor, FlattenOptions().mergeDistortionBudget);
  expectEveryPieceIsADisk(r);
  FlattenOptions bad;
  bad.mergeDistortionBudget = -1.0;
  EXPECT_THROW(flattenPieces(cut.mesh, bad, cut.originalVertex), InvalidInputError);
}

TEST(Flatten, HalvesOfAGentleSaddleAreFlattenedAgainAsOneWithinTheBudget)
{
  // A saddle sheet cut into two equal halves along x = 0.5: the halves' layout angles overlap
  // along the seam (angle sums over 2π), so no run fits rigidly. The second stage takes pieces of
  // any size: on a gentle saddle the union flattens within mergeDistortionBudget and is kept; on
  // a steep one it does not and the halves stay apart.
  const int n = 12;
  for (const double amplitude : { 0.05, 0.6 })
  {
    const TriangleMesh sheet = makeSheet(n, n,
      [&](double s, double t) { return Eigen::Vector3d(s, t, amplitude * (s * s - t * t)); });
    const HalfedgeMesh connectivity(sheet.faces, sheet.numberOfVertices());
    const auto leftHalf = [&](Index f)
    {
      return (sheet.vertices(sheet.faces(f, 0), 0) + sheet.vertices(sheet.faces(f, 1), 0) +
        sheet.vertices(sheet.faces(f, 2), 0)) / 3.0 < 0.5;
    };
    std::vector<char> seam(static_cast<size_t>(connectivity.numberOfEdges()), 0);
    for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
    {
      seam[e] = !connectivity.isBoundaryEdge(e) &&
        leftHalf(connectivity.face(2 * e)) != leftHalf(connectivity.face(2 * e + 1));
    }
    const EdgeCutResult cut = cutAlongEdges(sheet, connectivity, seam);
    ASSERT_EQ(cut.mesh.numberOfVertices(), sheet.numberOfVertices() + n + 1);
    FlattenOptions options; // the merging alone: no distortion slits, no overlap splits
    options.distortionTolerance = 0.0;
    options.resolveOverlaps = false;
    FlattenOptions rigidOnly = options;
    rigidOnly.mergeDistortionBudget = 0.0;
    const FlattenResult first = flattenPieces(cut.mesh, rigidOnly, cut.originalVertex);
    ASSERT_EQ(first.numberOfPieces, 2) << amplitude << ": the seam fits rigidly after all";
    const FlattenResult r = flattenPieces(cut.mesh, options, cut.originalVertex);
    EXPECT_EQ(r.flippedTriangles, 0) << amplitude;
    EXPECT_EQ(r.overlappingPieces, 0) << amplitude;
    expectEveryPieceIsADisk(r);
    if (amplitude < 0.1)
    {
      EXPECT_EQ(r.numberOfPieces, 1) << amplitude;
      EXPECT_EQ(r.mesh.numberOfVertices(), sheet.numberOfVertices()) << amplitude;
      EXPECT_LE(r.meanAbsLogConformalFactor, options.mergeDistortionBudget) << amplitude;
    }
    else
    {
      EXPECT_EQ(r.numberOfPieces, 2) << amplitude << ": the union is beyond the budget";
      EXPECT_EQ(r.mergedPieces, 0) << amplitude;
    }
  }
}

// Abort: polled between the stages, before every piece and every split; an abort request throws
// OperationAborted whenever it comes, and without one the progress advances to the end.
TEST(Flatten, AbortIsPolledThroughoutAndThrows)
{
  const TriangleMesh both = twoSheets();
  int polls = 0;
  double last = 0.0;
  Progress counting;
  counting.shouldAbort = [&polls]() { return ++polls < 0; };
  counting.report = [&last](double f) { last = f; };
  const FlattenResult whole = flattenPieces(both, withoutSlits(), {}, counting);
  EXPECT_EQ(whole.numberOfPieces, 2);
  // Four polls between the stages, and more before the pieces and splits the calling thread
  // takes (how many depends on the threads).
  EXPECT_GE(polls, 4);
  EXPECT_NEAR(last, 0.9, 1e-12);
  for (int stopAt = 1; stopAt <= 4; ++stopAt)
  {
    int seen = 0;
    Progress stopping;
    stopping.shouldAbort = [&seen, stopAt]() { return ++seen >= stopAt; };
    EXPECT_THROW(flattenPieces(both, withoutSlits(), {}, stopping), OperationAborted) << "poll " << stopAt;
  }
}

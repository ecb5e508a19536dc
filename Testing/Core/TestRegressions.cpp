/// @file TestRegressions.cpp
/// Regression tests of bugs found by the sanitizer build, the fuzz target (Testing/Fuzz) and the
/// bad-input corpus (Testing/BadInput): each test names the finding and reproduces its input.

#include "developability/flow/DevelopabilityFlow.h"
#include "developability/Errors.h"
#include "developability/flatten/Flatten.h"
#include "developability/mesh/ProceduralMeshes.h"
#include "developability/mesh/TriangleMesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using namespace developability;

// Bad-input corpus: mergeCoincidentVertices ordered the vertices with a plain < on coordinates,
// which is no strict weak ordering when some are NaN; std::sort then left coincident points apart,
// so they were not merged and the NaN input was reported with spurious non-manifold vertices.
TEST(Regressions, MergeCoincidentVerticesWithNaNCoordinates)
{
  // An icosphere whose every vertex is duplicated (as a reader splits points at texture seams),
  // the second copies used by the odd faces, plus NaN vertices in between.
  const TriangleMesh sphere = makeIcosphere(1);
  const Index nV = sphere.numberOfVertices();
  const Index nNaN = 20;
  TriangleMesh split;
  split.vertices.resize(2 * nV + nNaN, 3);
  split.vertices.topRows(nV) = sphere.vertices;
  split.vertices.middleRows(nV, nV) = sphere.vertices;
  for (Index k = 0; k < nNaN; ++k)
  {
    split.vertices.row(2 * nV + k) << k, std::numeric_limits<double>::quiet_NaN(), -k;
  }
  split.faces = sphere.faces;
  for (Index f = 1; f < split.faces.rows(); f += 2)
  {
    split.faces.row(f).array() += nV;
  }

  const VertexMergeResult merged = mergeCoincidentVertices(split);
  EXPECT_EQ(merged.mergedVertices, nV); // every second copy merged, no NaN vertex merged
  EXPECT_EQ(merged.mesh.numberOfVertices(), nV + nNaN);
  EXPECT_EQ(merged.mesh.faces, sphere.faces);
  const MeshValidationReport report = validateTriangleMesh(merged.mesh);
  EXPECT_EQ(report.nonFiniteVertices, nNaN);
  EXPECT_EQ(report.nonManifoldVertices, 0);
  EXPECT_EQ(report.unreferencedVertices, nNaN);
  EXPECT_EQ(report.describe(), "20 vertices with NaN/Inf coordinates");
}

// Bad-input corpus: an out-of-range face index reached the user as "mergeCoincidentVertices: face
// index out of range" (the filters merge before they validate), without the count; now "invalid
// triangle mesh: N face indices out of range", as validation says it.
TEST(Regressions, MergeCoincidentVerticesCountsOutOfRangeIndices)
{
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 1, 3, 6; // vertex 6 of 4 (the corpus' out_of_range_index.obj)
  try
  {
    mergeCoincidentVertices(mesh);
    FAIL() << "no InvalidInputError";
  }
  catch (const InvalidInputError& error)
  {
    EXPECT_STREQ(error.what(), "invalid triangle mesh: 1 face index out of range");
  }
  mesh.faces(0, 0) = -1;
  EXPECT_THROW(
    {
      try
      {
        mergeCoincidentVertices(mesh);
      }
      catch (const InvalidInputError& error)
      {
        EXPECT_STREQ(error.what(), "invalid triangle mesh: 2 face indices out of range");
        throw;
      }
    },
    InvalidInputError);
}

// Fuzzing (crash-2c8d66e2…): isolated vertices far away (|x| ~ 1e208) set the flow's
// normalization, so the surface shrank to nothing (and the box diagonal overflowed): NaN output
// positions. Now the normalization uses the referenced vertices only and isolated vertices keep
// their input positions.
TEST(Regressions, FlowIgnoresFarIsolatedVertices)
{
  const TriangleMesh sphere = perturbVertices(makeIcosphere(1), 0.05, 3);
  TriangleMesh withIsolated = sphere;
  const Index nV = sphere.numberOfVertices();
  withIsolated.vertices.conservativeResize(nV + 3, 3);
  withIsolated.vertices.row(nV) << -3.1503567793695027e+208, 3.1e-322, -2.579690800525393e+158;
  withIsolated.vertices.row(nV + 1) << 5.964208835435795e-212, 1e300, -1e300;
  withIsolated.vertices.row(nV + 2) << 0.25, 0.5, 0.75;

  DevelopabilityFlowOptions options;
  options.maximumIterations = 3;
  options.subdivisionLevels = 1;
  const DevelopabilityFlowResult reference = runDevelopabilityFlow(sphere, options);
  const DevelopabilityFlowResult result = runDevelopabilityFlow(withIsolated, options);
  ASSERT_TRUE(result.mesh.vertices.allFinite());
  ASSERT_TRUE(std::isfinite(result.totalEnergy));
  ASSERT_EQ(result.mesh.numberOfFaces(), reference.mesh.numberOfFaces());
  // Output vertices: the reference's, then the isolated ones, unchanged (subdivision appends its
  // new vertices after the input's, so compare by origin).
  Index isolatedSeen = 0;
  Index surface = 0;
  for (Index v = 0; v < result.mesh.numberOfVertices(); ++v)
  {
    const Index origin = result.vertexOrigin[v];
    if (origin >= nV)
    {
      EXPECT_EQ(result.mesh.vertices.row(v), withIsolated.vertices.row(origin));
      ++isolatedSeen;
    }
    else
    {
      EXPECT_LT((result.mesh.vertices.row(v) - reference.mesh.vertices.row(surface)).norm(), 1e-9);
      ++surface;
    }
  }
  EXPECT_EQ(isolatedSeen, 3);
  EXPECT_NEAR(result.totalEnergy, reference.totalEnergy, 1e-9 * reference.totalEnergy);
}

// Fuzzing: triangles so large (or small) that their normals and areas, fourth powers of the edge
// lengths, overflow (underflow) passed validation and gave wrong energies; they are refused now,
// naming the problem, and large scales within the range give the unscaled result.
TEST(Regressions, OutOfScaleTrianglesAreRefused)
{
  // Perturbed: on the exactly symmetric icosphere the first steps depend on rounding.
  const TriangleMesh mesh = perturbVertices(makeIcosphere(1), 0.05, 3);
  DevelopabilityFlowOptions options;
  options.maximumIterations = 2;
  options.subdivisionLevels = 0;
  const DevelopabilityFlowResult reference = runDevelopabilityFlow(mesh, options);
  for (const double scale : { 1e70, 1e-70 })
  {
    TriangleMesh scaled = mesh;
    scaled.vertices *= scale;
    const DevelopabilityFlowResult result = runDevelopabilityFlow(scaled, options);
    ASSERT_TRUE(result.mesh.vertices.allFinite());
    EXPECT_LT((result.mesh.vertices / scale - reference.mesh.vertices).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_NEAR(result.totalEnergy, reference.totalEnergy, 1e-9 * reference.totalEnergy);
  }
  for (const double scale : { 1e152, 1e-80 })
  {
    TriangleMesh scaled = mesh;
    scaled.vertices *= scale;
    const MeshValidationReport report = validateTriangleMesh(scaled);
    EXPECT_EQ(report.outOfScaleFaces, mesh.numberOfFaces());
    EXPECT_EQ(report.zeroAreaFaces, 0);
    EXPECT_EQ(report.describe(),
      "80 triangles with edges outside 1e-75 ... 1e75 (beyond double precision; rescale the mesh)");
    EXPECT_THROW(runDevelopabilityFlow(scaled, options), InvalidInputError);
  }
}

// Fuzzing (crash-30ebcf21…): one triangle with coordinates from 1e-311 to 2.6e151 passed
// validation, and the flow then refused it; it is refused by validation now, with the flow's
// InvalidInputError naming the scale.
TEST(Regressions, TriangleSpanningTwoHundredOrdersOfMagnitude)
{
  TriangleMesh mesh;
  mesh.vertices.resize(3, 3);
  mesh.vertices << 7.227851123515007e-275, 2.1750956150526e-311, 0.0, //
    0.0, -6.633924127087162e+90, 2.26109038232968e-36,                //
    1.0099548945943037e-211, 2.567364783946231e+151, 2.5673651826636406e+151;
  mesh.faces.resize(1, 3);
  mesh.faces << 0, 1, 2;
  const MeshValidationReport report = validateTriangleMesh(mesh);
  EXPECT_EQ(report.outOfScaleFaces, 1);
  EXPECT_FALSE(report.isValid());
  DevelopabilityFlowOptions options;
  options.maximumIterations = 3;
  try
  {
    runDevelopabilityFlow(mesh, options);
    FAIL() << "no InvalidInputError";
  }
  catch (const InvalidInputError& error)
  {
    EXPECT_NE(std::string(error.what()).find("rescale the mesh"), std::string::npos)
      << error.what();
  }
}

// Near-degenerate triangles push the cotan Laplacian toward singularity; Flatten then
// either reports a SolverError or returns a finite layout — never NaN. Thinner triangles than
// validation's zero-area tolerance are refused before any solve.
TEST(Regressions, FlattenOfNearlyDegenerateDisksIsFiniteOrReported)
{
  int solved = 0;
  int refused = 0;
  for (const double height : { 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14, 1e-30, 1e-100, 1e-300 })
  {
    SCOPED_TRACE("height " + std::to_string(height));
    TriangleMesh mesh = makeFoldedSheet(6, 0.0); // a flat square sheet, a disk
    // Squash every interior vertex of the middle row onto the line of its neighbours' row.
    mesh.vertices.col(2).setZero();
    for (Index v = 0; v < mesh.numberOfVertices(); ++v)
    {
      const double y = mesh.vertices(v, 1);
      const double x = mesh.vertices(v, 0);
      if (x > 1e-9 && x < 1.0 - 1e-9 && y > 1e-9 && y < 1.0 - 1e-9)
      {
        mesh.vertices(v, 2) = height * ((v % 3) - 1.0);
        mesh.vertices(v, 1) = std::round(y * 5.0) / 5.0 + height;
      }
    }
    const MeshValidationReport report = validateTriangleMesh(mesh);
    if (!report.isValid())
    {
      EXPECT_GT(report.zeroAreaFaces, 0) << report.describe();
      ++refused;
      continue;
    }
    try
    {
      const FlattenResult r = flattenPieces(mesh);
      EXPECT_TRUE(r.layout.allFinite());
      EXPECT_TRUE(r.logConformalFactor.allFinite());
      ++solved;
    }
    catch (const SolverError& error)
    {
      EXPECT_NE(std::string(error.what()).find("Flatten"), std::string::npos) << error.what();
    }
    catch (const InvalidInputError&)
    {
    }
    catch (const TopologyError&)
    {
    }
  }
  EXPECT_GE(solved, 2);  // the thin but valid ones reach the solves
  EXPECT_GE(refused, 3); // 1e-30 and thinner: zero area to validation
}

// Fuzz target: a triangle and its reverse passed validation (each edge has two consistently
// oriented faces), and the flow with a subdivision level then failed inside with "HalfedgeMesh:
// non-manifold edge ... has 4 faces" (the midpoint edges of the two faces coincide). Validation
// now refuses doubly covered triangles, so every entry point says so up front.
TEST(Regressions, DoublyCoveredTriangleIsRefusedBeforeSubdivision)
{
  TriangleMesh mesh;
  mesh.vertices.resize(3, 3);
  mesh.vertices << 0, 0.4375, 2.625, 1, 1.25, -1, 0, 0, 0.1875;
  mesh.faces.resize(2, 3);
  mesh.faces << 0, 1, 2, 0, 2, 1;
  DevelopabilityFlowOptions options;
  options.maximumIterations = 3;
  options.subdivisionLevels = 1;
  try
  {
    runDevelopabilityFlow(mesh, options);
    FAIL() << "no TopologyError";
  }
  catch (const TopologyError& error)
  {
    EXPECT_EQ(std::string(error.what()),
      "invalid triangle mesh: 1 pair of triangles on the same three vertices (a doubly covered "
      "triangle)");
  }
  EXPECT_THROW(flattenPieces(mesh, FlattenOptions()), TopologyError);
}

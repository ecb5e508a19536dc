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

// Fuzz target: an optimizer step (IntrinsicMaxWidth, three iterations, remeshing on) squashed a
// triangle flat, and the remeshing that followed refused its input ("invalid triangle mesh: 1
// degenerate (zero-area) triangle"), so the flow failed on a valid mesh. Remeshing now takes
// zero-area triangles (repairing those it can) and the flow ends normally with finite results.
TEST(Regressions, RemeshingTakesATriangleTheOptimizerSquashedFlat)
{
  TriangleMesh mesh;
  mesh.vertices.resize(36, 3);
  mesh.vertices <<
    -0x1.fc494209f4ecfp-1, -0x1.6561d31d8e57bp-6, 0x1.11a45100bcb91p-2,
    -0x1.360710158a17ap-1, -0x1.42e9bd2a38ac4p-8, 0x1.054b35287791ap-3,
    -0x1.744e1d9f5067cp-3, -0x1.d1b9daf794491p-9, 0x1.8b1b6218b7d3fp-5,
    0x1.7976658141152p-3, 0x1.93a891afa823fp-9, -0x1.239765ec1eca4p-7,
    0x1.2ea8991559c38p-1, -0x1.0ed4f24f234fep-5, 0x1.c34e6fc5f2ce5p-5,
    0x1.e7a115b1e044cp-1, -0x1.2f82fba277312p-6, 0x1.a61bcbe1a01c4p-3,
    -0x1.eaefc2af024bcp-1, 0x1.9bdfdeb02b3c1p-2, 0x1.0964b818b4797p-2,
    -0x1.1f81af7ccfbb4p-1, 0x1.b27b7828e5aebp-2, 0x1.3673f05539b9p-4,
    -0x1.ac6d9c9217e26p-3, 0x1.90d470002030ap-2, -0x1.953b7eb9a2312p-6,
    0x1.3673f05539b9p-4, -0x1.ac6c9d9217e26p-3, 0x1.90d470002030ap-2,
    -0x1.953b7eb9a2312p-6, 0x1.b57adf6bba8a4p-3, 0x1.883eb0f3eea52p-2,
    0x1.85902dfcabcep+42, 0x1.3f63bf9c4bc65p-1, 0x1.a97ebcb743086p-2,
    0x1.0ff73128466f8p-4, 0x1.e49f700724f13p-1, 0x1.95ad910bfc14p-2,
    0x1.1dedda5262943p-2, -0x1.d9450169a8f2fp-1, 0x1.8fe01c4648321p-1,
    0x1.a794d11d26b4p-3, -0x1.24576949a15dcp-1, 0x1.9db7ee8ea7f56p-1,
    -0x1.9449f1e1eda31p-226, -0x1.4f2b20113d13fp-3, 0x1.a7fd30d2604f2p-1,
    -0x1.7b9679156c8cp-7, 0x1.6333b4e79188dp-3, 0x1.9b960dbaa5d38p-1,
    0x1.10681231d6ba2p-5, 0x1.3f5edef60e50dp-1, 0x0.0000f9e8ca3edp-1022,
    0x1.eb5c633e6cc7ep-5, 0x1.e8d5ed901eea4p-1, 0x1.9a8f19431fadep-1,
    0x1.e285dd68e6c3cp-3, -0x1.e0acca6c3fb6ep-1, 0x1.3047f5b4bfa42p+0,
    0x1.088e77f9fb514p-2, -0x1.3b2c3f98eb65dp-1, 0x1.328a21d1f5198p+0,
    0x1.d5eeff7938a22p-5, -0x1.c94000c753749p-67, 0x1.32d82ad98f012p+0,
    0x1.2f334af77bae9p-7, 0x1.ab8bfe6ee3ce9p-3, 0x1.309620d430962p+0,
    0x1.7994f59dc505cp-5, 0x1.2dafe20af2646p-1, 0x1.301a3f728205cp+0,
    0x1.41f03dc9c016ap-4, 0x1.e1c71d7e7e41dp-1, 0x1.3a1ed4cd1b668p+0,
    0x1.284caceeb3759p-7, -0x1.dfed8e1c1601ep-1, 0x1.a2fa6300a2fa7p+0,
    0x1.400000013a8c7p-1022, -0x1.30000001ap-1, 0x1.9b165dad67e33p+0,
    0x1.f19dfdb6c4f4fp-5, -0x1.bd9c1bb55c452p-3, 0x1.9111fba19b4f7p+0,
    0x1.97933f5ed460ep-8, 0x1.a0a81c016846ep-3, 0x1.9696c88044ab5p+0,
    -0x1.543c71ebc5836p-8, -0x1.750f4d55db0b7p-264, 0x1.93ce93f82f334p+0,
    0x1.43666e791db5cp-4, 0x1.fc2cf734ad229p-1, 0x1.98c3211f13a47p+0,
    -0x1.1ab26e0ab67b8p-1, 0x1.04296a09323dep+1, 0x1.ce149b8b93e92p-4,
    -0x1.cd45c149e6dp-3, 0x1.fcca77aa58f37p+0, 0x1.dfbe2b49d2c8bp-6,
    0x1.783489eb7d43ep-3, 0x1.fe69043364cf7p+0, 0x1.51c67386fa6aep-7,
    0x1.2b99a8ab6b2f7p-1, 0x1.01431b953995p+1, 0x1.99eac5864106fp-4,
    0x1.f15c809f8399cp-1, -0x1.103c0c172e508p+1, 0x1.c20a972689f59p-3;
  mesh.faces.resize(50, 3);
  mesh.faces <<
    0, 1, 7, 0, 7, 6, 1, 2, 7, 2, 8, 7, 2, 3, 9, 2, 9, 8,
    3, 4, 9, 4, 10, 9, 4, 5, 11, 4, 11, 10, 6, 7, 12, 7, 13, 12,
    7, 8, 14, 7, 14, 13, 8, 9, 14, 9, 15, 14, 9, 10, 16, 9, 16, 15,
    10, 11, 16, 11, 17, 16, 12, 13, 19, 12, 19, 18, 13, 14, 19, 14, 20, 19,
    14, 15, 21, 14, 21, 20, 15, 16, 21, 16, 22, 21, 16, 17, 23, 16, 23, 22,
    18, 19, 24, 19, 25, 24, 19, 20, 26, 19, 26, 25, 20, 21, 26, 21, 27, 26,
    21, 22, 28, 21, 28, 27, 22, 23, 28, 23, 29, 28, 24, 25, 31, 24, 31, 30,
    25, 26, 31, 26, 32, 31, 26, 27, 33, 26, 33, 32, 27, 28, 33, 28, 34, 33,
    28, 29, 35, 28, 35, 34;
  ASSERT_TRUE(validateTriangleMesh(mesh).isValid());
  DevelopabilityFlowOptions options;
  options.energyType = EnergyType::IntrinsicMaxWidth;
  options.maximumIterations = 3;
  options.subdivisionLevels = 0;
  options.remesh = true;
  DevelopabilityFlowResult flow;
  ASSERT_NO_THROW(flow = runDevelopabilityFlow(mesh, options));
  EXPECT_TRUE(flow.mesh.vertices.allFinite());
  EXPECT_TRUE(std::isfinite(flow.totalEnergy));
  EXPECT_TRUE(flow.vertexEnergy.allFinite());
}

// Reliability review: a vertex moved to 1e74 (below the 1e75 scale limit) made its triangles
// "degenerate (zero-area)" with no hint that one stray coordinate was the cause.
TEST(Regressions, NeedlesToAFarPointAreNamedAsSuch)
{
  TriangleMesh mesh = makeIcosphere(2);
  mesh.vertices.row(0) << 1e74, 0.0, 0.0;
  const MeshValidationReport report = validateTriangleMesh(mesh);
  EXPECT_GT(report.zeroAreaFaces, 0);
  EXPECT_EQ(report.farPointFaces, report.zeroAreaFaces);
  EXPECT_NE(report.describe().find("a stray coordinate?"), std::string::npos) << report.describe();
  // A flat sliver of ordinary size is zero-area, not a needle to a far point.
  TriangleMesh sliver = makeIcosphere(2);
  const Eigen::Vector3i f = sliver.faces.row(0);
  sliver.vertices.row(f[2]) = 0.5 * (sliver.vertices.row(f[0]) + sliver.vertices.row(f[1]));
  const MeshValidationReport flat = validateTriangleMesh(sliver);
  EXPECT_GT(flat.zeroAreaFaces, 0);
  EXPECT_EQ(flat.farPointFaces, 0);
  EXPECT_EQ(flat.describe().find("stray"), std::string::npos) << flat.describe();
}

#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/mesh/ProceduralMeshes.h"
#include "developability/cut/SeamCut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <thread>
#include <utility>
#include <vector>

using namespace developability;

namespace
{

using Edge = std::pair<Index, Index>;
Edge makeEdge(Index a, Index b)
{
  return { std::min(a, b), std::max(a, b) };
}

/// Both meshes side by side (the second moved by @p offset) as one mesh of two components.
TriangleMesh concatenate(
  const TriangleMesh& a, const TriangleMesh& b, const Eigen::Vector3d& offset)
{
  TriangleMesh both;
  both.vertices.resize(a.numberOfVertices() + b.numberOfVertices(), 3);
  both.vertices << a.vertices, (b.vertices.rowwise() + offset.transpose());
  both.faces.resize(a.numberOfFaces() + b.numberOfFaces(), 3);
  both.faces << a.faces, (b.faces.array() + a.numberOfVertices()).matrix();
  return both;
}

/// A flat (n × n) grid sheet with @p holes square holes (2 × 2 quads each) removed along its
/// diagonal: one outer boundary loop plus one per hole.
TriangleMesh makeSheetWithHoles(int n, int holes)
{
  const TriangleMesh sheet = makeNoisyDevelopableSheet(n, n, 0.0, 0.0, 1);
  // Faces of the grid come two per quad; find the quad of each face by its centroid.
  std::vector<Eigen::Vector3i> kept;
  const Eigen::Vector3d lo = sheet.vertices.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = sheet.vertices.colwise().maxCoeff().transpose();
  for (Index f = 0; f < sheet.numberOfFaces(); ++f)
  {
    const Eigen::Vector3d c =
      (sheet.vertices.row(sheet.faces(f, 0)) + sheet.vertices.row(sheet.faces(f, 1)) +
        sheet.vertices.row(sheet.faces(f, 2)))
        .transpose() /
      3.0;
    const int qi = static_cast<int>((c.x() - lo.x()) / (hi.x() - lo.x()) * n);
    const int qj = static_cast<int>((c.y() - lo.y()) / (hi.y() - lo.y()) * n);
    bool inHole = false;
    for (int k = 0; k < holes; ++k)
    {
      const int at = 2 + 4 * k;
      inHole = inHole || (qi >= at && qi < at + 2 && qj >= at && qj < at + 2);
    }
    if (!inHole)
    {
      kept.push_back(sheet.faces.row(f).transpose());
    }
  }
  TriangleMesh holed;
  holed.vertices = sheet.vertices;
  holed.faces.resize(static_cast<Index>(kept.size()), 3);
  for (size_t f = 0; f < kept.size(); ++f)
  {
    holed.faces.row(static_cast<Index>(f)) = kept[f].transpose();
  }
  return holed;
}

/// Checks everything the cut promises, independently of its implementation; returns the set of
/// cut edges (input vertex pairs).
std::set<Edge> expectValidCut(const TriangleMesh& mesh, const Eigen::VectorXd& energy,
  const SeamCutOptions& options, const SeamCutResult& r)
{
  const Index nF = mesh.numberOfFaces();
  EXPECT_EQ(r.mesh.numberOfFaces(), nF);
  EXPECT_EQ(static_cast<Index>(r.originalVertex.size()), r.mesh.numberOfVertices());
  EXPECT_EQ(static_cast<Index>(r.patchId.size()), nF);
  // Output faces are the input faces with renumbered corners; copies sit at their originals.
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(r.originalVertex[r.mesh.faces(f, c)], mesh.faces(f, c));
    }
  }
  for (Index w = 0; w < r.mesh.numberOfVertices(); ++w)
  {
    EXPECT_EQ(r.mesh.vertices.row(w), mesh.vertices.row(r.originalVertex[w]));
  }
  // Every piece, extracted on its own, is a valid disk: χ = 1, one boundary loop.
  std::set<Index> pieceIds(r.patchId.begin(), r.patchId.end());
  EXPECT_EQ(static_cast<Index>(pieceIds.size()), r.numberOfPieces);
  for (Index p = 0; p < r.numberOfPieces; ++p)
  {
    std::map<Index, Index> renumber;
    std::vector<Eigen::Vector3i> faces;
    for (Index f = 0; f < nF; ++f)
    {
      if (r.patchId[f] != p)
      {
        continue;
      }
      Eigen::Vector3i face;
      for (int c = 0; c < 3; ++c)
      {
        const auto it = renumber.emplace(r.mesh.faces(f, c), static_cast<Index>(renumber.size()));
        face[c] = it.first->second;
      }
      faces.push_back(face);
    }
    Eigen::MatrixX3i pieceFaces(static_cast<Index>(faces.size()), 3);
    for (size_t f = 0; f < faces.size(); ++f)
    {
      pieceFaces.row(static_cast<Index>(f)) = faces[f].transpose();
    }
    const HalfedgeMesh piece(pieceFaces, static_cast<Index>(renumber.size()));
    EXPECT_NO_THROW(piece.validate());
    EXPECT_EQ(piece.eulerCharacteristic(), 1) << "piece " << p;
    EXPECT_EQ(piece.numberOfBoundaryLoops(), 1) << "piece " << p;
  }
  // The cut edges, read off the output: an interior input edge whose two faces no longer share
  // the same pair of output vertices.
  std::map<Edge, std::vector<Edge>> sides;
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Index a = mesh.faces(f, c), b = mesh.faces(f, (c + 1) % 3);
      const Index ca = r.mesh.faces(f, c), cb = r.mesh.faces(f, (c + 1) % 3);
      sides[makeEdge(a, b)].push_back(a < b ? Edge(ca, cb) : Edge(cb, ca));
    }
  }
  std::set<Edge> cut;
  double cutLength = 0.0;
  for (const auto& [edge, copies] : sides)
  {
    if (copies.size() == 2 && copies[0] != copies[1])
    {
      cut.insert(edge);
      cutLength += (mesh.vertices.row(edge.first) - mesh.vertices.row(edge.second)).norm();
    }
  }
  EXPECT_EQ(static_cast<Index>(cut.size()), r.cutEdges);
  EXPECT_NEAR(r.seamLength, cutLength, 1e-9 * (1.0 + cutLength));
  // The polylines cover the cut edges exactly once; their lengths add up.
  std::multiset<Edge> covered;
  double polylineLength = 0.0;
  EXPECT_EQ(r.seams.size(), r.seamLengths.size());
  for (size_t s = 0; s < r.seams.size(); ++s)
  {
    EXPECT_GE(r.seams[s].size(), 2u);
    double length = 0.0;
    for (size_t k = 0; k + 1 < r.seams[s].size(); ++k)
    {
      covered.insert(makeEdge(r.seams[s][k], r.seams[s][k + 1]));
      length += (mesh.vertices.row(r.seams[s][k]) - mesh.vertices.row(r.seams[s][k + 1])).norm();
    }
    if (s < r.seamLengths.size())
    {
      EXPECT_NEAR(r.seamLengths[s], length, 1e-9 * (1.0 + length));
    }
    polylineLength += length;
  }
  EXPECT_EQ(std::set<Edge>(covered.begin(), covered.end()), cut);
  EXPECT_EQ(covered.size(), cut.size());
  EXPECT_NEAR(polylineLength, r.seamLength, 1e-9 * (1.0 + cutLength));
  // Punctures: exactly the interior vertices above ε, and every one on the output boundary.
  const HalfedgeMesh input(mesh.faces, mesh.numberOfVertices());
  const HalfedgeMesh output(r.mesh.faces, r.mesh.numberOfVertices());
  // Angle defects from scratch: 2π − Σ corner angles.
  std::vector<double> angleSum(static_cast<size_t>(mesh.numberOfVertices()), 0.0);
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::RowVector3d p = mesh.vertices.row(mesh.faces(f, c));
      const Eigen::RowVector3d u = mesh.vertices.row(mesh.faces(f, (c + 1) % 3)) - p;
      const Eigen::RowVector3d w = mesh.vertices.row(mesh.faces(f, (c + 2) % 3)) - p;
      angleSum[mesh.faces(f, c)] +=
        std::acos(std::clamp(u.dot(w) / (u.norm() * w.norm()), -1.0, 1.0));
    }
  }
  std::vector<Index> expectedPunctures;
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    const double defect = std::abs(2.0 * 3.14159265358979323846 - angleSum[v]);
    if (!input.isIsolatedVertex(v) && !input.isBoundaryVertex(v) &&
      (energy[v] > options.energyThreshold || defect > options.angleDefectThreshold))
    {
      expectedPunctures.push_back(v);
    }
  }
  EXPECT_EQ(r.punctures, expectedPunctures);
  for (Index w = 0; w < r.mesh.numberOfVertices(); ++w)
  {
    if (std::binary_search(expectedPunctures.begin(), expectedPunctures.end(), r.originalVertex[w]))
    {
      EXPECT_TRUE(output.isBoundaryVertex(w))
        << "puncture " << r.originalVertex[w] << " is not on the cut";
    }
  }
  // No dangling branch: every vertex of cut degree 1 is a puncture, a boundary vertex, or the end
  // of a closed component's two-edge minimal cut.
  std::map<Index, int> degree;
  for (const Edge& e : cut)
  {
    ++degree[e.first];
    ++degree[e.second];
  }
  Index looseEnds = 0;
  for (const auto& [v, d] : degree)
  {
    if (d == 1 && !input.isBoundaryVertex(v) &&
      !std::binary_search(expectedPunctures.begin(), expectedPunctures.end(), v))
    {
      ++looseEnds;
    }
  }
  EXPECT_LE(looseEnds, 2 * r.numberOfPieces);
  // Piece curvature: Σ|Ω| of the input vertices on neither the cut nor the boundary, per piece.
  std::vector<double> pieceCurvature(static_cast<size_t>(r.numberOfPieces), 0.0);
  std::vector<Index> someFace(static_cast<size_t>(mesh.numberOfVertices()), -1);
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      someFace[mesh.faces(f, c)] = f;
    }
  }
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    if (someFace[v] >= 0 && !input.isBoundaryVertex(v) && degree.count(v) == 0)
    {
      pieceCurvature[r.patchId[someFace[v]]] += std::abs(2.0 * 3.14159265358979323846 - angleSum[v]);
    }
  }
  EXPECT_EQ(r.pieceCurvature.size(), pieceCurvature.size());
  for (size_t p = 0; p < pieceCurvature.size() && p < r.pieceCurvature.size(); ++p)
  {
    EXPECT_NEAR(r.pieceCurvature[p], pieceCurvature[p], 1e-9) << "piece " << p;
  }
  // Seam curves (Seams mode): a subset of the cut, each interior vertex on them on at least two.
  std::map<Index, int> curveDegree;
  for (const auto& [a, b] : r.seamCurveEdges)
  {
    EXPECT_LT(a, b);
    EXPECT_TRUE(cut.count(makeEdge(a, b))) << "seam curve edge " << a << "-" << b << " not cut";
    ++curveDegree[a];
    ++curveDegree[b];
  }
  for (const auto& [v, d] : curveDegree)
  {
    EXPECT_TRUE(d >= 2 || input.isBoundaryVertex(v)) << "seam curve ends inside at " << v;
  }
  if (options.cutMode == CutMode::Punctures)
  {
    EXPECT_TRUE(r.seamCurveEdges.empty());
  }
  return cut;
}

Eigen::VectorXd zeroEnergy(const TriangleMesh& mesh)
{
  return Eigen::VectorXd::Zero(mesh.numberOfVertices());
}

Eigen::VectorXd randomEnergy(const TriangleMesh& mesh, double highShare, std::uint32_t seed)
{
  std::mt19937 generator(seed);
  Eigen::VectorXd energy(mesh.numberOfVertices());
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    const double u = static_cast<double>(generator()) / 4294967296.0;
    energy[v] = u < highShare ? 0.1 : 1e-5;
  }
  return energy;
}

const Eigen::MatrixX3d noRulings;

/// Options whose punctures come from the energy alone.
SeamCutOptions energyOnly()
{
  SeamCutOptions options;
  options.angleDefectThreshold = std::numeric_limits<double>::infinity();
  return options;
}

} // namespace

TEST(SeamCut, SphereWithoutPuncturesGetsAMinimalCut)
{
  const TriangleMesh sphere = makeIcosphere(2);
  const SeamCutOptions options = energyOnly();
  const SeamCutResult r = cutAlongSeams(sphere, zeroEnergy(sphere), noRulings, options);
  expectValidCut(sphere, zeroEnergy(sphere), options, r);
  EXPECT_EQ(r.numberOfPieces, 1);
  EXPECT_EQ(r.cutEdges, 2);
  EXPECT_TRUE(r.punctures.empty());
  EXPECT_EQ(r.mesh.numberOfVertices(), sphere.numberOfVertices() + 1); // the middle vertex splits
  EXPECT_EQ(r.seams.size(), 1u);
}

TEST(SeamCut, OneOrTwoAdjacentPuncturesOnASphereStillGiveADisk)
{
  const TriangleMesh sphere = makeIcosphere(1);
  Eigen::VectorXd energy = zeroEnergy(sphere);
  energy[5] = 1.0;
  SeamCutOptions options = energyOnly();
  SeamCutResult r = cutAlongSeams(sphere, energy, noRulings, options);
  expectValidCut(sphere, energy, options, r);
  EXPECT_EQ(r.cutEdges, 2);
  // Two punctures joined by one edge: the cut is extended to two edges.
  const Index a = sphere.faces(0, 0), b = sphere.faces(0, 1);
  energy.setZero();
  energy[a] = energy[b] = 1.0;
  r = cutAlongSeams(sphere, energy, noRulings, options);
  expectValidCut(sphere, energy, options, r);
  EXPECT_EQ(r.cutEdges, 2);
  EXPECT_EQ(r.numberOfPieces, 1);
}

TEST(SeamCut, TorusGetsTwoLoops)
{
  const TriangleMesh torus = makeTorus(24, 12);
  const SeamCutOptions options = energyOnly();
  const SeamCutResult r = cutAlongSeams(torus, zeroEnergy(torus), noRulings, options);
  expectValidCut(torus, zeroEnergy(torus), options, r);
  EXPECT_EQ(r.numberOfPieces, 1);
  // Two loops through one root: at least one loop around the tube (12 edges of the minor
  // circle would do) and one around the hole.
  EXPECT_GE(r.cutEdges, 12 + 3);
  // A disk: #V' − (#E + cut edges) + #F = 1 with #V − #E + #F = 0.
  EXPECT_EQ(r.mesh.numberOfVertices(), torus.numberOfVertices() + r.cutEdges + 1);
}

TEST(SeamCut, DoubleTorusGetsFourLoops)
{
  const TriangleMesh slab = makeSlabWithHoles(2, 2);
  const HalfedgeMesh connectivity(slab.faces, slab.numberOfVertices());
  ASSERT_EQ(connectivity.eulerCharacteristic(), -2); // genus 2
  ASSERT_EQ(connectivity.numberOfBoundaryLoops(), 0);
  const SeamCutOptions options = energyOnly();
  const SeamCutResult r = cutAlongSeams(slab, zeroEnergy(slab), noRulings, options);
  expectValidCut(slab, zeroEnergy(slab), options, r);
  EXPECT_EQ(r.numberOfPieces, 1);
  // A disk from a genus-2 surface: #V' − #E' + #F = 1 with #E' = #E + cut edges.
  EXPECT_EQ(
    r.mesh.numberOfVertices() - (connectivity.numberOfEdges() + r.cutEdges) + slab.numberOfFaces(),
    1);
}

TEST(SeamCut, DoubleTorusWithManyPunctures)
{
  const TriangleMesh slab = makeSlabWithHoles(2, 3);
  const Eigen::VectorXd energy = randomEnergy(slab, 0.05, 3);
  const SeamCutOptions options = energyOnly();
  const SeamCutResult r = cutAlongSeams(slab, energy, noRulings, options);
  expectValidCut(slab, energy, options, r);
  EXPECT_GT(r.punctures.size(), 5u);
}

TEST(SeamCut, SeveralBoundaryLoopsAreJoined)
{
  const TriangleMesh sheet = makeSheetWithHoles(16, 3);
  const HalfedgeMesh connectivity(sheet.faces, sheet.numberOfVertices());
  ASSERT_EQ(connectivity.numberOfBoundaryLoops(), 4);
  const SeamCutOptions options = energyOnly();
  const SeamCutResult r = cutAlongSeams(sheet, zeroEnergy(sheet), noRulings, options);
  const std::set<Edge> cut = expectValidCut(sheet, zeroEnergy(sheet), options, r);
  EXPECT_EQ(r.numberOfPieces, 1);
  EXPECT_GE(cut.size(), 3u); // three paths join the four loops
  // With punctures too.
  const Eigen::VectorXd energy = randomEnergy(sheet, 0.03, 4);
  const SeamCutResult withPunctures = cutAlongSeams(sheet, energy, noRulings, options);
  expectValidCut(sheet, energy, options, withPunctures);
}

TEST(SeamCut, DiskWithoutPuncturesIsNotCut)
{
  const TriangleMesh sheet = makeNoisyDevelopableSheet(8, 8, 1.0, 0.2, 2);
  const SeamCutOptions options = energyOnly();
  const SeamCutResult r = cutAlongSeams(sheet, zeroEnergy(sheet), noRulings, options);
  expectValidCut(sheet, zeroEnergy(sheet), options, r);
  EXPECT_EQ(r.cutEdges, 0);
  EXPECT_EQ(r.numberOfPieces, 1);
  EXPECT_EQ(r.mesh.faces, sheet.faces);
  EXPECT_TRUE(r.seams.empty());
}

TEST(SeamCut, SeveralComponentsAreCutIndependently)
{
  const TriangleMesh both =
    concatenate(makeIcosphere(2), makeTorus(16, 8), Eigen::Vector3d(4.0, 0.0, 0.0));
  const TriangleMesh three =
    concatenate(both, makeSheetWithHoles(12, 2), Eigen::Vector3d(0.0, 5.0, 0.0));
  const Eigen::VectorXd energy = randomEnergy(three, 0.04, 5);
  const SeamCutOptions options = energyOnly();
  const SeamCutResult r = cutAlongSeams(three, energy, noRulings, options);
  expectValidCut(three, energy, options, r);
  EXPECT_EQ(r.numberOfPieces, 3);
  // Without punctures as well.
  const SeamCutResult plain = cutAlongSeams(three, zeroEnergy(three), noRulings, options);
  expectValidCut(three, zeroEnergy(three), options, plain);
  EXPECT_EQ(plain.numberOfPieces, 3);
}

TEST(SeamCut, ManyPuncturesOnASphere)
{
  const TriangleMesh sphere = perturbVertices(makeIcosphere(3), 0.01, 6);
  for (const double share : { 0.01, 0.1, 0.5, 1.0 })
  {
    const Eigen::VectorXd energy = randomEnergy(sphere, share, 7);
    const SeamCutOptions options = energyOnly();
    const SeamCutResult r = cutAlongSeams(sphere, energy, noRulings, options);
    expectValidCut(sphere, energy, options, r);
    EXPECT_EQ(r.numberOfPieces, 1) << share;
  }
}

TEST(SeamCut, CutsFollowTheRulings)
{
  // Two punctures on the equator of a sphere, rulings vertical everywhere: the higher the ruling
  // weight, the more vertical the cut between them.
  const TriangleMesh sphere = makeIcosphere(3);
  Index east = 0, west = 0;
  for (Index v = 0; v < sphere.numberOfVertices(); ++v)
  {
    east = sphere.vertices(v, 0) > sphere.vertices(east, 0) ? v : east;
    west = sphere.vertices(v, 0) < sphere.vertices(west, 0) ? v : west;
  }
  Eigen::VectorXd energy = zeroEnergy(sphere);
  energy[east] = energy[west] = 1.0;
  const Eigen::MatrixX3d vertical =
    Eigen::RowVector3d(0.0, 0.0, 1.0).replicate(sphere.numberOfVertices(), 1);
  const auto verticality = [&](const SeamCutResult& r)
  {
    double aligned = 0.0, total = 0.0;
    for (const auto& polyline : r.seams)
    {
      for (size_t k = 0; k + 1 < polyline.size(); ++k)
      {
        const Eigen::RowVector3d d =
          sphere.vertices.row(polyline[k + 1]) - sphere.vertices.row(polyline[k]);
        aligned += std::abs(d.z());
        total += d.norm();
      }
    }
    return aligned / total;
  };
  SeamCutOptions options = energyOnly();
  options.rulingWeight = 0.0;
  const SeamCutResult byLength = cutAlongSeams(sphere, energy, vertical, options);
  expectValidCut(sphere, energy, options, byLength);
  options.rulingWeight = 10.0;
  const SeamCutResult byRulings = cutAlongSeams(sphere, energy, vertical, options);
  expectValidCut(sphere, energy, options, byRulings);
  EXPECT_GT(verticality(byRulings), verticality(byLength) + 0.2);
  EXPECT_GT(byRulings.seamLength, byLength.seamLength); // the price: a longer cut
}

TEST(SeamCut, ThresholdSelectsThePunctures)
{
  const TriangleMesh sphere = makeIcosphere(2);
  Eigen::VectorXd energy = zeroEnergy(sphere);
  for (Index v = 0; v < sphere.numberOfVertices(); ++v)
  {
    energy[v] = 1e-4 * v;
  }
  SeamCutOptions options = energyOnly();
  options.energyThreshold = 1e-4 * 150;
  const SeamCutResult r = cutAlongSeams(sphere, energy, noRulings, options);
  expectValidCut(sphere, energy, options, r);
  EXPECT_EQ(r.punctures.size(), static_cast<size_t>(sphere.numberOfVertices() - 151));
}

TEST(SeamCut, IsolatedVerticesAreKept)
{
  TriangleMesh sphere = makeIcosphere(1);
  sphere.vertices.conservativeResize(sphere.numberOfVertices() + 1, 3);
  sphere.vertices.row(sphere.numberOfVertices() - 1) << 5.0, 5.0, 5.0;
  const SeamCutOptions options = energyOnly();
  const SeamCutResult r = cutAlongSeams(sphere, zeroEnergy(sphere), noRulings, options);
  EXPECT_EQ(r.mesh.numberOfVertices(), sphere.numberOfVertices() + 1);
  EXPECT_EQ(r.originalVertex.back(), sphere.numberOfVertices() - 1);
}

TEST(SeamCut, ConePointsArePuncturesByTheirAngleDefect)
{
  // Every vertex of icosphere(2) has Ω ≈ 4π/162 ≈ 0.078 (0.06 … 0.09), and zero energy here.
  const TriangleMesh sphere = makeIcosphere(2);
  SeamCutOptions options;
  EXPECT_EQ(options.angleDefectThreshold, 0.003); // the documented default
  options.angleDefectThreshold = 0.05;
  const SeamCutResult all = cutAlongSeams(sphere, zeroEnergy(sphere), noRulings, options);
  expectValidCut(sphere, zeroEnergy(sphere), options, all);
  EXPECT_EQ(static_cast<Index>(all.punctures.size()), sphere.numberOfVertices());
  options.angleDefectThreshold = 0.2;
  const SeamCutResult none = cutAlongSeams(sphere, zeroEnergy(sphere), noRulings, options);
  expectValidCut(sphere, zeroEnergy(sphere), options, none);
  EXPECT_TRUE(none.punctures.empty());
  options.angleDefectThreshold = -1.0;
  EXPECT_THROW(cutAlongSeams(sphere, zeroEnergy(sphere), noRulings, options), InvalidInputError);
}

TEST(SeamCut, EmptyMeshGivesAnEmptyResult)
{
  const TriangleMesh empty;
  const SeamCutResult r = cutAlongSeams(empty, Eigen::VectorXd(), noRulings);
  EXPECT_EQ(r.numberOfPieces, 0);
  EXPECT_EQ(r.mesh.numberOfFaces(), 0);
}

TEST(SeamCut, BadInputIsRefused)
{
  const TriangleMesh sphere = makeIcosphere(1);
  const Eigen::VectorXd energy = zeroEnergy(sphere);
  EXPECT_THROW(cutAlongSeams(sphere, Eigen::VectorXd::Zero(3), noRulings), InvalidInputError);
  Eigen::VectorXd nan = energy;
  nan[2] = std::nan("");
  EXPECT_THROW(cutAlongSeams(sphere, nan, noRulings), InvalidInputError);
  EXPECT_THROW(cutAlongSeams(sphere, energy, Eigen::MatrixX3d::Zero(2, 3)), InvalidInputError);
  SeamCutOptions options = energyOnly();
  options.lengthWeight = 0.0;
  options.rulingWeight = 0.0;
  EXPECT_THROW(cutAlongSeams(sphere, energy, noRulings, options), InvalidInputError);
  options = {};
  options.energyThreshold = -1.0;
  EXPECT_THROW(cutAlongSeams(sphere, energy, noRulings, options), InvalidInputError);
  // Three triangles on one edge.
  TriangleMesh fin;
  fin.vertices.resize(5, 3);
  fin.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  fin.faces.resize(3, 3);
  fin.faces << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_THROW(cutAlongSeams(fin, Eigen::VectorXd::Zero(5), noRulings), TopologyError);
}

TEST(SeamCut, NonOrientableInputIsRefused)
{
  // A Möbius strip of 12 quads: rails t_i, b_i around a circle, the last quad joins t_11, b_11
  // to b_0, t_0 (a half twist), so no consistent orientation exists.
  const int n = 12;
  TriangleMesh strip;
  strip.vertices.resize(2 * n, 3);
  for (int i = 0; i < n; ++i)
  {
    const double angle = 2.0 * 3.14159265358979323846 * i / n, twist = angle / 2.0;
    const Eigen::Vector3d centre(std::cos(angle), std::sin(angle), 0.0);
    const Eigen::Vector3d width =
      0.3 * (std::cos(twist) * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0) +
              std::sin(twist) * Eigen::Vector3d::UnitZ());
    strip.vertices.row(2 * i) = (centre + width).transpose();
    strip.vertices.row(2 * i + 1) = (centre - width).transpose();
  }
  strip.faces.resize(2 * n, 3);
  for (int i = 0; i < n; ++i)
  {
    const Index t0 = 2 * i, b0 = 2 * i + 1;
    const Index t1 = i + 1 < n ? 2 * (i + 1) : 1, b1 = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    strip.faces.row(2 * i) << t0, b0, b1;
    strip.faces.row(2 * i + 1) << t0, b1, t1;
  }
  EXPECT_FALSE(validateTriangleMesh(strip).isValid());
  EXPECT_THROW(cutAlongSeams(strip, Eigen::VectorXd::Zero(2 * n), noRulings), TopologyError);
}

TEST(SeamCut, CutModeNames)
{
  EXPECT_STREQ(cutModeName(CutMode::Seams), "Seams");
  EXPECT_STREQ(cutModeName(CutMode::Punctures), "Punctures");
  CutMode mode = CutMode::Seams;
  EXPECT_TRUE(parseCutMode("Punctures", mode));
  EXPECT_EQ(mode, CutMode::Punctures);
  EXPECT_FALSE(parseCutMode("seams", mode));
  EXPECT_EQ(mode, CutMode::Punctures);
  EXPECT_EQ(SeamCutOptions().cutMode, CutMode::Seams); // the documented default
}

TEST(SeamCut, SeamsModeRecoversTheCreaseOfACylinderConeAssembly)
{
  // A cylinder and a cone frustum meeting at a crease: only the crease circle's vertices are
  // curved, so the seam curve is exactly that circle, and both pieces are flat inside.
  const int segments = 24, cylinderRings = 6, coneRings = 5;
  const TriangleMesh mesh = makeCylinderConeAssembly(segments, cylinderRings, coneRings);
  std::set<Edge> crease;
  for (int i = 0; i < segments; ++i)
  {
    const Index first = segments * cylinderRings;
    crease.insert(makeEdge(first + i, first + (i + 1) % segments));
  }
  SeamCutOptions options;
  const SeamCutResult r = cutAlongSeams(mesh, zeroEnergy(mesh), noRulings, options);
  const std::set<Edge> cut = expectValidCut(mesh, zeroEnergy(mesh), options, r);
  EXPECT_EQ(std::set<Edge>(r.seamCurveEdges.begin(), r.seamCurveEdges.end()), crease);
  EXPECT_EQ(r.seamCurveEdges.size(), crease.size());
  EXPECT_EQ(static_cast<Index>(r.punctures.size()), segments);
  EXPECT_EQ(r.numberOfPieces, 2);
  ASSERT_EQ(r.pieceCurvature.size(), 2u);
  EXPECT_LT(r.pieceCurvature[0], 1e-12);
  EXPECT_LT(r.pieceCurvature[1], 1e-12);
  // Each annulus also needs one slit from the crease to its open end: rings + rings edges.
  EXPECT_EQ(cut.size(), crease.size() + cylinderRings + coneRings);
  // Cylinder faces are the first 2·segments·cylinderRings: one piece each side of the crease.
  const Index cylinderFaces = 2 * segments * cylinderRings;
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    EXPECT_EQ(r.patchId[f], f < cylinderFaces ? 0 : 1);
  }

  // Punctures mode joins the crease vertices by a tree: the circle stays closed somewhere.
  options.cutMode = CutMode::Punctures;
  const SeamCutResult tree = cutAlongSeams(mesh, zeroEnergy(mesh), noRulings, options);
  expectValidCut(mesh, zeroEnergy(mesh), options, tree);
  EXPECT_EQ(tree.numberOfPieces, 1);
  EXPECT_EQ(tree.punctures, r.punctures);
}

TEST(SeamCut, SeamsModeThinsABandOfCurvedVerticesToOneCurve)
{
  // The crease smeared over three rows: cylinder, one short ring of a flatter frustum, then the
  // cone. Rows j = 6, 7 and 8 are curved, so every edge of the band between them is a candidate
  // and the band's triangles are regions far below 1 % of the area: they merge until one closed
  // curve of edges separates the cylinder side from the cone side.
  const int segments = 24;
  TriangleMesh mesh = makeCylinderConeAssembly(segments, 7, 5, 1.0, 1.75, 0.4, 1.0);
  for (int i = 0; i < segments; ++i)
  {
    const Index v = segments * 7 + i; // row 7 pulled in: a second crease right above the first
    mesh.vertices.row(v).head<2>() *= 0.9;
  }
  SeamCutOptions options;
  const SeamCutResult r = cutAlongSeams(mesh, zeroEnergy(mesh), noRulings, options);
  expectValidCut(mesh, zeroEnergy(mesh), options, r);
  EXPECT_EQ(static_cast<Index>(r.punctures.size()), 3 * segments);
  // One closed curve: every vertex on it on exactly two of its edges, as many edges as vertices.
  std::map<Index, int> curveDegree;
  for (const auto& [a, b] : r.seamCurveEdges)
  {
    ++curveDegree[a];
    ++curveDegree[b];
    EXPECT_TRUE(a / segments >= 6 && a / segments <= 8) << a;
    EXPECT_TRUE(b / segments >= 6 && b / segments <= 8) << b;
  }
  EXPECT_GE(r.seamCurveEdges.size(), static_cast<size_t>(segments));
  EXPECT_EQ(curveDegree.size(), r.seamCurveEdges.size());
  for (const auto& [v, d] : curveDegree)
  {
    EXPECT_EQ(d, 2) << "vertex " << v;
  }
  // The two sides are the two pieces; no sliver of the band is a piece of its own.
  EXPECT_EQ(r.numberOfPieces, 2);
}

TEST(SeamCut, SeamsModeLeavesAFoldedSheetWhole)
{
  // A fold is developable (Ω = 0 everywhere): nothing is curved, the sheet is a disk, no cut.
  const TriangleMesh sheet = makeFoldedSheet(8, 1.2);
  const SeamCutResult r = cutAlongSeams(sheet, zeroEnergy(sheet), noRulings);
  expectValidCut(sheet, zeroEnergy(sheet), SeamCutOptions(), r);
  EXPECT_TRUE(r.seamCurveEdges.empty());
  EXPECT_EQ(r.cutEdges, 0);
  EXPECT_EQ(r.numberOfPieces, 1);
  EXPECT_LT(r.pieceCurvature.at(0), 1e-12);
}

TEST(SeamCut, SeamsModeCutsAlongAFoldBackOnly)
{
  // A fold of 1.2 rad stays whole (above); folded by 170° (N·N = cos 170° < −0.9) the sheet
  // folds back onto itself, which no sheet can do inside a piece: the n fold edges are cut, from
  // boundary to boundary, into the two halves. Punctures mode keeps the former cut (none).
  const int n = 8;
  const TriangleMesh sheet = makeFoldedSheet(n, 170.0 * 3.14159265358979323846 / 180.0);
  const SeamCutResult r = cutAlongSeams(sheet, zeroEnergy(sheet), noRulings);
  expectValidCut(sheet, zeroEnergy(sheet), SeamCutOptions(), r);
  EXPECT_EQ(r.foldEdges, n);
  EXPECT_EQ(r.cutEdges, n);
  EXPECT_EQ(r.numberOfPieces, 2);
  EXPECT_TRUE(r.seamCurveEdges.empty());
  for (const std::vector<Index>& seam : r.seams)
  {
    for (const Index v : seam)
    {
      EXPECT_NEAR(sheet.vertices(v, 0), 0.5, 1e-12) << "a cut vertex off the fold line";
    }
  }
  SeamCutOptions punctures;
  punctures.cutMode = CutMode::Punctures;
  const SeamCutResult former = cutAlongSeams(sheet, zeroEnergy(sheet), noRulings, punctures);
  EXPECT_EQ(former.foldEdges, 0);
  EXPECT_EQ(former.numberOfPieces, 1);
}

TEST(SeamCut, SeamsModeOnCurvedMeshesGivesDisksWithoutSlivers)
{
  // Everything curved (an icosphere: Ω ≈ 0.078 at every vertex) or random patches of curved
  // vertices on a torus and a double torus: valid disks, every region at least 1 % of the area.
  const std::vector<TriangleMesh> meshes = { makeIcosphere(3), makeTorus(40, 16),
    makeSlabWithHoles(2, 4), makeSheetWithHoles(24, 3) };
  for (size_t m = 0; m < meshes.size(); ++m)
  {
    const TriangleMesh& mesh = meshes[m];
    SeamCutOptions options;
    options.angleDefectThreshold = m == 0 ? 0.05 : 1e-3;
    const SeamCutResult r = cutAlongSeams(mesh, zeroEnergy(mesh), noRulings, options);
    expectValidCut(mesh, zeroEnergy(mesh), options, r);
    // Regions between seam curves: pieces of the cut without its other edges.
    const FaceGeometry geometry = computeFaceGeometry(mesh.vertices, mesh.faces);
    std::map<Index, double> pieceArea;
    for (Index f = 0; f < mesh.numberOfFaces(); ++f)
    {
      pieceArea[r.patchId[f]] += geometry.areas[f];
    }
    if (!r.seamCurveEdges.empty())
    {
      for (const auto& [piece, area] : pieceArea)
      {
        EXPECT_GE(area, 0.01 * geometry.areas.sum() * 0.999) << "mesh " << m << " piece " << piece;
      }
    }
  }
}

// Progress and abort: the fraction rises stage by stage to 1 from the calling thread, and an abort
// at any of the polls throws OperationAborted (no partial result).
TEST(SeamCut, ProgressRisesAndAnAbortAtAnyPollThrows)
{
  const TriangleMesh mesh = makeTorus(40, 16);
  SeamCutOptions options;
  options.angleDefectThreshold = 1e-3;
  std::vector<double> fractions;
  int polls = 0;
  const std::thread::id caller = std::this_thread::get_id();
  Progress counting;
  counting.report = [&](double fraction)
  {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    fractions.push_back(fraction);
  };
  counting.shouldAbort = [&polls]() { return ++polls < 0; };
  const SeamCutResult full = cutAlongSeams(mesh, zeroEnergy(mesh), noRulings, options, counting);
  EXPECT_GE(polls, 8);
  ASSERT_FALSE(fractions.empty());
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.front(), 0.0);
  EXPECT_EQ(fractions.back(), 1.0);
  const SeamCutResult plain = cutAlongSeams(mesh, zeroEnergy(mesh), noRulings, options);
  EXPECT_EQ(full.patchId, plain.patchId); // polling changes nothing
  for (int stopAt = 1; stopAt <= polls; ++stopAt)
  {
    int seen = 0;
    Progress stopping;
    stopping.shouldAbort = [&seen, stopAt]() { return ++seen >= stopAt; };
    EXPECT_THROW(cutAlongSeams(mesh, zeroEnergy(mesh), noRulings, options, stopping),
      OperationAborted)
      << "poll " << stopAt;
  }
}

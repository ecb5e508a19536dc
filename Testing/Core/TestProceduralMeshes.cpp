#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/ProceduralMeshes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

using namespace developability;

namespace
{
void expectCounts(const TriangleMesh& mesh, Index vertices, Index faces, Index euler, Index loops)
{
  EXPECT_EQ(mesh.numberOfVertices(), vertices);
  EXPECT_EQ(mesh.numberOfFaces(), faces);
  ASSERT_TRUE(validateTriangleMesh(mesh).isValid()) << validateTriangleMesh(mesh).describe();
  const HalfedgeMesh connectivity(mesh.faces, mesh.numberOfVertices());
  EXPECT_NO_THROW(connectivity.validate());
  EXPECT_EQ(connectivity.eulerCharacteristic(), euler);
  EXPECT_EQ(connectivity.numberOfBoundaryLoops(), loops);
}
} // namespace

TEST(ProceduralMeshes, ExactCounts)
{
  expectCounts(makeIcosphere(0), 12, 20, 2, 0);
  expectCounts(makeIcosphere(3), 642, 1280, 2, 0);
  expectCounts(makeOpenCylinder(16, 5), 16 * 6, 2 * 16 * 5, 0, 2);
  expectCounts(makeOpenCone(10, 3), 40, 60, 0, 2);
  expectCounts(makeFoldedSheet(8, 0.7), 81, 128, 1, 1);
  expectCounts(makeNoisyDevelopableSheet(10, 6, 1.5, 0.2, 7), 77, 120, 1, 1);
  expectCounts(makeTorus(12, 8), 96, 192, 0, 0);
  expectCounts(makeCube(4), 6 * 16 + 2, 12 * 16, 2, 0);
}

TEST(ProceduralMeshes, ClosedSurfacesAreOutwardOriented)
{
  // Signed volume (1/6 Σ f_i · (f_j × f_k)) is positive for outward normals.
  for (const TriangleMesh& mesh : { makeIcosphere(2), makeCube(2), makeTorus(16, 8) })
  {
    double volume = 0.0;
    for (Index f = 0; f < mesh.numberOfFaces(); ++f)
    {
      const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
      const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
      const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
      volume += a.dot(b.cross(c)) / 6.0;
    }
    EXPECT_GT(volume, 0.0);
  }
}

TEST(ProceduralMeshes, NoiseIsReproducible)
{
  EXPECT_EQ(makeNoisyDevelopableSheet(8, 8, 1.0, 0.3, 42).vertices,
    makeNoisyDevelopableSheet(8, 8, 1.0, 0.3, 42).vertices);
  EXPECT_NE(makeNoisyDevelopableSheet(8, 8, 1.0, 0.3, 42).vertices,
    makeNoisyDevelopableSheet(8, 8, 1.0, 0.3, 43).vertices);
}

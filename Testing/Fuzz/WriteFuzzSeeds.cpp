/// @file WriteFuzzSeeds.cpp
/// Writes the seed corpus of the mesh fuzz target (FuzzMeshEncoding.h) into a directory: small
/// procedural meshes (valid closed surfaces, disks, cylinders, a torus) and the broken inputs of
/// the bad-input corpus (non-manifold edge, bow tie, Möbius strip, flipped face, NaN and
/// out-of-range entries, degenerate and duplicate faces, isolated vertices), each with its own
/// options, so that the fuzzer starts from inputs that reach every stage.
/// usage: developability-fuzz-seeds OUTPUT_DIRECTORY

#include "FuzzMeshEncoding.h"

#include "developability/mesh/ProceduralMeshes.h"

#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

using namespace developability;

namespace
{

TriangleMesh meshOf(std::initializer_list<double> coordinates, std::initializer_list<int> indices)
{
  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Index>(coordinates.size() / 3), 3);
  mesh.faces.resize(static_cast<Index>(indices.size() / 3), 3);
  Index k = 0;
  for (const double x : coordinates)
  {
    mesh.vertices(k / 3, k % 3) = x;
    ++k;
  }
  k = 0;
  for (const int i : indices)
  {
    mesh.faces(k / 3, k % 3) = i;
    ++k;
  }
  return mesh;
}

/// A Möbius strip of 6 quads (two triangles each), as in the bad-input corpus.
TriangleMesh mobiusStrip()
{
  const int n = 6;
  TriangleMesh mesh;
  mesh.vertices.resize(2 * n, 3);
  for (int i = 0; i < n; ++i)
  {
    const double t = 2.0 * 3.141592653589793 * i / n;
    for (int s = 0; s < 2; ++s)
    {
      const double w = s == 0 ? -0.3 : 0.3;
      mesh.vertices.row(2 * i + s) << (1 + w * std::cos(t / 2)) * std::cos(t),
        (1 + w * std::cos(t / 2)) * std::sin(t), w * std::sin(t / 2);
    }
  }
  mesh.faces.resize(2 * n, 3);
  for (int i = 0; i < n; ++i)
  {
    int a = 2 * i, b = 2 * i + 1, c = 2 * (i + 1), d = 2 * (i + 1) + 1;
    if (i == n - 1)
    {
      c = 1; // the half twist: the strip closes up with its sides swapped
      d = 0;
    }
    mesh.faces.row(2 * i) << a, c, b;
    mesh.faces.row(2 * i + 1) << b, c, d;
  }
  return mesh;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: developability-fuzz-seeds OUTPUT_DIRECTORY\n");
    return 2;
  }
  const std::string directory = argv[1];
  int written = 0;
  auto write = [&](const std::string& name, TriangleMesh mesh, bool raw, int energy, int iterations,
                 bool cutAndFlatten, int subdivisionLevels = 0, bool merge = false)
  {
    fuzz::FuzzCase fuzzCase;
    fuzzCase.mesh = std::move(mesh);
    fuzzCase.energyType = static_cast<EnergyType>(energy);
    fuzzCase.iterations = iterations;
    fuzzCase.cutAndFlatten = cutAndFlatten;
    fuzzCase.subdivisionLevels = subdivisionLevels;
    fuzzCase.mergeCoincident = merge;
    const std::vector<std::uint8_t> bytes = fuzz::encodeFuzzMesh(fuzzCase, raw);
    std::ofstream out(directory + "/" + name, std::ios::binary);
    out.write(
      reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out)
    {
      std::fprintf(
        stderr, "developability-fuzz-seeds: cannot write %s/%s\n", directory.c_str(), name.c_str());
      std::exit(1);
    }
    ++written;
  };

  // Valid meshes, every energy, every stage.
  write("icosphere-evaluate", makeIcosphere(0), true, 0, 0, false);
  write("icosphere-flow-subdivide", makeIcosphere(0), true, 0, 3, true, 1);
  write("cube-merge", makeCube(1), false, 1, 1, true, 0, true);
  write("cylinder-cut", makeOpenCylinder(8, 2), true, 2, 2, true);
  write("cone", makeOpenCone(8, 2), true, 3, 1, true);
  write("folded-sheet", makeFoldedSheet(4, 1.0), false, 4, 2, true);
  write("noisy-sheet", makeNoisyDevelopableSheet(5, 5, 1.0, 0.1, 7), true, 5, 3, true);
  write("torus", makeTorus(6, 4), true, 0, 1, true);
  write("single-triangle", meshOf({ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, { 0, 1, 2 }), false, 0, 0, true);
  const TriangleMesh square = meshOf({ 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 }, { 0, 1, 2, 0, 2, 3 });
  write("square", square, false, 0, 1, true);

  // Broken inputs.
  write("fin",
    meshOf({ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1 }, { 0, 1, 2, 1, 0, 3, 0, 1, 4 }), false,
    0, 0, true);
  write("bow-tie",
    meshOf({ 0, 0, 0, 1, 1, 0, 1, -1, 0, -1, 1, 0, -1, -1, 0 }, { 0, 2, 1, 0, 3, 4 }), false, 0, 0,
    true);
  write("mobius", mobiusStrip(), true, 0, 1, true);
  write("flipped-face", meshOf({ 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 }, { 0, 1, 2, 0, 3, 2 }), false,
    0, 0, true);
  write("out-of-range", meshOf({ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, { 0, 1, -1 }), false, 0, 0, false);
  TriangleMesh withNaN = makeIcosphere(0);
  withNaN.vertices(3, 1) = std::numeric_limits<double>::quiet_NaN();
  write("nan", withNaN, true, 0, 0, false);
  write("degenerate", meshOf({ 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0 }, { 0, 1, 2, 0, 1, 3, 1, 1, 3 }),
    false, 0, 0, true);
  write("duplicate-face", meshOf({ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, { 0, 1, 2, 0, 1, 2 }), false, 0, 0,
    true);
  write("isolated-vertices", meshOf({ 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5, -3, 2, 1 }, { 0, 1, 2 }),
    false, 0, 1, true);
  std::printf("developability-fuzz-seeds: wrote %d seeds to %s\n", written, directory.c_str());
  return 0;
}

#pragma once
/// @file ProceduralMeshes.h
/// Small procedural meshes used by the tests, the demo data (Data/) and the benchmarks. All are
/// manifold and counter-clockwise (outward normals for closed surfaces).

#include "developability/mesh/TriangleMesh.h"

#include <cstdint>

namespace developability
{

/// Unit icosahedron refined @p subdivisions times by 4-1 splits projected to the sphere:
/// V = 10·4^s + 2, F = 20·4^s.
TriangleMesh makeIcosphere(int subdivisions);

/// Open cylinder of radius @p radius and height @p height around z, @p segments around and
/// @p rings rows of quads (each split into two triangles, diagonals alternating) along z:
/// V = segments·(rings+1), F = 2·segments·rings; two boundary loops. Developable.
TriangleMesh makeOpenCylinder(int segments, int rings, double radius = 1.0, double height = 2.0);

/// Open cone frustum (radius @p bottomRadius at z = 0 to @p topRadius at z = @p height); same
/// combinatorics as makeOpenCylinder(). Developable.
TriangleMesh makeOpenCone(
  int segments, int rings, double bottomRadius = 1.0, double topRadius = 0.4, double height = 1.5);

/// A cylinder (radius @p radius, height @p cylinderHeight, @p cylinderRings rows) with a cone
/// frustum on top (to radius @p topRadius over @p coneHeight, @p coneRings rows), meeting at a
/// sharp crease along the circle z = cylinderHeight (its vertices are the rows j = cylinderRings:
/// indices segments·cylinderRings … segments·(cylinderRings+1) − 1); open at both ends;
/// combinatorics as makeOpenCylinder() with cylinderRings + coneRings rows. Piecewise developable:
/// every interior vertex off the crease is flat (Ω = 0), the crease vertices carry the curvature.
TriangleMesh makeCylinderConeAssembly(int segments, int cylinderRings, int coneRings,
  double radius = 1.0, double cylinderHeight = 1.5, double topRadius = 0.4,
  double coneHeight = 1.0);

/// A unit square sheet of (n × n) quads in the xy-plane folded along the line x = 0.5 by
/// @p foldAngle radians (the part x > 0.5 rotates about that line). Developable (a hinge).
/// Triangulated so that the fold line is a row of edges.
TriangleMesh makeFoldedSheet(int n, double foldAngle);

/// A developable sheet (cylindrical bend of a (nu × nv) grid, total bend angle @p bendAngle) whose
/// vertices are displaced by uniform noise of amplitude @p noise · edge length, reproducible from
/// @p seed. The noise makes it non-developable; the flow should remove it.
TriangleMesh makeNoisyDevelopableSheet(
  int nu, int nv, double bendAngle, double noise, std::uint32_t seed);

/// Torus with radii @p majorRadius, @p minorRadius and (@p majorSegments × @p minorSegments)
/// quads, two triangles each: V = majorSegments·minorSegments, F = 2V, χ = 0.
TriangleMesh makeTorus(
  int majorSegments, int minorSegments, double majorRadius = 1.0, double minorRadius = 0.35);

/// Axis-aligned cube [−1, 1]³ with an (n × n) grid on each face: V = 6n² + 2, F = 12n².
TriangleMesh makeCube(int n);

/// The surface of a slab of unit cubes, (2·holes + 1) × 3 × 1, with @p holes square holes
/// through it: a closed surface of genus @p holes (χ = 2 − 2·holes), each boundary square an
/// (n × n) grid. holes = 2 is a double torus; 0 is a box.
TriangleMesh makeSlabWithHoles(int holes, int n);

/// A copy of @p mesh whose vertices are moved by uniform noise in [−amplitude, amplitude]³.
TriangleMesh perturbVertices(const TriangleMesh& mesh, double amplitude, std::uint32_t seed);

} // namespace developability

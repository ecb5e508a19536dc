#pragma once
/// @file Rulings.h
/// The rulings of a (piecewise) developable surface as 3D polylines: a developable piece is
/// swept by straight lines (its rulings) along which the normal does not change (paper §4.1: the
/// eigenvector of the smallest eigenvalue of the normal covariance A_i, eq. 3, is the ruling
/// direction at a hinge vertex). Lines are traced across the flat region of the surface, along
/// the per-vertex ruling directions, seeded at a spacing and ended at the boundary (the seams of
/// a cut mesh), where the energy marks a seam, where the rulings disagree or turn, and near other
/// lines.

#include "developability/mesh/TriangleMesh.h"

#include <vector>

namespace developability
{

struct RulingsOptions
{
  /// Distance between neighbouring lines (seeds and the separation that ends a line), as a
  /// fraction of the bounding-box diagonal; > 0.
  double spacing = 0.02;
  /// A triangle with a corner whose energy (the flow's DevelopabilityEnergy) exceeds this is on
  /// a seam and carries no line (Seam Cut's default threshold); ≥ 0.
  double energyThreshold = 1e-3;
  /// The corner rulings of a triangle agree when every pair has |cos| at least this; the
  /// direction turns too much across an edge below it.
  double agreement = 0.99;
  /// A triangle is bent (and has rulings) when the normal of a triangle sharing one of its
  /// corners differs from its own by more than this angle, in degrees; a flat region has no
  /// rulings (any direction in it is straight).
  double bentAngle = 1.0;
};

/// One traced ruling.
struct RulingLine
{
  std::vector<Eigen::Vector3d> points; ///< the polyline, ≥ 2 points, on the surface
  /// Per segment (points[k] to points[k + 1]): the triangle it crosses, in which it is straight.
  std::vector<Index> faces;
  Index piece = -1;            ///< the piece (patchId) of its triangles, −1 without
  double length = 0.0;         ///< its length along the polyline
  double chordDeviation = 0.0; ///< the largest distance of a point from the chord
};

struct RulingsResult
{
  std::vector<RulingLine> lines;
  Index seeds = 0;           ///< seeds tried (triangle centres far enough from every line)
  Index usableTriangles = 0; ///< triangles that carry lines
};

/// Traces the rulings of @p mesh (manifold, consistently oriented) from the unit ruling direction
/// per vertex @p rulingDirection (sign arbitrary; zero where there is none, as on the boundary)
/// and the per-vertex @p energy (the line stops where it exceeds options.energyThreshold).
/// A triangle carries a line when it is bent (options.bentAngle), its three corners have a
/// ruling, energies within the threshold and pairwise |cos| ≥ options.agreement. Its rulings are a
/// pencil: the three corner rulings, as lines in the triangle's plane, are taken to meet in one
/// point (the least-squares point, possibly at infinity), and the ruling at a point of the
/// triangle is the line through it and that point, so that it is straight across the triangle and
/// exact on a cone (the rulings meet at the apex) and a cylinder (parallel). Seeds: the centres of
/// such triangles in index order, each at least one spacing from every line traced so far. From a
/// seed the line goes both ways, in a straight segment across each triangle to the edge it leaves
/// by, then on in the neighbour (the direction sign-aligned), and ends at a boundary edge, at a
/// triangle that carries no line, where the direction turns by more than acos(agreement), within
/// half a spacing of another line, or when it is longer than twice the diagonal. Lines shorter than
/// one spacing are dropped.
/// @p patchId (optional, one per face) labels each line with the piece of its seed triangle.
/// Throws InvalidInputError for mismatched sizes or bad options, TopologyError for a
/// non-manifold mesh.
RulingsResult traceRulings(const TriangleMesh& mesh, const Eigen::MatrixX3d& rulingDirection,
  const Eigen::VectorXd& energy, const std::vector<Index>* patchId, const RulingsOptions& options);

} // namespace developability

#pragma once
/// @file DistortionSlits.h
/// Distortion slits (step 5a of the file comment of Flatten.h), private to Core: the realized
/// scale of one flattened piece and the slit that relieves it, a path from the interior vertex of
/// largest |log scale| to the boundary through the most curved vertices.

#include "flatten/Pieces.h"

#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"

#include <vector>

namespace developability
{
namespace flatten
{

/// The realized log scale factor of a flattened piece.
struct PieceScale
{
  /// Per vertex of the mesh: ½ log(Σ area₂D / Σ area₃D) over its faces in the piece (as
  /// FlattenResult::logConformalFactor), 0 off the piece.
  Eigen::VectorXd logScale;
  double meanAbs = 0.0; ///< mean |log scale| over the piece's vertices
};

/// The log scale of @p piece of @p mesh (3D areas from @p geometry) in @p layout.
PieceScale measurePieceScale(const TriangleMesh& mesh, const FaceGeometry& geometry,
  const Piece& piece, const Eigen::MatrixX2d& layout);

/// The slit of @p piece (a disk of @p mesh, whose connectivity is @p connectivity): the halfedges
/// (into @p path, from the boundary back to the source) of the cheapest path from its interior
/// vertex of largest |log scale| (@p scale) through interior vertices to the boundary, an edge
/// ab costing |ab| / (½ (|Ω_a| + |Ω_b|) + 1e-5) (Ω: @p angleDefect), so that the slit follows
/// the curvature the piece's flattening has to absorb. Returns false when the piece has no
/// interior vertex or no such path.
bool findDistortionSlit(const TriangleMesh& mesh, const HalfedgeMesh& connectivity,
  const Piece& piece, const PieceScale& scale, const Eigen::VectorXd& angleDefect,
  std::vector<Index>& path);

} // namespace flatten
} // namespace developability

#pragma once
/// @file Bff.h
/// Boundary first flattening of one disk-shaped piece (Sawhney & Crane, "Boundary First
/// Flattening", ACM TOG 2017; steps 1–4 of the file comment of Flatten.h), private to Core.

#include "flatten/Pieces.h"

#include "developability/flatten/Flatten.h"
#include "developability/mesh/MeshGeometry.h"

#include <vector>

namespace developability
{
namespace flatten
{

/// Lays out one disk-shaped piece by BFF (file comment of Flatten.h; @p mode chooses the boundary
/// problem). Writes the 2D positions of the piece's vertices into @p layout; returns the closing
/// correction.
double flattenPiece(const TriangleMesh& mesh, const FaceGeometry& geometry, const Piece& piece,
  BoundaryMode mode, std::vector<Index>& local, Eigen::MatrixX2d& layout);

} // namespace flatten
} // namespace developability

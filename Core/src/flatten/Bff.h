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
/// correction. With BoundaryMode::BoundaryLengths and @p logScale, also the log scale
/// factors u of the piece's vertices into it (u = 0 on the boundary).
double flattenPiece(const TriangleMesh& mesh, const FaceGeometry& geometry, const Piece& piece,
  BoundaryMode mode, std::vector<Index>& local, Eigen::MatrixX2d& layout,
  Eigen::VectorXd* logScale = nullptr);

} // namespace flatten
} // namespace developability

#pragma once
/// @file Packing.h
/// The layout of the flattened pieces side by side (private to Core): each piece turned so that
/// its principal axis is horizontal, then a shelf packing.

#include "developability/mesh/TriangleMesh.h"

#include <vector>

namespace developability
{
namespace flatten
{

/// Moves the pieces of @p layout apart: @p pieceOfVertex gives each vertex's piece
/// 0 … @p numberOfPieces−1 (−1: isolated, not moved); @p pieceMargin is the gap between pieces
/// as a fraction of the largest piece's extent (FlattenOptions::pieceMargin).
void packPieces(const std::vector<Index>& pieceOfVertex, Index numberOfPieces, double pieceMargin,
  Eigen::MatrixX2d& layout);

} // namespace flatten
} // namespace developability

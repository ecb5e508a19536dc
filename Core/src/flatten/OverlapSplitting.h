#pragma once
/// @file OverlapSplitting.h
/// Overlap splitting (step 5 of the file comment of Flatten.h), private to Core: while a piece's
/// layout overlaps itself, it is split along a short interior path between two crossing boundary
/// segments and flattened again; afterwards the splits that turn out unnecessary are glued back.

#include <functional>
#include "flatten/Pieces.h"

#include "developability/flatten/Flatten.h"

#include <utility>
#include <vector>

namespace developability
{
namespace flatten
{

/// What overlap splitting and re-gluing made of one piece.
struct PieceOutcome
{
  TriangleMesh mesh;                     ///< the piece cut along its kept splits; face i = face i
  std::vector<Index> originalVertex;     ///< per vertex of mesh: the vertex of the piece it copies
  Eigen::MatrixX2d layout;               ///< per vertex of mesh (each part at its own place)
  PieceSet set;                          ///< the parts
  std::vector<double> closingCorrection; ///< per part
  std::vector<std::vector<std::pair<Index, Index>>> crossings; ///< per part
  Index overlapSplits = 0;
  Index regluedSplits = 0;
  Index distortionSlits = 0;
};

/// Flattens one disk (a piece, as a mesh of its own) and, while a part of it overlaps itself,
/// splits that part between two crossing boundary segments; then glues back the splits that
/// turn out unnecessary (step 5 of the file comment of Flatten.h).
/// @p initialCornerLayout (3 rows per face, or none): the piece's layout per face corner when it
/// is known already (crack gluing's last flattening), with its closing correction.
/// @p aborted (may be empty) is asked before every slit and split (each a new flattening); true
/// throws OperationAborted.
PieceOutcome splitAndFlatten(const TriangleMesh& mesh, const FlattenOptions& options,
  const Eigen::MatrixX2d& initialCornerLayout, double initialClosingCorrection,
  const std::function<bool()>& aborted = {});

} // namespace flatten
} // namespace developability

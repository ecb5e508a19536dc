#pragma once
/// @file CutPieces.h
/// The pieces of the seam cut (§4.4, step 5 of SeamCut.h): their numbering and the check that
/// every piece is a topological disk.

#include "developability/cut/SeamCut.h"
#include "developability/mesh/HalfedgeMesh.h"

#include <vector>

namespace developability
{
namespace cut
{

/// Sets result.patchId and result.numberOfPieces: faces joined by uncut interior edges of
/// @p connectivity form one piece, pieces numbered by their smallest face (§4.4).
void numberPieces(
  const HalfedgeMesh& connectivity, const std::vector<char>& onCut, SeamCutResult& result);

/// Throws std::logic_error unless every piece of the cut mesh @p result.mesh has Euler
/// characteristic 1 and one boundary loop (§4.4).
void checkPiecesAreDisks(const SeamCutResult& result);

} // namespace cut
} // namespace developability

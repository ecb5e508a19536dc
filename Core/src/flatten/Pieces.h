#pragma once
/// @file Pieces.h
/// The pieces of a mesh for Flatten (private to Core): their faces, counter-clockwise boundary
/// loops and interior vertices, the check that each is a disk, a piece as a mesh of its own, and
/// the loop that processes pieces in parallel.

#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/TriangleMesh.h"

#include <exception>
#include <vector>

namespace developability
{
namespace flatten
{

/// One piece: its faces, its boundary loop counter-clockwise (interior on the left), its
/// interior vertices.
struct Piece
{
  std::vector<Index> faces;
  std::vector<Index> boundary; ///< counter-clockwise
  std::vector<Index> interior;
};

/// The pieces of a mesh (connected components through shared vertices, numbered by their
/// smallest face), each checked to be a disk, with its counter-clockwise boundary loop.
struct PieceSet
{
  std::vector<Piece> pieces;
  std::vector<Index> patchId;       ///< per face
  std::vector<Index> pieceOfVertex; ///< per vertex, −1 when isolated
};

/// The pieces of @p mesh, whose connectivity is @p connectivity. Throws InvalidInputError naming
/// the first piece that is not a topological disk (Euler characteristic and boundary loops).
PieceSet findPieces(const TriangleMesh& mesh, const HalfedgeMesh& connectivity);

/// Runs @p process(p) for every piece p of @p set: pieces with fewer than 50,000 interior
/// vertices in parallel (each on its own, so the results do not depend on the threads), larger
/// ones one after the other outside any parallel region (CHOLMOD, which factorizes them, spins
/// inside one: measured 11.5 s instead of 3.5 s on 327k triangles). The first exception is
/// rethrown.
template <typename Process>
void forEachPiece(const PieceSet& set, Process process)
{
  std::vector<Index> small, large;
  for (Index p = 0; p < static_cast<Index>(set.pieces.size()); ++p)
  {
    (set.pieces[p].interior.size() >= 50000 ? large : small).push_back(p);
  }
  for (const Index p : large)
  {
    process(p);
  }
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1)
  for (Index k = 0; k < static_cast<Index>(small.size()); ++k)
  {
    try
    {
      process(small[k]);
    }
    catch (...)
    {
#pragma omp critical(developabilityFlattenFailure)
      if (!failure)
      {
        failure = std::current_exception();
      }
    }
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

/// A part of a mesh as a mesh of its own: the given faces (in that order) over their vertices,
/// numbered in increasing order of the mesh's vertex numbers (so that "smaller" agrees).
struct Submesh
{
  TriangleMesh mesh;
  std::vector<Index> vertexOf; ///< per submesh vertex, the vertex of the whole mesh
};

/// The faces @p faces of @p mesh as a Submesh.
Submesh extractSubmesh(const TriangleMesh& mesh, const std::vector<Index>& faces);

} // namespace flatten
} // namespace developability

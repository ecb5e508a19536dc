#include "cut/CutPieces.h"
#include "mesh/DisjointSets.h"

#include <stdexcept>
#include <string>

namespace developability
{
namespace cut
{

void numberPieces(
  const HalfedgeMesh& connectivity, const std::vector<char>& onCut, SeamCutResult& result)
{
  const Index nF = connectivity.numberOfFaces();
  const Index nE = connectivity.numberOfEdges();
  DisjointSets pieceSets(nF);
  for (Index e = 0; e < nE; ++e)
  {
    if (!onCut[e] && !connectivity.isBoundaryEdge(e))
    {
      pieceSets.unite(connectivity.face(2 * e), connectivity.face(2 * e + 1));
    }
  }
  result.patchId.assign(static_cast<size_t>(nF), -1);
  std::vector<Index> pieceOfRoot(static_cast<size_t>(nF), -1);
  for (Index f = 0; f < nF; ++f)
  {
    const Index root = pieceSets.find(f); // the smallest face of the piece: ids by first face
    if (pieceOfRoot[root] < 0)
    {
      pieceOfRoot[root] = result.numberOfPieces++;
    }
    result.patchId[f] = pieceOfRoot[root];
  }
}

void checkPiecesAreDisks(const SeamCutResult& result)
{
  const Index nF = result.mesh.numberOfFaces();
  const Index nOut = result.mesh.numberOfVertices();
  const HalfedgeMesh cut(result.mesh.faces, nOut); // cannot fail: wedges are manifold fans
  const Index pieces = result.numberOfPieces;
  std::vector<Index> euler(static_cast<size_t>(pieces), 0), loops(static_cast<size_t>(pieces), 0);
  for (Index f = 0; f < nF; ++f)
  {
    ++euler[result.patchId[f]];
  }
  for (Index w = 0; w < nOut; ++w)
  {
    const Index h = cut.vertexHalfedge(w);
    if (h >= 0)
    {
      ++euler[result.patchId[cut.face(h)]];
    }
  }
  std::vector<char> seen(static_cast<size_t>(cut.numberOfHalfedges()), 0);
  for (Index e = 0; e < cut.numberOfEdges(); ++e)
  {
    const Index h = cut.isBoundaryHalfedge(2 * e) ? 2 * e + 1 : 2 * e;
    --euler[result.patchId[cut.face(h)]];
  }
  for (Index h = 0; h < cut.numberOfHalfedges(); ++h)
  {
    if (!cut.isBoundaryHalfedge(h) || seen[h])
    {
      continue;
    }
    ++loops[result.patchId[cut.face(cut.twin(h))]];
    for (Index b = h; !seen[b]; b = cut.next(b))
    {
      seen[b] = 1;
    }
  }
  for (Index p = 0; p < pieces; ++p)
  {
    if (euler[p] != 1 || loops[p] != 1)
    {
      throw std::logic_error("internal error: seam cut piece " + std::to_string(p) +
        " is not a disk (Euler characteristic " + std::to_string(euler[p]) + ", " +
        std::to_string(loops[p]) + " boundary loops); please report this mesh");
    }
  }
}

} // namespace cut
} // namespace developability

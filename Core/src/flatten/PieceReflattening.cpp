#include "flatten/Distortion.h"
#include "flatten/DistortionSlits.h"
#include "flatten/OrderedHash.h"
#include "flatten/PieceMerger.h"
#include "flatten/Pieces.h"
#include "flatten/TrialLayout.h"

#include "developability/mesh/MeshGeometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace developability
{
namespace flatten
{
namespace merging
{

Index PieceMerger::reflattenPass(double budget, BoundaryMode mode)
{
  Index merges = 0;
  for (const Index s : indexLoopEdges())
  {
    if (touched_[s])
    {
      continue;
    }
    for (const Arc& arc : arcsOf(s))
    {
      if (tryReflatten(s, arc, budget, mode))
      {
        ++merges;
        break;
      }
    }
  }
  return merges;
}

bool PieceMerger::tryReflatten(Index s, const Arc& arc, double budget, BoundaryMode mode)
{
  Group& small = groups_[s];
  Group& large = groups_[arc.partner];
  const Index nS = static_cast<Index>(small.loop.size());
  const Index nB = static_cast<Index>(large.loop.size());
  const Index k = std::min<Index>(arc.edges, std::min(nS, nB) - 1);
  if (k < 1 || nS + nB - 2 * k < 3)
  {
    return false;
  }
  // Never across a fold (as the first stage).
  for (Index i = 0; i < k; ++i)
  {
    if (foldsAcross(small, large, arc, i))
    {
      return false;
    }
  }
  // The union as a mesh of its own: the small piece's arc vertices welded to the large one's.
  TriangleMesh& mesh = result_.mesh;
  std::unordered_map<Index, Index> weld;
  for (Index i = 0; i <= k; ++i)
  {
    weld[loopVertex(small, arc.sStart + i)] = loopVertex(large, arc.bStart + 1 - i);
  }
  const auto welded = [&](Index v)
  {
    const auto found = weld.find(v);
    return found == weld.end() ? v : found->second;
  };
  std::vector<Index> faces = large.faces;
  faces.insert(faces.end(), small.faces.begin(), small.faces.end());
  std::unordered_map<Index, Index> localOf;
  std::vector<Index> globalOf;
  TriangleMesh together;
  together.faces.resize(static_cast<Index>(faces.size()), 3);
  OrderedHash hash;
  for (Index q = 0; q < static_cast<Index>(faces.size()); ++q)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Index v = welded(mesh.faces(faces[q], c));
      hash.add(static_cast<std::uint64_t>(v));
      const auto [entry, added] = localOf.emplace(v, static_cast<Index>(globalOf.size()));
      if (added)
      {
        globalOf.push_back(v);
      }
      together.faces(q, c) = entry->second;
    }
  }
  if (rejectedUnions_.count(hash.value()) != 0)
  {
    return false; // a collision (probability about 2⁻⁶⁴) could only miss a merge
  }
  const auto reject = [&]()
  {
    rejectedUnions_.insert(hash.value());
    return false;
  };
  together.vertices.resize(static_cast<Index>(globalOf.size()), 3);
  for (Index v = 0; v < static_cast<Index>(globalOf.size()); ++v)
  {
    together.vertices.row(v) = mesh.vertices.row(globalOf[v]);
  }
  TrialLayout trial;
  if (!flattenAsOnePiece(together, mode, trial) || trial.boundaryCrossings > 0 ||
    trial.flippedTriangles > 0)
  {
    return reject();
  }
  Piece piece;
  piece.faces.resize(faces.size());
  std::iota(piece.faces.begin(), piece.faces.end(), 0);
  const PieceScale scale = measurePieceScale(together,
    computeFaceGeometry(together.vertices, together.faces), piece, trial.positions);
  if (!(scale.meanAbs <= budget) || !(scale.logScale.cwiseAbs().maxCoeff() <= 10.0 * budget))
  {
    return reject();
  }

  // Kept: the small piece's faces point to the welded vertices, the union takes its new layout.
  for (const Index f : small.faces)
  {
    for (int c = 0; c < 3; ++c)
    {
      mesh.faces(f, c) = welded(mesh.faces(f, c));
    }
  }
  for (Index v = 0; v < static_cast<Index>(globalOf.size()); ++v)
  {
    result_.layout.row(globalOf[v]) = trial.positions.row(v);
  }
  for (Index i = 0; i <= k; ++i)
  {
    weldVertex(loopVertex(small, arc.sStart + i), loopVertex(large, arc.bStart + 1 - i));
  }
  large.faces = std::move(faces);
  large.loop.clear();
  for (const Index v : trial.boundary)
  {
    large.loop.push_back(globalOf[v]);
  }
  large.area += small.area;
  large.smallestFace = std::min(large.smallestFace, small.smallestFace);
  large.worstLogArea = 0.0;
  large.worstQuasiConformal = 1.0;
  for (const Index f : large.faces)
  {
    const TriangleMap map = measureTriangleMap(mesh, result_.layout, f);
    large.worstLogArea = std::max(large.worstLogArea, std::abs(0.5 * std::log(map.areaRatio)));
    large.worstQuasiConformal = std::max(large.worstQuasiConformal, map.quasiConformal);
  }
  large.closingCorrection = trial.closingCorrection;
  retire(s, arc.partner);
  return true;
}

} // namespace merging
} // namespace flatten
} // namespace developability

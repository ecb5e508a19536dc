#include "flatten/CrackZipper.h"

#include "developability/mesh/MeshGeometry.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <vector>

namespace developability
{
namespace flatten
{
namespace
{

constexpr double pi = 3.14159265358979323846;

/// Rings of faces around a crack's last ends whose log scale is re-solved after each gluing, and
/// the most pairs a crack is zipped by (the rest of the piece keeps the u of the last whole-piece
/// flattening, so the error grows with the pairs zipped). Measured on a 66k-vertex piece against
/// its whole-piece flattening: the gaps of a crack's pairs come out 1–2 % short for its first 7
/// pairs and 5–8 % for pairs 8–20, then 25 % by pair 40 (12 rings: 3–12 %, then 60 % by pair 40;
/// 96 rings: within 0.1 %), at about 2 ms a gluing step.
constexpr int patchRings = 24;
constexpr Index maximumPairsPerCrack = 20;
/// The patch covers the rings around the crack's last ends, at most this many (its cost bounded).
constexpr size_t patchSeeds = 8;

/// The piece with the cracks zipped so far: its faces (merged copies renamed), per vertex its
/// faces, whether it is on the boundary, and its log scale u (CrackZipper.h).
class CrackZipper
{
public:
  CrackZipper(const TriangleMesh& piece, const std::vector<Index>& identity,
    const std::vector<Index>& loop, const Eigen::VectorXd& logScale, double crackTolerance)
    : mesh_(piece)
    , identity_(identity)
    , loop_(loop)
    , crackTolerance_(crackTolerance)
    , geometry_(computeFaceGeometry(piece.vertices, piece.faces))
    , logScale_(logScale)
    , facesOf_(static_cast<size_t>(piece.numberOfVertices()))
    , onBoundary_(static_cast<size_t>(piece.numberOfVertices()), 0)
    , claimed_(static_cast<size_t>(piece.numberOfVertices()), 0)
    , vertexStamp_(static_cast<size_t>(piece.numberOfVertices()), 0)
    , faceStamp_(static_cast<size_t>(piece.numberOfFaces()), 0)
    , unknownOf_(static_cast<size_t>(piece.numberOfVertices()), -1)
    , remaining_(static_cast<Index>(loop.size()))
  {
    for (Index f = 0; f < piece.numberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        facesOf_[piece.faces(f, c)].push_back(f);
      }
    }
    for (const Index v : loop)
    {
      onBoundary_[v] = 1;
    }
  }

  std::vector<Crack> zipAll(const std::vector<char>& failedTip)
  {
    std::vector<Crack> cracks;
    const Index n = static_cast<Index>(loop_.size());
    for (Index t = 0; t < n; ++t)
    {
      const Index tip = loop_[t];
      const Index before = loop_[(t + n - 1) % n], after = loop_[(t + 1) % n];
      if (failedTip[tip] || claimed_[tip] || before == after ||
        identity_[before] != identity_[after])
      {
        continue;
      }
      Crack crack = zip(t);
      if (!crack.pairs.empty())
      {
        cracks.push_back(std::move(crack));
      }
    }
    return cracks;
  }

private:
  /// Zips the crack whose tip is loop_[t] as far as it goes.
  Crack zip(Index t)
  {
    const Index n = static_cast<Index>(loop_.size());
    const auto loopAt = [&](Index k) { return loop_[((t + k) % n + n) % n]; };
    Crack crack;
    crack.tip = loop_[t];
    Index end = crack.tip; // the crack's current end: its tip, then the last glued vertex
    std::vector<Index> seeds; // its last ends (the current one last): the patch's middle
    for (;;)
    {
      if (seeds.size() == patchSeeds)
      {
        seeds.erase(seeds.begin());
      }
      seeds.push_back(end);
      if (!solvePatch(seeds))
      {
        break;
      }
      // The boundary curve from the end outwards: edge end → b₁ along +x, each next edge turned
      // by k̃ at the vertex between (BFF §4.3, without the closing correction).
      Index previousA = end, previousB = end;
      Eigen::Vector2d pointA = Eigen::Vector2d::Zero(), pointB = Eigen::Vector2d::Zero();
      double directionA = -targetCurvature(end), directionB = 0.0;
      std::vector<std::pair<Index, Index>> found;
      double length = 0.0;
      for (;;)
      {
        const Index k = static_cast<Index>(crack.pairs.size() + found.size()) + 1;
        const Index a = loopAt(-k), b = loopAt(k);
        if (k > maximumPairsPerCrack || remaining_ - 2 < 3 || a == b ||
          identity_[a] != identity_[b] || claimed_[a] || claimed_[b])
        {
          break;
        }
        const double edgeA = (mesh_.vertices.row(a) - mesh_.vertices.row(previousA)).norm();
        const double edgeB = (mesh_.vertices.row(b) - mesh_.vertices.row(previousB)).norm();
        pointA -= edgeA * Eigen::Vector2d(std::cos(directionA), std::sin(directionA));
        pointB += edgeB * Eigen::Vector2d(std::cos(directionB), std::sin(directionB));
        if (!((pointA - pointB).norm() <= crackTolerance_ * edgeA))
        {
          break; // apart, or not finite (a degenerate corner on the way)
        }
        const Index faceA = faceWith(previousA, a), faceB = faceWith(previousB, b);
        if (faceA < 0 || faceB < 0 || faceA == faceB ||
          geometry_.normals.row(faceA).dot(geometry_.normals.row(faceB)) < foldNormalCosine)
        {
          break; // gluing would make a fold inside the piece
        }
        found.emplace_back(std::min(a, b), std::max(a, b));
        length += edgeA;
        remaining_ -= 2;
        claimed_[a] = claimed_[b] = 1;
        if (!starInPatch(a) || !starInPatch(b))
        {
          break; // the curve beyond needs k̃ there: after this pair is glued
        }
        directionA -= targetCurvature(a);
        directionB += targetCurvature(b);
        previousA = a;
        previousB = b;
      }
      if (found.empty())
      {
        break;
      }
      claimed_[crack.tip] = 1;
      onBoundary_[end] = 0;
      for (const auto& [kept, gone] : found)
      {
        merge(kept, gone);
        onBoundary_[kept] = 0;
        onBoundary_[gone] = 0;
      }
      end = found.back().first;
      onBoundary_[end] = 1; // the new end, between the next pair
      crack.pairs.insert(crack.pairs.end(), found.begin(), found.end());
      crack.length += length;
    }
    return crack;
  }

  /// Marks the faces within patchRings rings of @p seeds (faceStamp_ == stamp_) and re-solves
  /// A_II u_I = −Ω_I on its vertices off the boundary whose faces all lie in it, with u = 0 on
  /// the boundary and the last known u at the patch's other vertices. False when the solve fails.
  bool solvePatch(const std::vector<Index>& seeds)
  {
    ++stamp_;
    std::vector<Index> faces, frontier, next, vertices;
    for (const Index v : seeds)
    {
      if (vertexStamp_[v] != stamp_)
      {
        vertexStamp_[v] = stamp_;
        frontier.push_back(v);
        vertices.push_back(v);
      }
    }
    for (int r = 0; r < patchRings && !frontier.empty(); ++r)
    {
      next.clear();
      for (const Index v : frontier)
      {
        for (const Index f : facesOf_[v])
        {
          if (faceStamp_[f] == stamp_)
          {
            continue;
          }
          faceStamp_[f] = stamp_;
          faces.push_back(f);
          for (int c = 0; c < 3; ++c)
          {
            const Index u = mesh_.faces(f, c);
            if (vertexStamp_[u] != stamp_)
            {
              vertexStamp_[u] = stamp_;
              next.push_back(u);
              vertices.push_back(u);
            }
          }
        }
      }
      frontier.swap(next);
    }
    std::sort(vertices.begin(), vertices.end()); // the same numbering in every run
    std::vector<Index> unknowns;
    for (const Index v : vertices)
    {
      if (!onBoundary_[v] && starInPatch(v))
      {
        unknownOf_[v] = static_cast<Index>(unknowns.size());
        unknowns.push_back(v);
      }
    }
    bool solved = true;
    if (!unknowns.empty())
    {
      // Row i: Σ_j A_ij u_j = −Ω_i = Σθ_i − 2π, the known u (boundary 0, the rest of the piece
      // its last value) moved to the right-hand side.
      const Index m = static_cast<Index>(unknowns.size());
      Eigen::VectorXd rhs = Eigen::VectorXd::Constant(m, -2.0 * pi);
      std::vector<Eigen::Triplet<double>> triplets;
      triplets.reserve(6 * faces.size());
      for (const Index f : faces)
      {
        for (int c = 0; c < 3; ++c)
        {
          const Index i = mesh_.faces(f, (c + 1) % 3), j = mesh_.faces(f, (c + 2) % 3);
          // ½ cot of the corner opposite ij
          const double w = 0.5 / std::tan(geometry_.angles(f, c));
          const Index ui = unknownOf_[i], uj = unknownOf_[j];
          if (ui >= 0)
          {
            rhs[ui] += geometry_.angles(f, (c + 1) % 3); // each face adds i's corner once, here
            triplets.emplace_back(ui, ui, w);
            if (uj >= 0)
            {
              triplets.emplace_back(ui, uj, -w);
            }
            else
            {
              rhs[ui] += w * scaleAt(j);
            }
          }
          if (uj >= 0)
          {
            triplets.emplace_back(uj, uj, w);
            if (ui >= 0)
            {
              triplets.emplace_back(uj, ui, -w);
            }
            else
            {
              rhs[uj] += w * scaleAt(i);
            }
          }
        }
      }
      Eigen::SparseMatrix<double> matrix(m, m);
      matrix.setFromTriplets(triplets.begin(), triplets.end());
      const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(matrix);
      Eigen::VectorXd u;
      solved = solver.info() == Eigen::Success;
      if (solved)
      {
        u = solver.solve(rhs);
        solved = u.allFinite();
      }
      if (solved)
      {
        for (Index k = 0; k < m; ++k)
        {
          logScale_[unknowns[k]] = u[k];
        }
      }
    }
    for (const Index v : unknowns)
    {
      unknownOf_[v] = -1;
    }
    return solved;
  }

  bool starInPatch(Index v) const
  {
    return std::all_of(facesOf_[v].begin(), facesOf_[v].end(),
      [&](Index f) { return faceStamp_[f] == stamp_; });
  }

  /// k̃_v = k_v + (A_BI u_I)_v = π − Σθ_v − Σ_j ½(cot α + cot β) u_j at a boundary vertex @p v
  /// whose faces all lie in the patch.
  double targetCurvature(Index v) const
  {
    double curvature = pi;
    for (const Index f : facesOf_[v])
    {
      for (int c = 0; c < 3; ++c)
      {
        if (mesh_.faces(f, c) != v)
        {
          continue;
        }
        curvature -= geometry_.angles(f, c);
        // The edges v–j and v–k of this face, weighted by the cotangents of their opposite
        // corners.
        const Index j = mesh_.faces(f, (c + 1) % 3), k = mesh_.faces(f, (c + 2) % 3);
        curvature -= 0.5 / std::tan(geometry_.angles(f, (c + 2) % 3)) * scaleAt(j);
        curvature -= 0.5 / std::tan(geometry_.angles(f, (c + 1) % 3)) * scaleAt(k);
      }
    }
    return curvature;
  }

  double scaleAt(Index v) const { return onBoundary_[v] ? 0.0 : logScale_[v]; }

  /// A face of the working mesh with both @p u and @p v (−1: none).
  Index faceWith(Index u, Index v) const
  {
    for (const Index f : facesOf_[u])
    {
      for (int c = 0; c < 3; ++c)
      {
        if (mesh_.faces(f, c) == v)
        {
          return f;
        }
      }
    }
    return -1;
  }

  /// Glues @p gone onto @p kept in the working mesh.
  void merge(Index kept, Index gone)
  {
    for (const Index f : facesOf_[gone])
    {
      for (int c = 0; c < 3; ++c)
      {
        if (mesh_.faces(f, c) == gone)
        {
          mesh_.faces(f, c) = kept;
        }
      }
      facesOf_[kept].push_back(f);
    }
    facesOf_[gone].clear();
  }

  TriangleMesh mesh_;
  const std::vector<Index>& identity_;
  const std::vector<Index>& loop_;
  const double crackTolerance_;
  /// Per face its normal and corner angles, unchanged by gluing (the copies coincide).
  const FaceGeometry geometry_;
  Eigen::VectorXd logScale_;
  std::vector<std::vector<Index>> facesOf_;
  std::vector<char> onBoundary_, claimed_;
  std::vector<unsigned> vertexStamp_, faceStamp_;
  unsigned stamp_ = 0;
  std::vector<Index> unknownOf_;
  Index remaining_; ///< boundary length left after zipping the cracks so far
};

} // namespace

std::vector<Crack> zipCracksOnPatches(const TriangleMesh& piece,
  const std::vector<Index>& identity, const std::vector<Index>& loop,
  const Eigen::VectorXd& logScale, const std::vector<char>& failedTip, double crackTolerance)
{
  return CrackZipper(piece, identity, loop, logScale, crackTolerance).zipAll(failedTip);
}

} // namespace flatten
} // namespace developability

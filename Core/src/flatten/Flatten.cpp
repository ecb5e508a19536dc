#include "developability/flatten/Flatten.h"
#include "mesh/DisjointSets.h"

#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/cut/MeshCut.h"
#include "developability/mesh/MeshGeometry.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#ifdef DEVELOPABILITY_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <optional>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace developability
{
namespace
{

constexpr double pi = 3.14159265358979323846;

/// One piece: its faces, its boundary loop counter-clockwise (interior on the left), its
/// interior vertices.
struct Piece
{
  std::vector<Index> faces;
  std::vector<Index> boundary; ///< counter-clockwise
  std::vector<Index> interior;
};

/// cot of the angle between @p a and @p b.
double cotangent(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return a.dot(b) / a.cross(b).norm();
}

/// The one factorization of a piece's interior Laplacian block A_II, reused for every solve:
/// for large pieces CHOLMOD's supernodal Cholesky when the build has it (libsuitesparse-dev;
/// measured on a 655k-vertex piece: 15 s instead of 38.5 s for the whole flattening), ordered by
/// AMD alone (on that piece with OpenBLAS: analysis 1.0–1.2 s + factorization 5.4 s, against
/// 4.7–6.7 s + 3.3–3.8 s for CHOLMOD's default, which also tries METIS), else — and
/// for small pieces, where CHOLMOD's set-up costs more than it saves (the bunny's 99 pieces:
/// 1.16 s instead of 0.60 s), or when A_II is not positive definite — Eigen's SimplicialLDLT.
class InteriorSolver
{
public:
  void compute(const Eigen::SparseMatrix<double>& matrix)
  {
#ifdef DEVELOPABILITY_HAS_CHOLMOD
    if (matrix.rows() >= 50000)
    {
      cholmod_.cholmod().nmethods = 1;
      cholmod_.cholmod().method[0].ordering = CHOLMOD_AMD;
      cholmod_.compute(matrix);
      useCholmod_ = cholmod_.info() == Eigen::Success;
      if (useCholmod_)
      {
        return;
      }
    }
#endif
    ldlt_.compute(matrix);
    if (ldlt_.info() != Eigen::Success)
    {
      throw SolverError("Flatten: the Cholesky factorization of the cotan Laplacian failed");
    }
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs)
  {
#ifdef DEVELOPABILITY_HAS_CHOLMOD
    if (useCholmod_)
    {
      return cholmod_.solve(rhs);
    }
#endif
    return ldlt_.solve(rhs);
  }

private:
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
#ifdef DEVELOPABILITY_HAS_CHOLMOD
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> cholmod_;
  bool useCholmod_ = false;
#endif
};

/// Lays out one disk-shaped piece by BFF (file comment of Flatten.h; @p mode chooses the boundary
/// problem). Writes the 2D positions of the piece's vertices into @p layout; returns the closing
/// correction.
double flattenPiece(const TriangleMesh& mesh, const FaceGeometry& geometry, const Piece& piece,
  BoundaryMode mode, std::vector<Index>& local, Eigen::MatrixX2d& layout)
{
  const Index nB = static_cast<Index>(piece.boundary.size());
  const Index nI = static_cast<Index>(piece.interior.size());
  // Local numbering: interior 0 … nI−1, then boundary nI … nI+nB−1.
  for (Index k = 0; k < nI; ++k)
  {
    local[piece.interior[k]] = k;
  }
  for (Index k = 0; k < nB; ++k)
  {
    local[piece.boundary[k]] = nI + k;
  }
  const Index n = nI + nB;

  // Cotan Laplacian A (positive semi-definite), its lower triangle only (the solvers read no
  // more; row > column in the local numbering puts A_BI in it), and the angle sums.
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(piece.faces.size() * 3 + static_cast<size_t>(n));
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd angleSum = Eigen::VectorXd::Zero(n);
  for (const Index f : piece.faces)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Index i = mesh.faces(f, c), j = mesh.faces(f, (c + 1) % 3),
                  k = mesh.faces(f, (c + 2) % 3);
      // The corner at k is opposite edge ij: weight ½ cot θ_k.
      const Eigen::Vector3d a = (mesh.vertices.row(i) - mesh.vertices.row(k)).transpose();
      const Eigen::Vector3d b = (mesh.vertices.row(j) - mesh.vertices.row(k)).transpose();
      const double w = 0.5 * cotangent(a, b);
      const Index li = local[i], lj = local[j];
      triplets.emplace_back(std::max(li, lj), std::min(li, lj), -w);
      diagonal[li] += w;
      diagonal[lj] += w;
      angleSum[local[i]] += geometry.angles(f, c);
    }
  }
  for (Index k = 0; k < n; ++k)
  {
    triplets.emplace_back(k, k, diagonal[k]);
  }
  Eigen::SparseMatrix<double> laplacian(n, n); // lower triangle
  laplacian.setFromTriplets(triplets.begin(), triplets.end());
  triplets = {};
  const Eigen::SparseMatrix<double> interiorBlock = laplacian.topLeftCorner(nI, nI);
  const Eigen::SparseMatrix<double> boundaryInterior = laplacian.bottomLeftCorner(nB, nI);
  const Eigen::SparseMatrix<double> interiorBoundary = boundaryInterior.transpose();

  InteriorSolver solver;
  if (nI > 0)
  {
    solver.compute(interiorBlock);
  }

  const Eigen::VectorXd angleDefect = 2.0 * pi - angleSum.head(nI).array();
  const Eigen::VectorXd geodesicCurvature = pi - angleSum.tail(nB).array();
  // 3D boundary edge lengths: edge m runs from boundary[m] to boundary[m+1].
  Eigen::VectorXd length(nB);
  for (Index m = 0; m < nB; ++m)
  {
    length[m] = (mesh.vertices.row(piece.boundary[(m + 1) % nB]) -
      mesh.vertices.row(piece.boundary[m]))
                  .norm();
  }
  Eigen::VectorXd targetCurvature = geodesicCurvature;
  if (mode == BoundaryMode::BoundaryLengths)
  {
    // Dirichlet-to-Neumann: u_B = 0, A_II u_I = −Ω_I, k̃_B = k_B + A_BI u_I; lengths unchanged.
    if (nI > 0)
    {
      const Eigen::VectorXd logScale = solver.solve(-angleDefect);
      if (!logScale.allFinite())
      {
        throw SolverError("Flatten: the Poisson solve for the scale factors failed");
      }
      targetCurvature += boundaryInterior * logScale;
    }
  }
  else
  {
    // Neumann-to-Dirichlet: k̃ = k + (2π − Σk) · dual length / Σ dual length (Gauss–Bonnet:
    // 2π − Σk = ΣΩ_I), then A u = (−Ω_I, k̃_B − k_B), whose right-hand side sums to zero, solved
    // with the last boundary vertex pinned (A minus that row and column is positive definite on
    // a connected piece), u shifted to zero mean on the boundary, ℓ̃ = e^{(u_a+u_b)/2} ℓ.
    Eigen::VectorXd dual(nB);
    for (Index m = 0; m < nB; ++m)
    {
      dual[m] = 0.5 * (length[(m + nB - 1) % nB] + length[m]);
    }
    targetCurvature += (2.0 * pi - geodesicCurvature.sum()) / dual.sum() * dual;
    Eigen::VectorXd rhs(n);
    rhs.head(nI) = -angleDefect;
    rhs.tail(nB) = targetCurvature - geodesicCurvature;
    Eigen::VectorXd logScale = Eigen::VectorXd::Zero(n);
    if (n > 1)
    {
      const Eigen::SparseMatrix<double> pinned = laplacian.topLeftCorner(n - 1, n - 1);
      InteriorSolver neumann;
      neumann.compute(pinned);
      logScale.head(n - 1) = neumann.solve(rhs.head(n - 1));
      if (!logScale.allFinite())
      {
        throw SolverError("Flatten: the Neumann solve for the boundary scale factors failed");
      }
    }
    const Eigen::VectorXd boundaryScale =
      logScale.tail(nB).array() - logScale.tail(nB).mean();
    for (Index m = 0; m < nB; ++m)
    {
      length[m] *= std::exp(0.5 * (boundaryScale[m] + boundaryScale[(m + 1) % nB]));
    }
  }

  // The boundary curve: edge m, of length length[m], its tangent turned by the target curvature
  // at boundary[m] (edge 0 points along +x).
  Eigen::MatrixX2d tangent(nB, 2);
  double direction = 0.0;
  for (Index m = 0; m < nB; ++m)
  {
    if (m > 0)
    {
      direction += targetCurvature[m];
    }
    tangent(m, 0) = std::cos(direction);
    tangent(m, 1) = std::sin(direction);
  }
  // Closing (BFF §4.3): ℓ* = ℓ̃ − diag(ℓ̃) T λ with (Tᵀ diag(ℓ̃) T) λ = Tᵀ ℓ̃.
  const Eigen::Matrix2d gram = tangent.transpose() * length.asDiagonal() * tangent;
  const Eigen::Vector2d gap = tangent.transpose() * length;
  const Eigen::Vector2d multiplier = gram.ldlt().solve(gap);
  const Eigen::VectorXd closed = length - (length.asDiagonal() * (tangent * multiplier)).eval();
  const double correction = (closed - length).norm() / length.norm();
  Eigen::MatrixX2d boundaryPositions(nB, 2);
  Eigen::RowVector2d point = Eigen::RowVector2d::Zero();
  for (Index m = 0; m < nB; ++m)
  {
    boundaryPositions.row(m) = point;
    point += closed[m] * tangent.row(m);
  }

  // Harmonic extension of both coordinates: A_II x_I = −A_IB x_B.
  Eigen::MatrixX2d interiorPositions(nI, 2);
  if (nI > 0)
  {
    const Eigen::MatrixX2d rhs = -(interiorBoundary * boundaryPositions);
    for (int c = 0; c < 2; ++c)
    {
      interiorPositions.col(c) = solver.solve(rhs.col(c));
    }
    if (!interiorPositions.allFinite())
    {
      throw SolverError("Flatten: the harmonic extension failed");
    }
  }
  for (Index k = 0; k < nI; ++k)
  {
    layout.row(piece.interior[k]) = interiorPositions.row(k);
  }
  for (Index k = 0; k < nB; ++k)
  {
    layout.row(piece.boundary[k]) = boundaryPositions.row(k);
  }
  return correction;
}

/// Twice the signed area of (a, b, c).
double orientation(
  const Eigen::RowVector2d& a, const Eigen::RowVector2d& b, const Eigen::RowVector2d& c)
{
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// Whether segments ab and cd cross properly: each separates the other's ends by more than a
/// rounding-level margin. Segments that only touch or lie on each other (the two sides of a slit
/// whose layout closed up, a crack) do not count: the pattern can still be cut out.
bool segmentsCross(const Eigen::RowVector2d& a, const Eigen::RowVector2d& b,
  const Eigen::RowVector2d& c, const Eigen::RowVector2d& d)
{
  if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) ||
    std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
    std::max(a.y(), b.y()) < std::min(c.y(), d.y()) ||
    std::max(c.y(), d.y()) < std::min(a.y(), b.y()))
  {
    return false;
  }
  const double tolerance = 1e-9 * (b - a).norm() * (d - c).norm();
  const double d1 = orientation(a, b, c), d2 = orientation(a, b, d);
  const double d3 = orientation(c, d, a), d4 = orientation(c, d, b);
  return ((d1 > tolerance && d2 < -tolerance) || (d1 < -tolerance && d2 > tolerance)) &&
    ((d3 > tolerance && d4 < -tolerance) || (d3 < -tolerance && d4 > tolerance));
}

/// The pairs (s < t) of non-consecutive boundary segments of a piece (segment m runs from loop[m]
/// to loop[m+1]) that cross in the layout. None: the boundary is a simple curve up to closed-up
/// slits, so a flip-free layout does not overlap itself.
/// Segments are bucketed in a uniform grid of about one segment per cell.
std::vector<std::pair<Index, Index>> boundaryCrossings(
  const std::vector<Index>& loop, const Eigen::MatrixX2d& layout)
{
  const Index n = static_cast<Index>(loop.size());
  if (n < 4)
  {
    return {};
  }
  Eigen::RowVector2d lower = layout.row(loop[0]), upper = lower;
  double totalLength = 0.0;
  for (Index m = 0; m < n; ++m)
  {
    lower = lower.cwiseMin(layout.row(loop[m]));
    upper = upper.cwiseMax(layout.row(loop[m]));
    totalLength += (layout.row(loop[(m + 1) % n]) - layout.row(loop[m])).norm();
  }
  const double cell = std::max(totalLength / n, 1e-300);
  const Index columns = std::max<Index>(
    1, std::min<Index>(4 * n, static_cast<Index>((upper.x() - lower.x()) / cell) + 1));
  const Index rows = std::max<Index>(
    1, std::min<Index>(4 * n, static_cast<Index>((upper.y() - lower.y()) / cell) + 1));
  const double cellX = std::max((upper.x() - lower.x()) / columns, 1e-300);
  const double cellY = std::max((upper.y() - lower.y()) / rows, 1e-300);
  const auto column = [&](double x)
  { return std::clamp<Index>(static_cast<Index>((x - lower.x()) / cellX), 0, columns - 1); };
  const auto row = [&](double y)
  { return std::clamp<Index>(static_cast<Index>((y - lower.y()) / cellY), 0, rows - 1); };
  std::vector<std::vector<Index>> buckets(static_cast<size_t>(columns * rows));
  for (Index m = 0; m < n; ++m)
  {
    const Eigen::RowVector2d a = layout.row(loop[m]), b = layout.row(loop[(m + 1) % n]);
    for (Index i = column(std::min(a.x(), b.x())); i <= column(std::max(a.x(), b.x())); ++i)
    {
      for (Index j = row(std::min(a.y(), b.y())); j <= row(std::max(a.y(), b.y())); ++j)
      {
        buckets[j * columns + i].push_back(m);
      }
    }
  }
  std::vector<std::pair<Index, Index>> crossings;
  for (const std::vector<Index>& bucket : buckets)
  {
    for (size_t p = 0; p < bucket.size(); ++p)
    {
      for (size_t q = p + 1; q < bucket.size(); ++q)
      {
        const Index s = std::min(bucket[p], bucket[q]), t = std::max(bucket[p], bucket[q]);
        if (t == s + 1 || (s == 0 && t == n - 1))
        {
          continue; // consecutive segments share a vertex
        }
        if (segmentsCross(layout.row(loop[s]), layout.row(loop[(s + 1) % n]), layout.row(loop[t]),
              layout.row(loop[(t + 1) % n])))
        {
          crossings.emplace_back(s, t);
        }
      }
    }
  }
  std::sort(crossings.begin(), crossings.end());
  crossings.erase(std::unique(crossings.begin(), crossings.end()), crossings.end());
  return crossings;
}

/// Turns the piece so that its principal axis is horizontal and moves its bounding box to the
/// origin; returns the box size.
Eigen::Vector2d normalizePlacement(const std::vector<Index>& vertices, Eigen::MatrixX2d& layout)
{
  Eigen::RowVector2d centre = Eigen::RowVector2d::Zero();
  for (const Index v : vertices)
  {
    centre += layout.row(v);
  }
  centre /= static_cast<double>(vertices.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const Index v : vertices)
  {
    const Eigen::RowVector2d d = layout.row(v) - centre;
    covariance += d.transpose() * d;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance);
  Eigen::Vector2d axis = eigen.eigenvectors().col(1); // the largest eigenvalue
  if (!axis.allFinite() || axis.norm() == 0.0)
  {
    axis = Eigen::Vector2d::UnitX();
  }
  axis.normalize();
  // Rotation taking axis to +x (a rotation, never a reflection).
  Eigen::Matrix2d rotation;
  rotation << axis.x(), axis.y(), -axis.y(), axis.x();
  Eigen::RowVector2d lower = Eigen::RowVector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::RowVector2d upper = -lower;
  for (const Index v : vertices)
  {
    layout.row(v) = (rotation * (layout.row(v) - centre).transpose()).transpose();
    lower = lower.cwiseMin(layout.row(v));
    upper = upper.cwiseMax(layout.row(v));
  }
  for (const Index v : vertices)
  {
    layout.row(v) -= lower;
  }
  return (upper - lower).transpose();
}

} // namespace

namespace
{

/// The pieces of a mesh (connected components through shared vertices, numbered by their
/// smallest face), each checked to be a disk, with its counter-clockwise boundary loop.
struct PieceSet
{
  std::vector<Piece> pieces;
  std::vector<Index> patchId;       ///< per face
  std::vector<Index> pieceOfVertex; ///< per vertex, −1 when isolated
};

PieceSet findPieces(const TriangleMesh& mesh, const HalfedgeMesh& connectivity)
{
  const Index nV = mesh.numberOfVertices();
  const Index nF = mesh.numberOfFaces();
  PieceSet set;
  DisjointSets vertexSets(nV);
  for (Index f = 0; f < nF; ++f)
  {
    vertexSets.unite(mesh.faces(f, 0), mesh.faces(f, 1));
    vertexSets.unite(mesh.faces(f, 0), mesh.faces(f, 2));
  }
  std::vector<Index> pieceOfRoot(static_cast<size_t>(nV), -1);
  set.patchId.resize(static_cast<size_t>(nF));
  for (Index f = 0; f < nF; ++f)
  {
    const Index root = vertexSets.find(mesh.faces(f, 0));
    if (pieceOfRoot[root] < 0)
    {
      pieceOfRoot[root] = static_cast<Index>(set.pieces.size());
      set.pieces.emplace_back();
    }
    set.patchId[f] = pieceOfRoot[root];
    set.pieces[pieceOfRoot[root]].faces.push_back(f);
  }
  set.pieceOfVertex.assign(static_cast<size_t>(nV), -1);
  for (Index v = 0; v < nV; ++v)
  {
    if (!connectivity.isIsolatedVertex(v))
    {
      set.pieceOfVertex[v] = pieceOfRoot[vertexSets.find(v)];
    }
  }
  const Index numberOfPieces = static_cast<Index>(set.pieces.size());
  std::vector<Index> euler(static_cast<size_t>(numberOfPieces), 0);
  std::vector<Index> loops(static_cast<size_t>(numberOfPieces), 0);
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    euler[p] += static_cast<Index>(set.pieces[p].faces.size());
  }
  for (Index v = 0; v < nV; ++v)
  {
    if (set.pieceOfVertex[v] >= 0)
    {
      ++euler[set.pieceOfVertex[v]];
    }
  }
  for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
  {
    --euler[set.pieceOfVertex[connectivity.tail(2 * e)]];
  }
  std::vector<char> seen(static_cast<size_t>(connectivity.numberOfHalfedges()), 0);
  for (Index h = 0; h < connectivity.numberOfHalfedges(); ++h)
  {
    if (!connectivity.isBoundaryHalfedge(h) || seen[h])
    {
      continue;
    }
    const Index p = set.pieceOfVertex[connectivity.tail(h)];
    ++loops[p];
    // Boundary halfedges run clockwise around the piece: collect, then reverse.
    std::vector<Index> loop;
    for (Index b = h; !seen[b]; b = connectivity.next(b))
    {
      seen[b] = 1;
      loop.push_back(connectivity.tail(b));
    }
    std::reverse(loop.begin(), loop.end());
    set.pieces[p].boundary = std::move(loop);
  }
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    if (euler[p] != 1 || loops[p] != 1)
    {
      throw InvalidInputError("piece " + std::to_string(p) + " (" +
        std::to_string(set.pieces[p].faces.size()) + " triangles, first triangle " +
        std::to_string(set.pieces[p].faces.front()) +
        ") is not a topological disk: Euler characteristic " + std::to_string(euler[p]) + ", " +
        std::to_string(loops[p]) +
        " boundary loops (expected 1 and 1; cut it open first, e.g. with Developability Seam Cut)");
    }
  }
  for (Index v = 0; v < nV; ++v)
  {
    if (set.pieceOfVertex[v] >= 0 && !connectivity.isBoundaryVertex(v))
    {
      set.pieces[set.pieceOfVertex[v]].interior.push_back(v);
    }
  }
  return set;
}

/// Shortest path (3D lengths) from @p source through interior vertices to a boundary vertex
/// accepted by @p isTarget, over non-boundary edges; its halfedges (from the target back to the
/// source) are appended to @p path. Returns false when there is none.
template <typename IsTarget>
bool shortestInteriorPath(const TriangleMesh& mesh, const HalfedgeMesh& connectivity, Index source,
  const std::vector<Index>& loopPosition, IsTarget isTarget, std::vector<Index>& path)
{
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<std::pair<Index, double>> reached; // (vertex, distance), to find and reset
  static thread_local std::vector<double> distance;
  static thread_local std::vector<Index> parentHalfedge;
  if (distance.size() != static_cast<size_t>(mesh.numberOfVertices()))
  {
    distance.assign(
      static_cast<size_t>(mesh.numberOfVertices()), std::numeric_limits<double>::infinity());
    parentHalfedge.assign(static_cast<size_t>(mesh.numberOfVertices()), -1);
  }
  std::vector<Index> visited{ source };
  distance[source] = 0.0;
  queue.emplace(0.0, source);
  Index target = -1;
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v])
    {
      continue;
    }
    if (v != source && loopPosition[v] >= 0)
    {
      target = v; // only accepted boundary vertices are ever queued
      break;
    }
    // Outgoing halfedges counter-clockwise (for a boundary vertex from the one after the
    // boundary up to the boundary halfedge).
    const Index start = connectivity.vertexHalfedge(v);
    for (Index h = start; !connectivity.isBoundaryHalfedge(h);)
    {
      if (!connectivity.isBoundaryEdge(connectivity.edge(h)))
      {
        const Index u = connectivity.head(h);
        const double candidate = d + (mesh.vertices.row(u) - mesh.vertices.row(v)).norm();
        if ((loopPosition[u] < 0 || isTarget(loopPosition[u])) && candidate < distance[u])
        {
          if (std::isinf(distance[u]))
          {
            visited.push_back(u);
          }
          distance[u] = candidate;
          parentHalfedge[u] = h;
          queue.emplace(candidate, u);
        }
      }
      h = connectivity.rotateCounterClockwise(h);
      if (h == start)
      {
        break;
      }
    }
  }
  if (target >= 0)
  {
    for (Index v = target; v != source; v = connectivity.tail(parentHalfedge[v]))
    {
      path.push_back(parentHalfedge[v]);
    }
  }
  for (const Index v : visited)
  {
    distance[v] = std::numeric_limits<double>::infinity();
    parentHalfedge[v] = -1;
  }
  return target >= 0;
}

/// The halfedges (into @p path) of a path that splits @p piece so that boundary segments @p
/// crossing.first and @p crossing.second end up in different pieces: the shortest interior path
/// from the middle vertex of the shorter boundary arc between the two segments (or, failing that,
/// the nearest vertex of that arc with such a path) to the other arc. Returns false when there is
/// none.
bool findSeparatingPath(const TriangleMesh& mesh, const HalfedgeMesh& connectivity,
  const Piece& piece, std::pair<Index, Index> crossing, std::vector<Index>& loopPosition,
  std::vector<Index>& path)
{
  const std::vector<Index>& loop = piece.boundary;
  const Index n = static_cast<Index>(loop.size());
  const Index s = crossing.first, t = crossing.second;
  for (Index m = 0; m < n; ++m)
  {
    loopPosition[loop[m]] = m;
  }
  // Arc A: positions s+1 … t; arc B: t+1 … s (cyclically).
  const Index lengthA = t - s, lengthB = n - lengthA;
  const bool fromA = lengthA <= lengthB;
  const Index first = fromA ? s + 1 : t + 1, count = fromA ? lengthA : lengthB;
  const auto inOtherArc = [&](Index position)
  {
    const bool inA = position > s && position <= t;
    return fromA ? !inA : inA;
  };
  bool found = false;
  const Index middle = (count - 1) / 2;
  for (Index k = 0; k < count && !found; ++k)
  {
    // middle, middle+1, middle−1, middle+2, …
    const Index offset = middle + ((k % 2 == 1) ? (k + 1) / 2 : -(k / 2));
    if (offset < 0 || offset >= count)
    {
      continue;
    }
    found = shortestInteriorPath(
      mesh, connectivity, loop[(first + offset) % n], loopPosition, inOtherArc, path);
  }
  for (Index m = 0; m < n; ++m)
  {
    loopPosition[loop[m]] = -1;
  }
  return found;
}

/// The crossing to resolve first: the one whose shorter boundary arc is longest (it separates
/// the largest overlapping regions).
std::pair<Index, Index> widestCrossing(
  const std::vector<std::pair<Index, Index>>& crossings, Index loopLength)
{
  std::pair<Index, Index> best = crossings.front();
  Index bestArc = -1;
  for (const auto& crossing : crossings)
  {
    const Index gap = crossing.second - crossing.first;
    const Index arc = std::min(gap, loopLength - gap);
    if (arc > bestArc)
    {
      bestArc = arc;
      best = crossing;
    }
  }
  return best;
}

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

Submesh extractSubmesh(const TriangleMesh& mesh, const std::vector<Index>& faces)
{
  Submesh part;
  part.mesh.faces.resize(static_cast<Index>(faces.size()), 3);
  const Index nV = mesh.numberOfVertices();
  if (static_cast<Index>(faces.size()) >= nV / 16)
  {
    // A large part: the used vertices marked in a table over all vertices (linear time).
    std::vector<Index> localOf(static_cast<size_t>(nV), -1);
    for (const Index f : faces)
    {
      for (int c = 0; c < 3; ++c)
      {
        localOf[mesh.faces(f, c)] = 0;
      }
    }
    for (Index v = 0; v < nV; ++v)
    {
      if (localOf[v] == 0)
      {
        localOf[v] = static_cast<Index>(part.vertexOf.size());
        part.vertexOf.push_back(v);
      }
    }
    for (size_t i = 0; i < faces.size(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        part.mesh.faces(static_cast<Index>(i), c) = localOf[mesh.faces(faces[i], c)];
      }
    }
  }
  else
  {
    // A small one (one of many pieces: a table per piece would cost pieces × vertices).
    for (const Index f : faces)
    {
      for (int c = 0; c < 3; ++c)
      {
        part.vertexOf.push_back(mesh.faces(f, c));
      }
    }
    std::sort(part.vertexOf.begin(), part.vertexOf.end());
    part.vertexOf.erase(
      std::unique(part.vertexOf.begin(), part.vertexOf.end()), part.vertexOf.end());
    for (size_t i = 0; i < faces.size(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        part.mesh.faces(static_cast<Index>(i), c) = static_cast<Index>(
          std::lower_bound(part.vertexOf.begin(), part.vertexOf.end(), mesh.faces(faces[i], c)) -
          part.vertexOf.begin());
      }
    }
  }
  part.mesh.vertices.resize(static_cast<Index>(part.vertexOf.size()), 3);
  for (size_t i = 0; i < part.vertexOf.size(); ++i)
  {
    part.mesh.vertices.row(static_cast<Index>(i)) = mesh.vertices.row(part.vertexOf[i]);
  }
  return part;
}

/// The flattening of a mesh that should be one disk, with what decides whether it is usable.
struct TrialLayout
{
  Eigen::MatrixX2d positions;
  std::vector<Index> boundary; ///< counter-clockwise loop
  Index flippedTriangles = 0;
  Index boundaryCrossings = 0;
  double closingCorrection = 0.0;
};

/// Flattens @p mesh, whose connectivity is @p connectivity, as one piece. False when it is not one
/// disk or the solve fails (the mesh is then unusable, not an error: trials of gluing produce
/// such meshes).
bool flattenAsOnePiece(
  const TriangleMesh& mesh, const HalfedgeMesh& connectivity, BoundaryMode mode, TrialLayout& trial)
{
  try
  {
    const PieceSet set = findPieces(mesh, connectivity);
    if (set.pieces.size() != 1)
    {
      return false;
    }
    const FaceGeometry geometry = computeFaceGeometry(mesh.vertices, mesh.faces);
    trial.positions = Eigen::MatrixX2d::Zero(mesh.numberOfVertices(), 2);
    std::vector<Index> local(static_cast<size_t>(mesh.numberOfVertices()), -1);
    trial.closingCorrection =
      flattenPiece(mesh, geometry, set.pieces[0], mode, local, trial.positions);
    if (!trial.positions.allFinite())
    {
      return false;
    }
    trial.boundary = set.pieces[0].boundary;
    trial.boundaryCrossings =
      static_cast<Index>(boundaryCrossings(trial.boundary, trial.positions).size());
    trial.flippedTriangles = 0;
    for (Index f = 0; f < mesh.numberOfFaces(); ++f)
    {
      if (!(orientation(trial.positions.row(mesh.faces(f, 0)), trial.positions.row(mesh.faces(f, 1)),
              trial.positions.row(mesh.faces(f, 2))) > 0.0))
      {
        ++trial.flippedTriangles;
      }
    }
    return true;
  }
  catch (const InvalidInputError&)
  {
    return false; // not a disk
  }
  catch (const TopologyError&)
  {
    return false; // a broken piece
  }
  catch (const SolverError&)
  {
    return false;
  }
}

/// flattenAsOnePiece of a mesh whose connectivity is still to be built (false when it is not
/// manifold).
bool flattenAsOnePiece(const TriangleMesh& mesh, BoundaryMode mode, TrialLayout& trial)
{
  try
  {
    const HalfedgeMesh connectivity(mesh.faces, mesh.numberOfVertices());
    return flattenAsOnePiece(mesh, connectivity, mode, trial);
  }
  catch (const InvalidInputError&)
  {
    return false; // repeated index
  }
  catch (const TopologyError&)
  {
    return false; // non-manifold
  }
}

/// One crack to zip: the copy pairs (kept vertex, merged vertex) from its tip outwards.
struct Crack
{
  Index tip = -1;
  std::vector<std::pair<Index, Index>> pairs;
  double length = 0.0; ///< 3D length of the seam edges it closes
};

/// What crack gluing did to one piece.
struct PieceGluing
{
  std::vector<Index> mergedInto; ///< per submesh vertex: the submesh vertex it became
  Index edges = 0;
  double length = 0.0;
  /// The layout of the glued piece per face corner (row 3f + c), when it was flattened (no
  /// crack tip at all: not flattened, 0 rows), and its closing correction.
  Eigen::MatrixX2d cornerLayout;
  double closingCorrection = 0.0;
};

/// Whether the boundary of @p piece has a crack tip: a vertex whose two boundary neighbours are
/// different copies of one point (no flattening is needed to know there is nothing to glue).
bool hasCrackTip(const HalfedgeMesh& connectivity, const std::vector<Index>& identity)
{
  for (Index h = 0; h < connectivity.numberOfHalfedges(); ++h)
  {
    if (connectivity.isBoundaryHalfedge(h))
    {
      const Index before = connectivity.tail(h);
      const Index after = connectivity.head(connectivity.next(h));
      if (before != after && identity[before] == identity[after])
      {
        return true;
      }
    }
  }
  return false;
}

/// Crack gluing of one disk (FlattenOptions::glueCracks). @p identity: per vertex, the 3D point
/// it is a copy of.
PieceGluing glueCracksOfPiece(
  const TriangleMesh& piece, const std::vector<Index>& identity, const FlattenOptions& options)
{
  const Index nV = piece.numberOfVertices();
  PieceGluing gluing;
  DisjointSets merged(nV); // the smaller vertex represents
  TriangleMesh current = piece;
  TrialLayout layout;
  bool flattened = false;
  try
  {
    const HalfedgeMesh connectivity(piece.faces, nV);
    flattened = hasCrackTip(connectivity, identity) &&
      flattenAsOnePiece(current, connectivity, options.boundaryMode, layout);
  }
  catch (const std::exception&)
  {
    // not a manifold piece: nothing to glue (findPieces has reported it already)
  }
  if (!flattened)
  {
    gluing.mergedInto.resize(static_cast<size_t>(nV));
    std::iota(gluing.mergedInto.begin(), gluing.mergedInto.end(), 0);
    return gluing;
  }
  std::vector<char> failedTip(static_cast<size_t>(nV), 0);
  std::vector<char> claimed(static_cast<size_t>(nV), 0);
  // The mesh with the pairs of @p cracks merged into the current one.
  const auto zipped = [&](const std::vector<Crack>& cracks)
  {
    std::vector<Index> into(static_cast<size_t>(nV));
    std::iota(into.begin(), into.end(), 0);
    for (const Crack& crack : cracks)
    {
      for (const auto& [kept, gone] : crack.pairs)
      {
        into[gone] = kept;
      }
    }
    TriangleMesh glued = current;
    for (Index f = 0; f < glued.numberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        glued.faces(f, c) = into[glued.faces(f, c)];
      }
    }
    return glued;
  };
  // Accepts @p cracks when the zipped mesh is a disk that flattens with no more flips and
  // crossings than now.
  const auto tryToGlue = [&](const std::vector<Crack>& cracks)
  {
    TriangleMesh glued = zipped(cracks);
    TrialLayout trial;
    if (!flattenAsOnePiece(glued, options.boundaryMode, trial) ||
      trial.flippedTriangles > layout.flippedTriangles ||
      trial.boundaryCrossings > layout.boundaryCrossings)
    {
      return false;
    }
    current = std::move(glued);
    layout = std::move(trial);
    for (const Crack& crack : cracks)
    {
      for (const auto& [kept, gone] : crack.pairs)
      {
        merged.unite(kept, gone);
      }
      gluing.edges += static_cast<Index>(crack.pairs.size());
      gluing.length += crack.length;
    }
    return true;
  };
  for (;;)
  {
    // Find the cracks: tips of the boundary loop whose two neighbours are copies of one point,
    // zipped outwards while the copies lie on each other in the layout.
    const std::vector<Index>& loop = layout.boundary;
    const Index n = static_cast<Index>(loop.size());
    std::fill(claimed.begin(), claimed.end(), 0);
    std::vector<Crack> cracks;
    Index remaining = n; // boundary length left after zipping the cracks found so far
    for (Index t = 0; t < n; ++t)
    {
      const Index tip = loop[t];
      if (failedTip[tip] || claimed[tip])
      {
        continue;
      }
      Crack crack;
      crack.tip = tip;
      Index previous = tip;
      for (Index k = 1; remaining - 2 * (k) >= 3; ++k)
      {
        const Index a = loop[(t + n - k) % n], b = loop[(t + k) % n];
        if (a == b || identity[a] != identity[b] || claimed[a] || claimed[b])
        {
          break;
        }
        const double edge = (current.vertices.row(a) - current.vertices.row(previous)).norm();
        if ((layout.positions.row(a) - layout.positions.row(b)).norm() >
          options.crackTolerance * edge)
        {
          break;
        }
        crack.pairs.emplace_back(std::min(a, b), std::max(a, b));
        crack.length += edge;
        previous = a;
      }
      if (crack.pairs.empty())
      {
        continue;
      }
      claimed[tip] = 1;
      for (const auto& [kept, gone] : crack.pairs)
      {
        claimed[kept] = claimed[gone] = 1;
      }
      remaining -= 2 * static_cast<Index>(crack.pairs.size());
      cracks.push_back(std::move(crack));
    }
    if (cracks.empty())
    {
      break;
    }
    if (!tryToGlue(cracks))
    {
      // One crack at a time; a crack that fails on its own is not tried again.
      bool any = false;
      for (const Crack& crack : cracks)
      {
        if (cracks.size() > 1 && tryToGlue({ crack }))
        {
          any = true;
        }
        else
        {
          failedTip[crack.tip] = 1;
        }
      }
      if (!any)
      {
        continue; // the failed tips are out; others may remain
      }
    }
  }
  gluing.mergedInto.resize(static_cast<size_t>(nV));
  for (Index v = 0; v < nV; ++v)
  {
    gluing.mergedInto[v] = merged.find(v);
  }
  gluing.cornerLayout.resize(3 * current.numberOfFaces(), 2);
  for (Index f = 0; f < current.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      gluing.cornerLayout.row(3 * f + c) = layout.positions.row(current.faces(f, c));
    }
  }
  gluing.closingCorrection = layout.closingCorrection;
  return gluing;
}

/// The input with the cracks of every piece glued (FlattenOptions::glueCracks): the kept
/// vertices in input order.
struct GluedMesh
{
  TriangleMesh mesh;
  std::vector<Index> inputVertex; ///< per vertex of mesh, the input vertex
  Index edges = 0;
  double length = 0.0;
  /// Per piece (numbered as findPieces numbers them, which gluing does not change): the layout
  /// crack gluing ended with, per face corner of the piece's faces in order (0 rows: none).
  std::vector<Eigen::MatrixX2d> cornerLayouts;
  std::vector<double> closingCorrections;
};

GluedMesh glueCracks(const TriangleMesh& mesh, const std::vector<Index>& identity,
  const FlattenOptions& options)
{
  const Index nV = mesh.numberOfVertices();
  const HalfedgeMesh connectivity(mesh.faces, nV);
  const PieceSet set = findPieces(mesh, connectivity); // names the first piece that is no disk
  const Index numberOfPieces = static_cast<Index>(set.pieces.size());
  std::vector<Index> into(static_cast<size_t>(nV));
  std::iota(into.begin(), into.end(), 0);
  std::vector<Index> edges(static_cast<size_t>(numberOfPieces), 0);
  std::vector<double> length(static_cast<size_t>(numberOfPieces), 0.0);
  GluedMesh glued;
  glued.cornerLayouts.resize(static_cast<size_t>(numberOfPieces));
  glued.closingCorrections.resize(static_cast<size_t>(numberOfPieces), 0.0);
  const auto gluePiece = [&](Index p)
  {
    const Submesh part = extractSubmesh(mesh, set.pieces[p].faces);
    std::vector<Index> localIdentity(part.vertexOf.size());
    for (size_t i = 0; i < part.vertexOf.size(); ++i)
    {
      localIdentity[i] = identity[part.vertexOf[i]];
    }
    const PieceGluing gluing = glueCracksOfPiece(part.mesh, localIdentity, options);
    for (size_t i = 0; i < part.vertexOf.size(); ++i)
    {
      into[part.vertexOf[i]] = part.vertexOf[gluing.mergedInto[i]]; // pieces share no vertex
    }
    edges[p] = gluing.edges;
    length[p] = gluing.length;
    glued.cornerLayouts[p] = gluing.cornerLayout;
    glued.closingCorrections[p] = gluing.closingCorrection;
  };
  forEachPiece(set, gluePiece);

  std::vector<Index> newIndex(static_cast<size_t>(nV), -1);
  for (Index v = 0; v < nV; ++v)
  {
    if (into[v] == v)
    {
      newIndex[v] = static_cast<Index>(glued.inputVertex.size());
      glued.inputVertex.push_back(v);
    }
  }
  glued.mesh.vertices.resize(static_cast<Index>(glued.inputVertex.size()), 3);
  for (size_t i = 0; i < glued.inputVertex.size(); ++i)
  {
    glued.mesh.vertices.row(static_cast<Index>(i)) = mesh.vertices.row(glued.inputVertex[i]);
  }
  glued.mesh.faces.resize(mesh.numberOfFaces(), 3);
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      glued.mesh.faces(f, c) = newIndex[into[mesh.faces(f, c)]];
    }
  }
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    glued.edges += edges[p];
    glued.length += length[p];
  }
  return glued;
}

/// What overlap splitting and re-gluing made of one piece.
struct PieceOutcome
{
  TriangleMesh mesh;                 ///< the piece cut along its kept splits; face i = face i
  std::vector<Index> originalVertex; ///< per vertex of mesh: the vertex of the piece it copies
  Eigen::MatrixX2d layout;           ///< per vertex of mesh (each part at its own place)
  PieceSet set;                      ///< the parts
  std::vector<double> closingCorrection;                    ///< per part
  std::vector<std::vector<std::pair<Index, Index>>> crossings; ///< per part
  Index overlapSplits = 0;
  Index regluedSplits = 0;
};

/// Flattens one disk (a piece, as a mesh of its own) and, while a part of it overlaps itself,
/// splits that part between two crossing boundary segments; then glues back the splits that
/// turn out unnecessary (step 5 of the file comment of Flatten.h).
/// @p initialCornerLayout (3 rows per face, or none): the piece's layout per face corner when it
/// is known already (crack gluing's last flattening), with its closing correction.
PieceOutcome splitAndFlatten(const TriangleMesh& mesh, const FlattenOptions& options,
  const Eigen::MatrixX2d& initialCornerLayout, double initialClosingCorrection)
{
  PieceOutcome result;
  result.mesh = mesh;
  result.originalVertex.resize(static_cast<size_t>(mesh.numberOfVertices()));
  std::iota(result.originalVertex.begin(), result.originalVertex.end(), 0);
  PieceSet& set = result.set;
  std::vector<std::vector<std::pair<Index, Index>>>& crossings = result.crossings;

  // The splits are kept as edges of the input, and the current mesh is always the input cut
  // along all of them (cutting along paths one after the other or all at once is the same).
  const HalfedgeMesh inputConnectivity(mesh.faces, mesh.numberOfVertices());
  std::optional<HalfedgeMesh> cutConnectivity; // of result.mesh once it has been cut
  const auto currentConnectivity = [&]() -> const HalfedgeMesh&
  { return cutConnectivity ? *cutConnectivity : inputConnectivity; };
  // The input edge that halfedge h of the cut mesh copies (the faces are numbered alike).
  const auto inputEdgeOf = [&](const HalfedgeMesh& cut, Index h)
  {
    const Index inside = cut.isBoundaryHalfedge(h) ? cut.twin(h) : h;
    const Index tail = result.originalVertex[cut.tail(inside)];
    Index g = inputConnectivity.faceHalfedge(cut.face(inside));
    while (inputConnectivity.tail(g) != tail)
    {
      g = inputConnectivity.next(g);
    }
    return inputConnectivity.edge(g);
  };
  std::vector<char> splitEdges(static_cast<size_t>(inputConnectivity.numberOfEdges()), 0);
  std::vector<std::vector<Index>> paths; // the input edges of each split
  const auto recut = [&]()
  {
    EdgeCutResult cut = cutAlongEdges(mesh, inputConnectivity, splitEdges);
    result.mesh = std::move(cut.mesh);
    result.originalVertex = std::move(cut.originalVertex);
    cutConnectivity.emplace(result.mesh.faces, result.mesh.numberOfVertices());
  };

  // Flattens every part of result.mesh into result.layout. A part none of whose faces changed
  // (changedFace) since the last call keeps its layout, kept per face corner (the vertex numbers
  // change with every cut).
  const Index nF = mesh.numberOfFaces();
  std::vector<char> changedFace(static_cast<size_t>(nF), 1);
  Eigen::MatrixX2d cornerLayout(3 * nF, 2);
  std::vector<double> closingOfFace(static_cast<size_t>(nF), 0.0);
  if (initialCornerLayout.rows() == 3 * nF && nF > 0)
  {
    cornerLayout = initialCornerLayout;
    std::fill(changedFace.begin(), changedFace.end(), 0);
    std::fill(closingOfFace.begin(), closingOfFace.end(), initialClosingCorrection);
  }
  const auto flattenAll = [&]()
  {
    const TriangleMesh& current = result.mesh;
    const Index nV = current.numberOfVertices();
    set = findPieces(current, currentConnectivity());
    std::optional<FaceGeometry> geometry; // computed for the first piece that changed
    const Index numberOfPieces = static_cast<Index>(set.pieces.size());
    result.layout = Eigen::MatrixX2d::Zero(nV, 2);
    result.closingCorrection.assign(static_cast<size_t>(numberOfPieces), 0.0);
    std::vector<Index> local(static_cast<size_t>(nV), -1);
    crossings.assign(static_cast<size_t>(numberOfPieces), {});
    for (Index p = 0; p < numberOfPieces; ++p)
    {
      const std::vector<Index>& faces = set.pieces[p].faces;
      const bool changed =
        std::any_of(faces.begin(), faces.end(), [&](Index f) { return changedFace[f] != 0; });
      if (changed)
      {
        if (!geometry)
        {
          geometry = computeFaceGeometry(current.vertices, current.faces);
        }
        result.closingCorrection[p] = flattenPiece(
          current, *geometry, set.pieces[p], options.boundaryMode, local, result.layout);
      }
      else
      {
        for (const Index f : faces)
        {
          for (int c = 0; c < 3; ++c)
          {
            result.layout.row(current.faces(f, c)) = cornerLayout.row(3 * f + c);
          }
        }
        result.closingCorrection[p] = closingOfFace[faces.front()];
      }
      crossings[p] = boundaryCrossings(set.pieces[p].boundary, result.layout);
      for (const Index f : faces)
      {
        for (int c = 0; c < 3; ++c)
        {
          cornerLayout.row(3 * f + c) = result.layout.row(current.faces(f, c));
        }
        closingOfFace[f] = result.closingCorrection[p];
        changedFace[f] = 0;
      }
    }
  };

  // While a piece overlaps itself, split it between two crossing boundary segments.
  flattenAll();
  while (options.resolveOverlaps && result.overlapSplits < options.maximumOverlapSplits)
  {
    const TriangleMesh& current = result.mesh;
    const HalfedgeMesh& connectivity = currentConnectivity();
    std::vector<Index> loopPosition(static_cast<size_t>(current.numberOfVertices()), -1);
    Index splits = 0;
    for (Index p = 0; p < static_cast<Index>(set.pieces.size()) &&
         result.overlapSplits + splits < options.maximumOverlapSplits;
         ++p)
    {
      std::vector<Index> path;
      if (crossings[p].empty() ||
        !findSeparatingPath(current, connectivity, set.pieces[p],
          widestCrossing(crossings[p], static_cast<Index>(set.pieces[p].boundary.size())),
          loopPosition, path))
      {
        continue;
      }
      for (const Index f : set.pieces[p].faces)
      {
        changedFace[f] = 1;
      }
      std::vector<Index> edges;
      for (const Index h : path)
      {
        const Index e = inputEdgeOf(connectivity, h);
        splitEdges[e] = 1;
        edges.push_back(e);
      }
      paths.push_back(std::move(edges));
      ++splits;
    }
    if (splits == 0)
    {
      break;
    }
    result.overlapSplits += splits;
    recut();
    flattenAll();
  }

  // Re-glue: undo each split, smallest pieces first, whose merged piece flattens without a
  // crossing or a flipped triangle (splits are found greedily and some turn out unnecessary once
  // the pieces around them are separate). Each trial flattens only the merged piece.
  if (!paths.empty())
  {
    const Index numberOfPieces = static_cast<Index>(set.pieces.size());
    DisjointSets groups(numberOfPieces);
    std::vector<std::vector<Index>> groupFaces(static_cast<size_t>(numberOfPieces));
    for (Index p = 0; p < numberOfPieces; ++p)
    {
      groupFaces[p] = set.pieces[p].faces;
    }
    const std::vector<Index> patchAtSplit = set.patchId;
    // The pieces (groups) along both sides of a split: removing it glues all of them together.
    const auto sides = [&](const std::vector<Index>& edges)
    {
      std::vector<Index> found;
      for (const Index e : edges)
      {
        found.push_back(groups.find(patchAtSplit[inputConnectivity.face(2 * e)]));
        found.push_back(groups.find(patchAtSplit[inputConnectivity.face(2 * e + 1)]));
      }
      std::sort(found.begin(), found.end());
      found.erase(std::unique(found.begin(), found.end()), found.end());
      return found;
    };
    std::vector<size_t> order(paths.size());
    std::iota(order.begin(), order.end(), 0);
    const auto smallestSide = [&](size_t k)
    {
      size_t smallest = std::numeric_limits<size_t>::max();
      for (const Index g : sides(paths[k]))
      {
        smallest = std::min(smallest, groupFaces[g].size());
      }
      return smallest;
    };
    std::stable_sort(order.begin(), order.end(),
      [&](size_t a, size_t b) { return smallestSide(a) < smallestSide(b); });
    for (const size_t k : order)
    {
      const std::vector<Index> glued = sides(paths[k]);
      if (glued.size() < 2)
      {
        continue; // already one piece: gluing would not give a disk
      }
      for (const Index e : paths[k])
      {
        splitEdges[e] = 0;
      }
      const EdgeCutResult trial = cutAlongEdges(mesh, inputConnectivity, splitEdges);
      // The merged piece on its own.
      std::vector<Index> mergedFaces;
      for (const Index g : glued)
      {
        mergedFaces.insert(mergedFaces.end(), groupFaces[g].begin(), groupFaces[g].end());
      }
      TrialLayout layout;
      const bool accepted =
        flattenAsOnePiece(extractSubmesh(trial.mesh, mergedFaces).mesh, options.boundaryMode,
          layout) &&
        layout.boundaryCrossings == 0 && layout.flippedTriangles == 0;
      if (accepted)
      {
        ++result.regluedSplits;
        for (const Index f : mergedFaces)
        {
          changedFace[f] = 1;
        }
        for (const Index g : glued)
        {
          groups.unite(glued.front(), g);
          groupFaces[g].clear();
        }
        groupFaces[groups.find(glued.front())] = std::move(mergedFaces);
      }
      else
      {
        for (const Index e : paths[k])
        {
          splitEdges[e] = 1;
        }
      }
    }
    if (result.regluedSplits > 0)
    {
      result.overlapSplits -= result.regluedSplits; // the splits kept
      recut();
      flattenAll();
    }
  }

  return result;
}

} // namespace

FlattenResult flattenPieces(const TriangleMesh& input, const FlattenOptions& options,
  const std::vector<Index>& pointIdentity)
{
  requireValidTriangleMesh(input);
  if (!std::isfinite(options.pieceMargin) || options.pieceMargin < 0.0)
  {
    throw InvalidInputError("pieceMargin must be finite and non-negative");
  }
  if (options.maximumOverlapSplits < 0)
  {
    throw InvalidInputError("maximumOverlapSplits must be non-negative");
  }
  if (!std::isfinite(options.crackTolerance) || options.crackTolerance < 0.0)
  {
    throw InvalidInputError("crackTolerance must be finite and non-negative");
  }
  if (options.boundaryMode != BoundaryMode::BoundaryLengths &&
    options.boundaryMode != BoundaryMode::BoundaryAngles)
  {
    throw InvalidInputError("unknown boundaryMode");
  }
  if (!pointIdentity.empty() &&
    static_cast<Index>(pointIdentity.size()) != input.numberOfVertices())
  {
    throw InvalidInputError("pointIdentity has " + std::to_string(pointIdentity.size()) +
      " entries for " + std::to_string(input.numberOfVertices()) + " vertices");
  }
  FlattenResult result;
  result.mesh = input;
  result.originalVertex.resize(static_cast<size_t>(input.numberOfVertices()));
  std::iota(result.originalVertex.begin(), result.originalVertex.end(), 0);
  if (input.numberOfFaces() == 0)
  {
    result.layout = Eigen::MatrixX2d::Zero(input.numberOfVertices(), 2);
    result.logConformalFactor = Eigen::VectorXd::Zero(input.numberOfVertices());
    return result;
  }

  // Crack gluing first; everything after works on the glued mesh.
  GluedMesh gluedInput;
  if (options.glueCracks)
  {
    gluedInput = glueCracks(input,
      pointIdentity.empty() ? mergeCoincidentVertices(input).inputToOutput : pointIdentity,
      options);
    result.gluedCrackEdges = gluedInput.edges;
    result.gluedCrackLength = gluedInput.length;
  }
  else
  {
    gluedInput.mesh = input;
    gluedInput.inputVertex = result.originalVertex;
  }
  const TriangleMesh& mesh = gluedInput.mesh;
  result.mesh = mesh;
  result.originalVertex.resize(static_cast<size_t>(mesh.numberOfVertices()));
  std::iota(result.originalVertex.begin(), result.originalVertex.end(), 0);

  // Every piece on its own: flattening, overlap splitting and re-gluing.
  const HalfedgeMesh gluedConnectivity(mesh.faces, mesh.numberOfVertices());
  const PieceSet inputSet = findPieces(mesh, gluedConnectivity);
  const Index numberOfInputPieces = static_cast<Index>(inputSet.pieces.size());
  std::vector<Submesh> parts(static_cast<size_t>(numberOfInputPieces));
  std::vector<PieceOutcome> outcomes(static_cast<size_t>(numberOfInputPieces));
  forEachPiece(inputSet,
    [&](Index p)
    {
      parts[p] = extractSubmesh(mesh, inputSet.pieces[p].faces);
      const bool known = options.glueCracks && p < static_cast<Index>(gluedInput.cornerLayouts.size());
      outcomes[p] = splitAndFlatten(parts[p].mesh, options,
        known ? gluedInput.cornerLayouts[p] : Eigen::MatrixX2d(),
        known ? gluedInput.closingCorrections[p] : 0.0);
    });

  // Assembled: vertices ordered by the (glued) vertex they copy, then by their order in the
  // piece (isolated vertices kept); face f = face f; parts numbered by their smallest face.
  struct VertexKey
  {
    Index copied, piece, local;
  };
  std::vector<VertexKey> keys;
  for (Index p = 0; p < numberOfInputPieces; ++p)
  {
    for (Index w = 0; w < outcomes[p].mesh.numberOfVertices(); ++w)
    {
      keys.push_back({ parts[p].vertexOf[outcomes[p].originalVertex[w]], p, w });
    }
  }
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    if (gluedConnectivity.isIsolatedVertex(v))
    {
      keys.push_back({ v, -1, 0 });
    }
  }
  std::sort(keys.begin(), keys.end(), [](const VertexKey& a, const VertexKey& b)
    { return a.copied != b.copied ? a.copied < b.copied : a.local < b.local; });
  const Index nVertices = static_cast<Index>(keys.size());
  result.mesh.vertices.resize(nVertices, 3);
  result.mesh.faces.resize(mesh.numberOfFaces(), 3);
  result.originalVertex.resize(static_cast<size_t>(nVertices));
  result.layout = Eigen::MatrixX2d::Zero(nVertices, 2);
  std::vector<std::vector<Index>> globalOf(static_cast<size_t>(numberOfInputPieces));
  for (Index p = 0; p < numberOfInputPieces; ++p)
  {
    globalOf[p].resize(static_cast<size_t>(outcomes[p].mesh.numberOfVertices()));
  }
  for (Index k = 0; k < nVertices; ++k)
  {
    result.mesh.vertices.row(k) = mesh.vertices.row(keys[k].copied);
    result.originalVertex[k] = keys[k].copied;
    if (keys[k].piece >= 0)
    {
      globalOf[keys[k].piece][keys[k].local] = k;
      result.layout.row(k) = outcomes[keys[k].piece].layout.row(keys[k].local);
    }
  }
  struct PartKey
  {
    Index smallestFace, piece, part;
  };
  std::vector<PartKey> partKeys;
  for (Index p = 0; p < numberOfInputPieces; ++p)
  {
    const PieceOutcome& outcome = outcomes[p];
    for (Index i = 0; i < outcome.mesh.numberOfFaces(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        result.mesh.faces(inputSet.pieces[p].faces[i], c) = globalOf[p][outcome.mesh.faces(i, c)];
      }
    }
    for (Index q = 0; q < static_cast<Index>(outcome.set.pieces.size()); ++q)
    {
      partKeys.push_back({ inputSet.pieces[p].faces[outcome.set.pieces[q].faces.front()], p, q });
    }
    result.overlapSplits += outcome.overlapSplits;
    result.regluedSplits += outcome.regluedSplits;
  }
  std::sort(partKeys.begin(), partKeys.end(),
    [](const PartKey& a, const PartKey& b) { return a.smallestFace < b.smallestFace; });
  std::vector<std::vector<Index>> numberOf(static_cast<size_t>(numberOfInputPieces));
  for (Index p = 0; p < numberOfInputPieces; ++p)
  {
    numberOf[p].resize(outcomes[p].set.pieces.size());
  }
  result.numberOfPieces = static_cast<Index>(partKeys.size());
  result.closingCorrection.resize(partKeys.size());
  result.boundaryCrossings.resize(partKeys.size());
  for (Index k = 0; k < result.numberOfPieces; ++k)
  {
    const PieceOutcome& outcome = outcomes[partKeys[k].piece];
    numberOf[partKeys[k].piece][partKeys[k].part] = k;
    result.closingCorrection[k] = outcome.closingCorrection[partKeys[k].part];
    result.boundaryCrossings[k] = static_cast<Index>(outcome.crossings[partKeys[k].part].size());
    result.overlappingPieces += result.boundaryCrossings[k] > 0 ? 1 : 0;
  }
  result.patchId.resize(static_cast<size_t>(mesh.numberOfFaces()));
  std::vector<Index> pieceOfVertex(static_cast<size_t>(nVertices), -1);
  for (Index p = 0; p < numberOfInputPieces; ++p)
  {
    for (Index i = 0; i < outcomes[p].mesh.numberOfFaces(); ++i)
    {
      const Index f = inputSet.pieces[p].faces[i];
      result.patchId[f] = numberOf[p][outcomes[p].set.patchId[i]];
      for (int c = 0; c < 3; ++c)
      {
        pieceOfVertex[result.mesh.faces(f, c)] = result.patchId[f];
      }
    }
  }

  for (Index& v : result.originalVertex)
  {
    v = gluedInput.inputVertex[v];
  }

  const TriangleMesh& flat = result.mesh;
  const Index nV = flat.numberOfVertices();
  const Index nF = flat.numberOfFaces();
  const Index numberOfPieces = result.numberOfPieces;
  const FaceGeometry geometry = computeFaceGeometry(flat.vertices, flat.faces);
  result.logConformalFactor = Eigen::VectorXd::Zero(nV);
  result.quasiConformalDistortion = Eigen::VectorXd::Ones(nF);
  result.areaDistortion = Eigen::VectorXd::Ones(nF);
  // --- distortion of each triangle's map ------------------------------------------------------
  for (Index f = 0; f < nF; ++f)
  {
    const Eigen::Vector3d p0 = flat.vertices.row(flat.faces(f, 0)).transpose();
    const Eigen::Vector3d e1 = flat.vertices.row(flat.faces(f, 1)).transpose() - p0;
    const Eigen::Vector3d e2 = flat.vertices.row(flat.faces(f, 2)).transpose() - p0;
    // 3D edges in an orthonormal frame of the triangle's plane.
    const Eigen::Vector3d x = e1.normalized();
    const Eigen::Vector3d y = (e2 - e2.dot(x) * x).normalized();
    Eigen::Matrix2d source;
    source << e1.dot(x), e2.dot(x), e1.dot(y), e2.dot(y);
    Eigen::Matrix2d target;
    const Eigen::RowVector2d q0 = result.layout.row(flat.faces(f, 0));
    target.col(0) = (result.layout.row(flat.faces(f, 1)) - q0).transpose();
    target.col(1) = (result.layout.row(flat.faces(f, 2)) - q0).transpose();
    const Eigen::Matrix2d jacobian = target * source.inverse();
    const double determinant = jacobian.determinant();
    // Singular values of a 2×2 matrix from its conformal and anti-conformal parts (no
    // cancellation for nearly conformal maps): σ₁,₂ = |conformal| ± |anti-conformal|.
    const double conformal =
      0.5 * std::hypot(jacobian(0, 0) + jacobian(1, 1), jacobian(1, 0) - jacobian(0, 1));
    const double antiConformal =
      0.5 * std::hypot(jacobian(0, 0) - jacobian(1, 1), jacobian(1, 0) + jacobian(0, 1));
    const double largest = conformal + antiConformal;
    const double smallest = std::abs(conformal - antiConformal);
    result.areaDistortion[f] = determinant;
    if (!(determinant > 0.0))
    {
      ++result.flippedTriangles;
      result.quasiConformalDistortion[f] = std::numeric_limits<double>::infinity();
    }
    else
    {
      result.quasiConformalDistortion[f] = largest / smallest;
    }
    result.maxQuasiConformalDistortion =
      std::max(result.maxQuasiConformalDistortion, result.quasiConformalDistortion[f]);
  }
  // Realized log scale per vertex: ½ log(Σ area₂D / Σ area₃D) over its faces.
  Eigen::VectorXd area3D = Eigen::VectorXd::Zero(nV), area2D = Eigen::VectorXd::Zero(nV);
  for (Index f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      area3D[flat.faces(f, c)] += geometry.areas[f];
      area2D[flat.faces(f, c)] += geometry.areas[f] * result.areaDistortion[f];
    }
  }
  Index counted = 0;
  for (Index v = 0; v < nV; ++v)
  {
    if (area3D[v] > 0.0)
    {
      const double u = area2D[v] > 0.0 ? 0.5 * std::log(area2D[v] / area3D[v])
                                       : -std::numeric_limits<double>::infinity();
      result.logConformalFactor[v] = u;
      result.meanAbsLogConformalFactor += std::abs(u);
      result.maxAbsLogConformalFactor = std::max(result.maxAbsLogConformalFactor, std::abs(u));
      ++counted;
    }
  }
  result.meanAbsLogConformalFactor /= std::max<Index>(counted, 1);

  // --- layout: each piece turned to its principal axis, shelves left to right -----------------
  std::vector<std::vector<Index>> pieceVertices(static_cast<size_t>(numberOfPieces));
  for (Index v = 0; v < nV; ++v)
  {
    if (pieceOfVertex[v] >= 0)
    {
      pieceVertices[pieceOfVertex[v]].push_back(v);
    }
  }
  std::vector<Eigen::Vector2d> size(static_cast<size_t>(numberOfPieces));
  double largestExtent = 0.0, totalArea = 0.0, widest = 0.0;
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    size[p] = normalizePlacement(pieceVertices[p], result.layout);
    largestExtent = std::max(largestExtent, size[p].maxCoeff());
    totalArea += size[p].x() * size[p].y();
    widest = std::max(widest, size[p].x());
  }
  const double margin = options.pieceMargin * largestExtent;
  const double rowWidth = std::max(widest, 1.5 * std::sqrt(totalArea));
  std::vector<Index> order(static_cast<size_t>(numberOfPieces));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
    order.begin(), order.end(), [&](Index a, Index b) { return size[a].y() > size[b].y(); });
  double x = 0.0, y = 0.0, rowHeight = 0.0;
  for (const Index p : order)
  {
    if (x > 0.0 && x + size[p].x() > rowWidth)
    {
      x = 0.0;
      y += rowHeight + margin;
      rowHeight = 0.0;
    }
    for (const Index v : pieceVertices[p])
    {
      result.layout(v, 0) += x;
      result.layout(v, 1) += y;
    }
    x += size[p].x() + margin;
    rowHeight = std::max(rowHeight, size[p].y());
  }
  return result;
}

} // namespace developability

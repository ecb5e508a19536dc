#include "developability/Flatten.h"

#include "developability/Errors.h"
#include "developability/HalfedgeMesh.h"
#include "developability/MeshGeometry.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace developability
{
namespace
{

constexpr double pi = 3.14159265358979323846;

/// Union–find with path halving; the smaller root wins (deterministic numbering).
class DisjointSets
{
public:
  explicit DisjointSets(Index n)
    : parent_(static_cast<size_t>(n))
  {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  Index find(Index x)
  {
    while (parent_[x] != x)
    {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void unite(Index a, Index b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
    {
      parent_[std::max(a, b)] = std::min(a, b);
    }
  }

private:
  std::vector<Index> parent_;
};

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

/// Lays out one disk-shaped piece by BFF with u = 0 on the boundary (file comment of Flatten.h).
/// Writes the 2D positions of the piece's vertices into @p layout; returns the closing
/// correction.
double flattenPiece(const TriangleMesh& mesh, const FaceGeometry& geometry, const Piece& piece,
  std::vector<Index>& local, Eigen::MatrixX2d& layout)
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

  // Cotan Laplacian A (positive semi-definite) and the angle sums.
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(piece.faces.size() * 12);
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
      triplets.emplace_back(li, lj, -w);
      triplets.emplace_back(lj, li, -w);
      triplets.emplace_back(li, li, w);
      triplets.emplace_back(lj, lj, w);
      angleSum[local[i]] += geometry.angles(f, c);
    }
  }
  Eigen::SparseMatrix<double> laplacian(n, n);
  laplacian.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::SparseMatrix<double> interiorBlock = laplacian.topLeftCorner(nI, nI);
  const Eigen::SparseMatrix<double> interiorBoundary = laplacian.topRightCorner(nI, nB);
  const Eigen::SparseMatrix<double> boundaryInterior = laplacian.bottomLeftCorner(nB, nI);

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  if (nI > 0)
  {
    solver.compute(interiorBlock);
    if (solver.info() != Eigen::Success)
    {
      throw SolverError("Flatten: the Cholesky factorization of the cotan Laplacian failed");
    }
  }

  // Dirichlet-to-Neumann: u_B = 0, A_II u_I = −Ω_I, k̃_B = k_B + A_BI u_I.
  Eigen::VectorXd logScale = Eigen::VectorXd::Zero(nI);
  if (nI > 0)
  {
    const Eigen::VectorXd angleDefect = 2.0 * pi - angleSum.head(nI).array();
    logScale = solver.solve(-angleDefect);
    if (solver.info() != Eigen::Success || !logScale.allFinite())
    {
      throw SolverError("Flatten: the Poisson solve for the scale factors failed");
    }
  }
  const Eigen::VectorXd geodesicCurvature = pi - angleSum.tail(nB).array();
  Eigen::VectorXd targetCurvature = geodesicCurvature;
  if (nI > 0)
  {
    targetCurvature += boundaryInterior * logScale;
  }

  // The boundary curve: edge m runs from boundary[m] to boundary[m+1], its tangent turned by the
  // target curvature at boundary[m] (edge 0 points along +x).
  Eigen::VectorXd length(nB);
  Eigen::MatrixX2d tangent(nB, 2);
  double direction = 0.0;
  for (Index m = 0; m < nB; ++m)
  {
    const Index a = piece.boundary[m], b = piece.boundary[(m + 1) % nB];
    length[m] = (mesh.vertices.row(b) - mesh.vertices.row(a)).norm(); // e^{(u_a+u_b)/2} = 1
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

FlattenResult flattenPieces(const TriangleMesh& mesh, const FlattenOptions& options)
{
  requireValidTriangleMesh(mesh);
  if (!std::isfinite(options.pieceMargin) || options.pieceMargin < 0.0)
  {
    throw InvalidInputError("pieceMargin must be finite and non-negative");
  }
  const Index nV = mesh.numberOfVertices();
  const Index nF = mesh.numberOfFaces();
  FlattenResult result;
  result.layout = Eigen::MatrixX2d::Zero(nV, 2);
  result.logConformalFactor = Eigen::VectorXd::Zero(nV);
  result.quasiConformalDistortion = Eigen::VectorXd::Ones(nF);
  result.areaDistortion = Eigen::VectorXd::Ones(nF);
  if (nF == 0)
  {
    return result;
  }
  const HalfedgeMesh connectivity(mesh.faces, nV);
  const FaceGeometry geometry = computeFaceGeometry(mesh.vertices, mesh.faces);

  // --- pieces: connected components through shared vertices ---------------------------------
  DisjointSets vertexSets(nV);
  for (Index f = 0; f < nF; ++f)
  {
    vertexSets.unite(mesh.faces(f, 0), mesh.faces(f, 1));
    vertexSets.unite(mesh.faces(f, 0), mesh.faces(f, 2));
  }
  std::vector<Index> pieceOfRoot(static_cast<size_t>(nV), -1);
  result.patchId.resize(static_cast<size_t>(nF));
  std::vector<Piece> pieces;
  for (Index f = 0; f < nF; ++f)
  {
    const Index root = vertexSets.find(mesh.faces(f, 0));
    if (pieceOfRoot[root] < 0)
    {
      pieceOfRoot[root] = static_cast<Index>(pieces.size());
      pieces.emplace_back();
    }
    result.patchId[f] = pieceOfRoot[root];
    pieces[pieceOfRoot[root]].faces.push_back(f);
  }
  result.numberOfPieces = static_cast<Index>(pieces.size());
  const auto pieceOfVertex = [&](Index v) { return pieceOfRoot[vertexSets.find(v)]; };

  // --- the disk check and the boundary loops ---------------------------------------------------
  const Index numberOfPieces = result.numberOfPieces;
  std::vector<Index> euler(static_cast<size_t>(numberOfPieces), 0);
  std::vector<Index> loops(static_cast<size_t>(numberOfPieces), 0);
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    euler[p] += static_cast<Index>(pieces[p].faces.size());
  }
  for (Index v = 0; v < nV; ++v)
  {
    if (!connectivity.isIsolatedVertex(v))
    {
      ++euler[pieceOfVertex(v)];
    }
  }
  for (Index e = 0; e < connectivity.numberOfEdges(); ++e)
  {
    --euler[pieceOfVertex(connectivity.tail(2 * e))];
  }
  std::vector<char> seen(static_cast<size_t>(connectivity.numberOfHalfedges()), 0);
  for (Index h = 0; h < connectivity.numberOfHalfedges(); ++h)
  {
    if (!connectivity.isBoundaryHalfedge(h) || seen[h])
    {
      continue;
    }
    const Index p = pieceOfVertex(connectivity.tail(h));
    ++loops[p];
    // Boundary halfedges run clockwise around the piece: collect, then reverse.
    std::vector<Index> loop;
    for (Index b = h; !seen[b]; b = connectivity.next(b))
    {
      seen[b] = 1;
      loop.push_back(connectivity.tail(b));
    }
    std::reverse(loop.begin(), loop.end());
    pieces[p].boundary = std::move(loop);
  }
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    if (euler[p] != 1 || loops[p] != 1)
    {
      throw InvalidInputError("Flatten: piece " + std::to_string(p) + " (" +
        std::to_string(pieces[p].faces.size()) + " triangles, first triangle " +
        std::to_string(pieces[p].faces.front()) +
        ") is not a topological disk: Euler characteristic " + std::to_string(euler[p]) + ", " +
        std::to_string(loops[p]) +
        " boundary loops (expected 1 and 1; cut it open first, e.g. with Developability Seam Cut)");
    }
  }
  for (Index v = 0; v < nV; ++v)
  {
    if (!connectivity.isIsolatedVertex(v) && !connectivity.isBoundaryVertex(v))
    {
      pieces[pieceOfVertex(v)].interior.push_back(v);
    }
  }

  // --- BFF per piece -------------------------------------------------------------------------
  std::vector<Index> local(static_cast<size_t>(nV), -1);
  result.closingCorrection.resize(static_cast<size_t>(numberOfPieces));
  for (Index p = 0; p < numberOfPieces; ++p)
  {
    result.closingCorrection[p] = flattenPiece(mesh, geometry, pieces[p], local, result.layout);
  }

  // --- distortion of each triangle's map ------------------------------------------------------
  for (Index f = 0; f < nF; ++f)
  {
    const Eigen::Vector3d p0 = mesh.vertices.row(mesh.faces(f, 0)).transpose();
    const Eigen::Vector3d e1 = mesh.vertices.row(mesh.faces(f, 1)).transpose() - p0;
    const Eigen::Vector3d e2 = mesh.vertices.row(mesh.faces(f, 2)).transpose() - p0;
    // 3D edges in an orthonormal frame of the triangle's plane.
    const Eigen::Vector3d x = e1.normalized();
    const Eigen::Vector3d y = (e2 - e2.dot(x) * x).normalized();
    Eigen::Matrix2d source;
    source << e1.dot(x), e2.dot(x), e1.dot(y), e2.dot(y);
    Eigen::Matrix2d target;
    const Eigen::RowVector2d q0 = result.layout.row(mesh.faces(f, 0));
    target.col(0) = (result.layout.row(mesh.faces(f, 1)) - q0).transpose();
    target.col(1) = (result.layout.row(mesh.faces(f, 2)) - q0).transpose();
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
      area3D[mesh.faces(f, c)] += geometry.areas[f];
      area2D[mesh.faces(f, c)] += geometry.areas[f] * result.areaDistortion[f];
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
    if (!connectivity.isIsolatedVertex(v))
    {
      pieceVertices[pieceOfVertex(v)].push_back(v);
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

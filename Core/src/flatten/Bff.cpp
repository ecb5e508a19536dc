#include "flatten/Bff.h"

#include "developability/Errors.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#ifdef DEVELOPABILITY_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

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

/// Local numbering of @p piece: interior 0 … nI−1, then boundary nI … nI+nB−1.
void numberLocally(const Piece& piece, std::vector<Index>& local)
{
  const Index nB = static_cast<Index>(piece.boundary.size());
  const Index nI = static_cast<Index>(piece.interior.size());
  for (Index k = 0; k < nI; ++k)
  {
    local[piece.interior[k]] = k;
  }
  for (Index k = 0; k < nB; ++k)
  {
    local[piece.boundary[k]] = nI + k;
  }
}

/// The cotan Laplacian A of @p piece (n × n in the local numbering, lower triangle) and the angle
/// sums Σθ at its vertices (@p angleSum).
Eigen::SparseMatrix<double> cotanLaplacian(const TriangleMesh& mesh, const FaceGeometry& geometry,
  const Piece& piece, const std::vector<Index>& local, Index n, Eigen::VectorXd& angleSum)
{
  // Cotan Laplacian A (positive semi-definite), its lower triangle only (the solvers read no
  // more; row > column in the local numbering puts A_BI in it), and the angle sums.
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(piece.faces.size() * 3 + static_cast<size_t>(n));
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(n);
  angleSum = Eigen::VectorXd::Zero(n);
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
  return laplacian;
}

/// The 3D lengths ℓ of the boundary edges of a piece.
Eigen::VectorXd boundaryLengths(const TriangleMesh& mesh, const std::vector<Index>& boundary)
{
  const Index nB = static_cast<Index>(boundary.size());
  // 3D boundary edge lengths: edge m runs from boundary[m] to boundary[m+1].
  Eigen::VectorXd length(nB);
  for (Index m = 0; m < nB; ++m)
  {
    length[m] = (mesh.vertices.row(boundary[(m + 1) % nB]) - mesh.vertices.row(boundary[m])).norm();
  }
  return length;
}

/// The Dirichlet-to-Neumann map (BoundaryMode::BoundaryLengths): k̃_B = k_B + A_BI u_I with
/// A_II u_I = −Ω_I, added to @p targetCurvature (= k_B on entry); returns u_I.
Eigen::VectorXd dirichletToNeumann(InteriorSolver& solver,
  const Eigen::SparseMatrix<double>& boundaryInterior, const Eigen::VectorXd& angleDefect, Index nI,
  Eigen::VectorXd& targetCurvature)
{
  // Dirichlet-to-Neumann: u_B = 0, A_II u_I = −Ω_I, k̃_B = k_B + A_BI u_I; lengths unchanged.
  if (nI == 0)
  {
    return Eigen::VectorXd();
  }
  Eigen::VectorXd logScale = solver.solve(-angleDefect);
  if (!logScale.allFinite())
  {
    throw SolverError("Flatten: the Poisson solve for the scale factors failed");
  }
  targetCurvature += boundaryInterior * logScale;
  return logScale;
}

/// The Neumann-to-Dirichlet map (BoundaryMode::BoundaryAngles): k̃ = k + Gauss–Bonnet's share
/// into @p targetCurvature (= k_B on entry), u from A u = (−Ω_I, k̃_B − k_B), ℓ̃ = e^{(u_a+u_b)/2} ℓ
/// into @p length (= ℓ on entry).
void neumannToDirichlet(const Eigen::SparseMatrix<double>& laplacian,
  const Eigen::VectorXd& angleDefect, const Eigen::VectorXd& geodesicCurvature, Index nI,
  Eigen::VectorXd& targetCurvature, Eigen::VectorXd& length)
{
  const Index nB = static_cast<Index>(length.size());
  const Index n = nI + nB;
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
  const Eigen::VectorXd boundaryScale = logScale.tail(nB).array() - logScale.tail(nB).mean();
  for (Index m = 0; m < nB; ++m)
  {
    length[m] *= std::exp(0.5 * (boundaryScale[m] + boundaryScale[(m + 1) % nB]));
  }
}

/// The boundary curve γ: tangents T turned by k̃, edge lengths ℓ* closest to ℓ̃ that close it
/// (BFF §4.3); its vertex positions, with ‖ℓ* − ℓ̃‖ / ‖ℓ̃‖ in @p correction.
Eigen::MatrixX2d closedBoundaryCurve(
  const Eigen::VectorXd& targetCurvature, const Eigen::VectorXd& length, double& correction)
{
  const Index nB = static_cast<Index>(length.size());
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
  correction = (closed - length).norm() / length.norm();
  Eigen::MatrixX2d boundaryPositions(nB, 2);
  Eigen::RowVector2d point = Eigen::RowVector2d::Zero();
  for (Index m = 0; m < nB; ++m)
  {
    boundaryPositions.row(m) = point;
    point += closed[m] * tangent.row(m);
  }
  return boundaryPositions;
}

/// The interior positions x_I by harmonic extension of the boundary positions x_B.
Eigen::MatrixX2d harmonicExtension(InteriorSolver& solver,
  const Eigen::SparseMatrix<double>& interiorBoundary, const Eigen::MatrixX2d& boundaryPositions,
  Index nI)
{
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
  return interiorPositions;
}

} // namespace

double flattenPiece(const TriangleMesh& mesh, const FaceGeometry& geometry, const Piece& piece,
  BoundaryMode mode, std::vector<Index>& local, Eigen::MatrixX2d& layout,
  Eigen::VectorXd* logScale)
{
  const Index nB = static_cast<Index>(piece.boundary.size());
  const Index nI = static_cast<Index>(piece.interior.size());
  numberLocally(piece, local);
  const Index n = nI + nB;

  Eigen::VectorXd angleSum;
  const Eigen::SparseMatrix<double> laplacian =
    cotanLaplacian(mesh, geometry, piece, local, n, angleSum); // lower triangle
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
  Eigen::VectorXd length = boundaryLengths(mesh, piece.boundary);
  Eigen::VectorXd targetCurvature = geodesicCurvature;
  if (mode == BoundaryMode::BoundaryLengths)
  {
    const Eigen::VectorXd interiorScale =
      dirichletToNeumann(solver, boundaryInterior, angleDefect, nI, targetCurvature);
    if (logScale)
    {
      for (Index k = 0; k < nI; ++k)
      {
        (*logScale)[piece.interior[k]] = interiorScale[k];
      }
      for (const Index v : piece.boundary)
      {
        (*logScale)[v] = 0.0;
      }
    }
  }
  else
  {
    neumannToDirichlet(laplacian, angleDefect, geodesicCurvature, nI, targetCurvature, length);
  }

  double correction = 0.0;
  const Eigen::MatrixX2d boundaryPositions =
    closedBoundaryCurve(targetCurvature, length, correction);
  const Eigen::MatrixX2d interiorPositions =
    harmonicExtension(solver, interiorBoundary, boundaryPositions, nI);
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

} // namespace flatten
} // namespace developability

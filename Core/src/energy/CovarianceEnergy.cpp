#include "developability/energy/CovarianceEnergy.h"
#include "EvaluationAbort.h"

#include "developability/Errors.h"
#include "developability/mesh/MeshGeometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace developability
{

namespace
{

/// A unit vector spanning the null space of A − l I when l is a simple eigenvalue: the longest
/// cross product of two rows. False when all three vanish.
bool approximateEigenvector(const Eigen::Matrix3d& A, double l, Eigen::Vector3d& vector)
{
  const Eigen::Vector3d r0(A(0, 0) - l, A(0, 1), A(0, 2));
  const Eigen::Vector3d r1(A(1, 0), A(1, 1) - l, A(1, 2));
  const Eigen::Vector3d r2(A(2, 0), A(2, 1), A(2, 2) - l);
  const Eigen::Vector3d c0 = r0.cross(r1);
  const Eigen::Vector3d c1 = r0.cross(r2);
  const Eigen::Vector3d c2 = r1.cross(r2);
  const double n0 = c0.squaredNorm();
  const double n1 = c1.squaredNorm();
  const double n2 = c2.squaredNorm();
  if (n0 >= n1 && n0 >= n2)
  {
    if (!(n0 > 0.0))
    {
      return false;
    }
    vector = c0 / std::sqrt(n0);
  }
  else if (n1 >= n2)
  {
    vector = c1 / std::sqrt(n1);
  }
  else
  {
    vector = c2 / std::sqrt(n2);
  }
  return true;
}

/// 2^e for |e| < 1000 (a normal number), from its bits.
double powerOfTwo(int e)
{
  const std::uint64_t bits = static_cast<std::uint64_t>(1023 + e) << 52;
  double value = 0.0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

/// Eigenproblems solved side by side: every step below is a loop over the lanes, so that the
/// independent chains of divisions, square roots and libm calls of up to kEigenLanes matrices
/// overlap in the processor instead of one waiting for the next (each lane's arithmetic is that of
/// one matrix alone, bit for bit, whatever the others are).
constexpr int kEigenLanes = 8;

void smallestEigenpairLanes(
  const Eigen::Matrix3d* matrices, int lanes, double* eigenvalues, Eigen::Vector3d* eigenvectors)
{
  Eigen::Matrix3d A[kEigenLanes];
  Eigen::Matrix3d V[kEigenLanes];
  int exponent[kEigenLanes] = {};
  bool normalScale[kEigenLanes] = {};
  bool solved[kEigenLanes] = {};
  double scale2[kEigenLanes] = {};
  double mean[kEigenLanes] = {};
  double p[kEigenLanes] = {};
  double r[kEigenLanes] = {};
  double largest[kEigenLanes] = {};
  double smallest[kEigenLanes] = {};
  bool closedForm[kEigenLanes] = {};

  // Scaled by a power of two (exact) to a largest entry in [0.5, 1): the squares below neither
  // underflow nor overflow at any scale.
  for (int l = 0; l < lanes; ++l)
  {
    const Eigen::Matrix3d& matrix = matrices[l];
    const double largestEntry = matrix.cwiseAbs().maxCoeff();
    if (!(largestEntry > 0.0) || !std::isfinite(largestEntry))
    {
      const bool zero = largestEntry == 0.0;
      eigenvalues[l] = zero ? 0.0 : std::numeric_limits<double>::quiet_NaN();
      eigenvectors[l] = zero
        ? Eigen::Vector3d(Eigen::Vector3d::UnitX())
        : Eigen::Vector3d(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
      solved[l] = true;
      continue;
    }
    // The exponent of frexp(), read from the bits of a normal number (a libm call otherwise).
    std::uint64_t bits = 0;
    std::memcpy(&bits, &largestEntry, sizeof bits);
    const int biasedExponent = static_cast<int>((bits >> 52) & 0x7ff);
    exponent[l] = biasedExponent - 1022;
    if (biasedExponent == 0)
    {
      std::frexp(largestEntry, &exponent[l]); // subnormal
    }
    // × 2^−exponent: one multiplication rounds exactly like ldexp (a libm call per entry, 5 % of
    // a flow), as long as the factor itself is a normal number (then it is built from its bits).
    normalScale[l] = std::abs(exponent[l]) < 1000;
    const int e = exponent[l];
    A[l] = normalScale[l]
      ? Eigen::Matrix3d(matrix * powerOfTwo(-e))
      : Eigen::Matrix3d(matrix.unaryExpr([e](double a) { return std::ldexp(a, -e); }));
  }

  // 1. A nearly diagonalizing orthonormal basis V from the closed form: eigenvalues by the
  //    trigonometric formula, eigenvectors of the extreme ones by cross products. Its accuracy
  //    degrades near repeated eigenvalues (acos is ill-conditioned there) — step 2 repairs that.
  for (int l = 0; l < lanes; ++l)
  {
    if (solved[l])
    {
      continue;
    }
    const Eigen::Matrix3d& a = A[l];
    const double offDiagonal2 = a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2);
    scale2[l] =
      a(0, 0) * a(0, 0) + a(1, 1) * a(1, 1) + a(2, 2) * a(2, 2) + 2.0 * offDiagonal2; // |A|_F²
    V[l] = Eigen::Matrix3d::Identity();
    mean[l] = a.trace() / 3.0;
    const double d0 = a(0, 0) - mean[l];
    const double d1 = a(1, 1) - mean[l];
    const double d2 = a(2, 2) - mean[l];
    const double spread2 = d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * offDiagonal2;
    closedForm[l] = spread2 > 1e-30 * scale2[l];
    if (closedForm[l])
    {
      p[l] = std::sqrt(spread2 / 6.0);
    }
  }
  for (int l = 0; l < lanes; ++l)
  {
    if (!solved[l] && closedForm[l])
    {
      const Eigen::Matrix3d B = (A[l] - mean[l] * Eigen::Matrix3d::Identity()) / p[l];
      r[l] = std::clamp(0.5 * B.determinant(), -1.0, 1.0);
    }
  }
  for (int l = 0; l < lanes; ++l)
  {
    if (!solved[l] && closedForm[l])
    {
      const double phi = std::acos(r[l]) / 3.0;
      largest[l] = mean[l] + 2.0 * p[l] * std::cos(phi);
      smallest[l] = mean[l] + 2.0 * p[l] * std::cos(phi + 2.0 * M_PI / 3.0);
    }
  }
  for (int l = 0; l < lanes; ++l)
  {
    if (solved[l] || !closedForm[l])
    {
      continue;
    }
    Eigen::Vector3d e0;
    Eigen::Vector3d e2;
    if (approximateEigenvector(A[l], smallest[l], e0) &&
      approximateEigenvector(A[l], largest[l], e2))
    {
      e2 -= e2.dot(e0) * e0;
      const double length = e2.norm();
      if (length > 0.5)
      {
        V[l].col(0) = e0;
        V[l].col(2) = e2 / length;
        V[l].col(1) = V[l].col(2).cross(e0);
      }
    }
  }

  // 2. Cyclic Jacobi on VᵀAV down to off-diagonal entries below 1e-18 |A|: backward stable like
  //    the QR solver (eigenvalues to a few ε|A|, orthonormal eigenvectors), whatever the start.
  //    From the closed-form basis one sweep usually suffices; its rotations are tiny, so
  //    t = a_pq / (a_qq − a_pp) (the first-order term; the next is ~t³, below rounding).
  //    diagonal[l]: the diagonal of lane l; offDiagonal[l]: its entries (0, 1), (0, 2), (1, 2).
  double diagonal[kEigenLanes][3] = {};
  double offDiagonal[kEigenLanes][3] = {};
  bool rotating[kEigenLanes] = {};
  for (int l = 0; l < lanes; ++l)
  {
    if (solved[l])
    {
      continue;
    }
    const Eigen::Matrix3d D = V[l].transpose() * (A[l] * V[l]);
    diagonal[l][0] = D(0, 0);
    diagonal[l][1] = D(1, 1);
    diagonal[l][2] = D(2, 2);
    offDiagonal[l][0] = 0.5 * (D(0, 1) + D(1, 0));
    offDiagonal[l][1] = 0.5 * (D(0, 2) + D(2, 0));
    offDiagonal[l][2] = 0.5 * (D(1, 2) + D(2, 1));
    rotating[l] = true;
  }
  for (int sweep = 0; sweep < 32; ++sweep)
  {
    bool anyRotating = false;
    for (int l = 0; l < lanes; ++l)
    {
      const double* o = offDiagonal[l];
      if (rotating[l] && !(o[0] * o[0] + o[1] * o[1] + o[2] * o[2] > 1e-36 * scale2[l]))
      {
        rotating[l] = false; // converged (or not finite: NaN stops here)
      }
      anyRotating = anyRotating || rotating[l];
    }
    if (!anyRotating)
    {
      break;
    }
    for (int k = 0; k < 3; ++k)
    {
      // Rotation in the (p, q) plane; rp, rq: the entries (r, p), (r, q) of the third index.
      const int pIndex = k == 2 ? 1 : 0;
      const int qIndex = k == 0 ? 1 : 2;
      const int pqEntry = k;              // (0, 1), (0, 2), (1, 2)
      const int rpEntry = k == 0 ? 1 : 0; // (0, 2), (0, 1), (0, 1)
      const int rqEntry = k == 2 ? 1 : 2; // (1, 2), (1, 2), (0, 2)
      for (int l = 0; l < lanes; ++l)
      {
        double& apq = offDiagonal[l][pqEntry];
        if (!rotating[l] || apq == 0.0)
        {
          continue;
        }
        double& rp = offDiagonal[l][rpEntry];
        double& rq = offDiagonal[l][rqEntry];
        const double difference = diagonal[l][qIndex] - diagonal[l][pIndex];
        double t;
        double c;
        if (std::abs(apq) < 1e-9 * std::abs(difference))
        {
          t = apq / difference;
          c = 1.0 - 0.5 * t * t;
        }
        else
        {
          const double theta = difference / (2.0 * apq);
          t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
          c = 1.0 / std::sqrt(t * t + 1.0);
        }
        const double sine = t * c;
        const double tau = sine / (1.0 + c);
        diagonal[l][pIndex] -= t * apq;
        diagonal[l][qIndex] += t * apq;
        apq = 0.0;
        const double g = rp;
        const double h = rq;
        rp = g - sine * (h + g * tau);
        rq = h + sine * (g - h * tau);
        Eigen::Matrix3d& W = V[l];
        for (int i = 0; i < 3; ++i)
        {
          const double vp = W(i, pIndex);
          const double vq = W(i, qIndex);
          W(i, pIndex) = vp - sine * (vq + vp * tau);
          W(i, qIndex) = vq + sine * (vp - vq * tau);
        }
      }
    }
  }
  for (int l = 0; l < lanes; ++l)
  {
    if (solved[l])
    {
      continue;
    }
    int m = diagonal[l][1] < diagonal[l][0] ? 1 : 0;
    if (diagonal[l][2] < diagonal[l][m])
    {
      m = 2;
    }
    // × 2^exponent rounds like ldexp (both are correctly rounded) when 2^exponent is normal.
    eigenvalues[l] = normalScale[l] ? diagonal[l][m] * powerOfTwo(exponent[l])
                                    : std::ldexp(diagonal[l][m], exponent[l]);
    eigenvectors[l] = V[l].col(m);
  }
}

} // namespace

void smallestEigenpair(
  const Eigen::Matrix3d& matrix, double& eigenvalue, Eigen::Vector3d& eigenvector)
{
  smallestEigenpairLanes(&matrix, 1, &eigenvalue, &eigenvector);
}

void smallestEigenpairs(
  const Eigen::Matrix3d* matrices, Index count, double* eigenvalues, Eigen::Vector3d* eigenvectors)
{
  for (Index begin = 0; begin < count; begin += kEigenLanes)
  {
    const int lanes = static_cast<int>(std::min<Index>(kEigenLanes, count - begin));
    smallestEigenpairLanes(matrices + begin, lanes, eigenvalues + begin, eigenvectors + begin);
  }
}

namespace
{

/// A_i = Σ θ_i^jk N_ijk N_ijkᵀ over the star of v (eq. 4).
Eigen::Matrix3d normalCovarianceMatrix(const VertexStars& stars, Index v,
  const Eigen::MatrixX3d& normals, const Eigen::MatrixX3d& angles)
{
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  for (Index s = stars.offsets[v]; s < stars.offsets[v + 1]; ++s)
  {
    const Index f = stars.faces[s];
    const Eigen::Vector3d N = normals.row(f).transpose();
    A.noalias() += angles(f, stars.corner[s]) * (N * N.transpose());
  }
  return A;
}

/// λ_min(A_i) and its unit eigenvector (side by side) for those of the vertices [first, first +
/// count), count ≤ kEigenLanes, for which hasTerm(v) holds, passed to store(v, λ, x).
template <class HasTerm, class Store>
void solveVertexBlock(const VertexStars& stars, Index first, Index count,
  const Eigen::MatrixX3d& normals, const Eigen::MatrixX3d& angles, HasTerm hasTerm, Store store)
{
  Eigen::Matrix3d matrices[kEigenLanes];
  for (Eigen::Matrix3d& matrix : matrices)
  {
    matrix.setZero();
  }
  Index vertex[kEigenLanes] = {};
  int lanes = 0;
  for (Index v = first; v < first + count; ++v)
  {
    if (hasTerm(v))
    {
      matrices[lanes] = normalCovarianceMatrix(stars, v, normals, angles);
      vertex[lanes++] = v;
    }
  }
  double lambda[kEigenLanes];
  Eigen::Vector3d x[kEigenLanes];
  smallestEigenpairLanes(matrices, lanes, lambda, x);
  for (int l = 0; l < lanes; ++l)
  {
    store(vertex[l], lambda[l], x[l]);
  }
}

} // namespace

NormalCovariance computeNormalCovariance(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, const VertexStars& stars)
{
  const FaceGeometry geometry = computeFaceGeometry(vertices, faces);
  const Index nV = stars.numberOfVertices();
  NormalCovariance result;
  result.smallestEigenvalue = Eigen::VectorXd::Zero(nV);
  result.rulingDirection = Eigen::MatrixX3d::Zero(nV, 3);
  const Index blocks = (nV + kEigenLanes - 1) / kEigenLanes;
#pragma omp parallel for schedule(static)
  for (Index block = 0; block < blocks; ++block)
  {
    const Index first = block * kEigenLanes;
    solveVertexBlock(
      stars, first, std::min<Index>(kEigenLanes, nV - first), geometry.normals, geometry.angles,
      [&](Index v) { return hasEnergyTerm(stars, v); },
      [&](Index v, double lambda, const Eigen::Vector3d& x)
      {
        result.smallestEigenvalue[v] = lambda;
        result.rulingDirection.row(v) = x.transpose();
      });
  }
  return result;
}

CovarianceEnergy::CovarianceEnergy(const Eigen::MatrixX3i& faces, const VertexStars& stars)
  : VertexStarEnergy("CovarianceEnergy", faces, stars, false)
  , eigenvectors_(static_cast<size_t>(stars.numberOfVertices()), Eigen::Vector3d::Zero())
  , coloring_(colorFacesBySharedVertices(faces, stars))
{
}

void CovarianceEnergy::addFaceContributions(
  Index f, const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d& gradient) const
{
  // For each owner corner c (a vertex with a term), with x its eigenvector and θ_c its angle,
  // ∂λ/∂A = x xᵀ gives ∂λ/∂N = σ_c = 2θ_c (xᵀN) x and ∂λ/∂θ_c = α_c = (xᵀN)² (eq. 10). Written
  // with the face's edges E_k = f_{k+1} − f_k and M_k = N × E_k, shared by the three corners:
  // - normal term (eq. 8): ∂N/∂f_t ᵀσ = N ((E_opposite(t) × N)·σ) / 2A, i.e. a multiple of N at
  //   each vertex: with u = E_c, w = −E_{c−1}, n_u = u·(N × σ)/2A = −σ·M_c/2A and
  //   n_w = w·(N × σ)/2A = σ·M_{c−1}/2A, corner c adds n_w − n_u at c, −n_w at c+1, n_u at c−1;
  // - tip angle term (eq. 9): ∇_{c+1} θ_c = −M_c/|E_c|², ∇_{c−1} θ_c = −M_{c−1}/|E_{c−1}|²,
  //   ∇_c θ_c = −(both); summed over the corners, edge k carries
  //   δ_k = (α_k − α_{k+1}) / |E_k|²: +δ_k M_k at vertex k, −δ_k M_k at vertex k+1.
  const double area = geometry_.areas[f];
  if (!(area > 0.0))
  {
    return;
  }
  const Index corner[3] = { faces_(f, 0), faces_(f, 1), faces_(f, 2) };
  if (!hasTerm_[corner[0]] && !hasTerm_[corner[1]] && !hasTerm_[corner[2]])
  {
    return;
  }
  const Eigen::Vector3d N = geometry_.normals.row(f).transpose();
  const Eigen::Vector3d p[3] = { vertices.row(corner[0]).transpose(),
    vertices.row(corner[1]).transpose(), vertices.row(corner[2]).transpose() };
  Eigen::Vector3d M[3];
  double inverseLength2[3];
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Vector3d E = p[k == 2 ? 0 : k + 1] - p[k];
    M[k] = N.cross(E);
    inverseLength2[k] = 1.0 / E.squaredNorm();
  }
  double alpha[3] = { 0.0, 0.0, 0.0 };
  double normalCoefficient[3] = { 0.0, 0.0, 0.0 };
  const double inverseDoubleArea = 1.0 / (2.0 * area);
  for (int c = 0; c < 3; ++c)
  {
    if (!hasTerm_[corner[c]])
    {
      continue;
    }
    const Eigen::Vector3d& x = eigenvectors_[static_cast<size_t>(corner[c])];
    const double xN = x.dot(N);
    alpha[c] = xN * xN;
    const int next = c == 2 ? 0 : c + 1;
    const int previous = c == 0 ? 2 : c - 1;
    // σ·M_k = 2θ_c (xᵀN) (x·M_k)
    const double sigmaScale = 2.0 * geometry_.angles(f, c) * xN * inverseDoubleArea;
    const double nu = -sigmaScale * x.dot(M[c]);
    const double nw = sigmaScale * x.dot(M[previous]);
    normalCoefficient[c] += nw - nu;
    normalCoefficient[next] -= nw;
    normalCoefficient[previous] += nu;
  }
  double delta[3];
  for (int k = 0; k < 3; ++k)
  {
    delta[k] = (alpha[k] - alpha[k == 2 ? 0 : k + 1]) * inverseLength2[k];
  }
  for (int t = 0; t < 3; ++t)
  {
    const int previous = t == 0 ? 2 : t - 1;
    const Eigen::Vector3d g =
      normalCoefficient[t] * N + delta[t] * M[t] - delta[previous] * M[previous];
    gradient(corner[t], 0) += g[0];
    gradient(corner[t], 1) += g[1];
    gradient(corner[t], 2) += g[2];
  }
}

double CovarianceEnergy::evaluate(
  const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient, Eigen::VectorXd* vertexTerms)
{
  const Index nV = stars_.numberOfVertices();
  beginEvaluation(vertices); // N_ijk, A_ijk, θ

  EvaluationAbort abort(shouldAbort_); // polled every 1,024 vertices
  // λ_i = λ_min(A_i), A_i = Σ θ N Nᵀ (eq. 3–4), and its unit eigenvector x, kEigenLanes vertices
  // side by side.
  const Index blocks = (nV + kEigenLanes - 1) / kEigenLanes;
#pragma omp parallel for schedule(static)
  for (Index block = 0; block < blocks; ++block)
  {
    const Index first = block * kEigenLanes;
    if (abort.skip(first))
    {
      continue;
    }
    const Index count = std::min<Index>(kEigenLanes, nV - first);
    for (Index v = first; v < first + count; ++v)
    {
      if (!hasTerm_[v])
      {
        terms_[v] = 0.0;
      }
    }
    solveVertexBlock(
      stars_, first, count, geometry_.normals, geometry_.angles,
      [&](Index v) { return hasTerm_[v] != 0; },
      [&](Index v, double lambda, const Eigen::Vector3d& x)
      {
        terms_[v] = lambda;
        eigenvectors_[static_cast<size_t>(v)] = x;
      });
  }
  abort.throwIfStopped(energyName_);
  if (gradient)
  {
    // Face by face (the three corners' owners share the face's geometry), added to the face's
    // vertices chunk by chunk, the chunks of a group in parallel (no two share a vertex: no race,
    // the same sums for any thread count; FaceColoring).
    if (gradient->rows() != nV)
    {
      gradient->resize(nV, 3);
    }
    gradient->setZero();
    Eigen::MatrixX3d& g = *gradient;
    for (Index group = 0; group < coloring_.numberOfGroups(); ++group)
    {
      if (abort.stopHere()) // between the groups: the same polls in every run
      {
        break;
      }
      const Index begin = coloring_.groupOffsets[static_cast<size_t>(group)];
      const Index end = coloring_.groupOffsets[static_cast<size_t>(group) + 1];
#pragma omp parallel for schedule(dynamic, 1)
      for (Index i = begin; i < end; ++i)
      {
        const Index chunk = coloring_.chunks[static_cast<size_t>(i)];
        const Index lastFace =
          std::min(coloring_.numberOfFaces, (chunk + 1) * coloring_.chunkSize);
        for (Index f = chunk * coloring_.chunkSize; f < lastFace; ++f)
        {
          addFaceContributions(f, vertices, g);
        }
      }
    }
    abort.throwIfStopped(energyName_);
  }
  return finishEvaluation(gradient, vertexTerms); // E^λ = Σ λ_i
}

} // namespace developability

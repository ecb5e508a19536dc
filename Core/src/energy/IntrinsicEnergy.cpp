#include "developability/energy/IntrinsicEnergy.h"
#include "EvaluationAbort.h"

#include "developability/Errors.h"
#include "developability/mesh/MeshGeometry.h"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace developability
{

namespace
{

/// Pairs of points closer than this (radians) are coincident for computeMinimumWidth().
constexpr double coincidentPointDistance = 1e-13;
/// |N_i × N_f| at or below which a normal with ⟨N_i, N_f⟩ < 0 is on the cut locus.
constexpr double cutLocusSine = 1e-12;
/// |Σ A_f N_f| ≤ this · Σ A_f leaves N_i undefined.
constexpr double vanishingVertexNormal = 1e-14;

/// R x: the rotation by +90° in the tangent plane.
Eigen::Vector2d perpendicular(const Eigen::Vector2d& x)
{
  return Eigen::Vector2d(-x[1], x[0]);
}

/// 2D cross product x × y.
double cross2(const Eigen::Vector2d& x, const Eigen::Vector2d& y)
{
  return x[0] * y[1] - x[1] * y[0];
}

} // namespace

void smallestWeightedScatterEigenpair(const Eigen::Ref<const Eigen::Matrix2Xd>& points,
  const Eigen::Ref<const Eigen::VectorXd>& weights, double& eigenvalue,
  Eigen::Vector2d& eigenvector)
{
  // Ã = [[a, b], [b, d]] = Σ w x xᵀ and det Ã = Σ_{j<l} w_j w_l (x_j × x_l)² (Cauchy–Binet).
  double a = 0.0, b = 0.0, d = 0.0, determinant = 0.0;
  const Eigen::Index k = points.cols();
  for (Eigen::Index j = 0; j < k; ++j)
  {
    const Eigen::Vector2d x = points.col(j);
    a += weights[j] * x[0] * x[0];
    b += weights[j] * x[0] * x[1];
    d += weights[j] * x[1] * x[1];
    for (Eigen::Index l = j + 1; l < k; ++l)
    {
      const double c = cross2(x, points.col(l));
      determinant += weights[j] * weights[l] * c * c;
    }
  }
  // λ_max = (a + d)/2 + |((a − d)/2, b)| without cancellation, λ_min = det / λ_max.
  const double largest = 0.5 * (a + d) + std::hypot(0.5 * (a - d), b);
  eigenvalue = largest > 0.0 ? determinant / largest : 0.0;
  // Eigenvector of λ_max is (cos ψ, sin ψ), ψ = ½ atan2(2b, a − d); λ_min's is perpendicular.
  const double psi = 0.5 * std::atan2(2.0 * b, a - d);
  eigenvector = Eigen::Vector2d(-std::sin(psi), std::cos(psi));
}

MinimumWidth2D computeMinimumWidth(const Eigen::Ref<const Eigen::Matrix2Xd>& points)
{
  MinimumWidth2D result;
  const int k = static_cast<int>(points.cols());
  double bestWidth = 0.0;
  for (int a = 0; a < k; ++a)
  {
    for (int b = a + 1; b < k; ++b)
    {
      // u_ab ⟂ w = x_b − x_a: the altitude direction of the pair.
      const Eigen::Vector2d w = points.col(b) - points.col(a);
      const double length = std::hypot(w[0], w[1]);
      if (!(length > coincidentPointDistance))
      {
        continue; // coincident pair: u_ab undefined
      }
      const Eigen::Vector2d u = perpendicular(w) / length;
      // Width in direction u: max_f ⟨x_f − x_a, u⟩ − min_f ⟨x_f − x_a, u⟩.
      int maximizer = 0, minimizer = 0;
      double largest = (points.col(0) - points.col(a)).dot(u);
      double smallest = largest;
      for (int f = 1; f < k; ++f)
      {
        const double projection = (points.col(f) - points.col(a)).dot(u);
        if (projection > largest)
        {
          largest = projection;
          maximizer = f;
        }
        if (projection < smallest)
        {
          smallest = projection;
          minimizer = f;
        }
      }
      const double width = largest - smallest;
      if (result.edgeStart < 0 || width < bestWidth)
      {
        bestWidth = width;
        result.direction = u;
        result.edgeStart = a;
        result.edgeEnd = b;
        result.maximizer = maximizer;
        result.minimizer = minimizer;
      }
    }
  }
  result.squaredWidth = result.edgeStart < 0 ? 0.0 : bestWidth * bestWidth;
  return result;
}

LogMappedStarNormals::LogMappedStarNormals(const Eigen::MatrixX3i& faces, const VertexStars& stars)
  : faces_(faces)
  , stars_(stars)
{
  const Eigen::Index slots = static_cast<Eigen::Index>(stars.faces.size());
  points_.setZero(2, slots);
  weights_.setZero(slots);
  tangentCoordinates_.setZero(2, slots);
  cosines_.setZero(slots);
  angleOverSines_.setZero(slots);
  pointGradients_.setZero(2, slots);
  cornerAngleSensitivities_.setZero(slots);
  slotHasPoint_.assign(static_cast<size_t>(slots), 0);
}

IntrinsicStarFrame LogMappedStarNormals::map(Index v, const FaceGeometry& geometry)
{
  IntrinsicStarFrame frame;
  const Index begin = stars_.offsets[v];
  const Index end = stars_.offsets[v + 1];
  // N_i ∝ Σ A_f N_f, the area-weighted vertex normal.
  Eigen::Vector3d areaVectorSum = Eigen::Vector3d::Zero();
  double areaSum = 0.0;
  for (Index s = begin; s < end; ++s)
  {
    const Index f = stars_.faces[s];
    areaVectorSum += geometry.areas[f] * geometry.normals.row(f).transpose();
    areaSum += geometry.areas[f];
    slotHasPoint_[s] = 0;
  }
  frame.areaVectorNorm = areaVectorSum.norm();
  if (!(frame.areaVectorNorm > vanishingVertexNormal * areaSum))
  {
    return frame; // N_i undefined: no points
  }
  frame.valid = true;
  frame.vertexNormal = areaVectorSum / frame.areaVectorNorm;
  frame.tangent1 = frame.vertexNormal.unitOrthogonal();
  frame.tangent2 = frame.vertexNormal.cross(frame.tangent1);
  Index point = begin;
  for (Index s = begin; s < end; ++s)
  {
    const Index f = stars_.faces[s];
    if (!(geometry.areas[f] > 0.0))
    {
      continue; // zero-area face: no normal
    }
    const Eigen::Vector3d N = geometry.normals.row(f).transpose();
    // a = (t_1·N_f, t_2·N_f), c = cos φ = N_i·N_f, sin φ = |a|, φ = atan2(|a|, c).
    const Eigen::Vector2d a(frame.tangent1.dot(N), frame.tangent2.dot(N));
    const double c = frame.vertexNormal.dot(N);
    const double sine = std::hypot(a[0], a[1]);
    if (c < 0.0 && !(sine > cutLocusSine))
    {
      continue; // N_f ≈ −N_i: the direction v_f is undefined
    }
    const double phi = std::atan2(sine, c);
    // Ñ_f = φ v_f = (φ / sin φ) a, with φ / sin φ = 1 at φ = 0.
    const double angleOverSine = sine > 0.0 ? phi / sine : 1.0;
    slotHasPoint_[s] = 1;
    points_.col(point) = angleOverSine * a;
    weights_[point] = geometry.angles(f, stars_.corner[s]);
    tangentCoordinates_.col(point) = a;
    cosines_[point] = c;
    angleOverSines_[point] = angleOverSine;
    pointGradients_.col(point).setZero();
    cornerAngleSensitivities_[point] = 0.0;
    ++point;
  }
  frame.pointCount = static_cast<int>(point - begin);
  return frame;
}

void LogMappedStarNormals::addPointSensitivity(
  Index v, int point, const Eigen::Vector2d& pointGradient, double cornerAngleSensitivity)
{
  const Index j = stars_.offsets[v] + point;
  pointGradients_.col(j) += pointGradient;
  cornerAngleSensitivities_[j] += cornerAngleSensitivity;
}

void LogMappedStarNormals::writeFaceContributions(Index v, const IntrinsicStarFrame& frame,
  const Eigen::MatrixX3d& vertices, const FaceGeometry& geometry, VertexTermGradient& blocks) const
{
  const Index begin = stars_.offsets[v];
  const Index end = stars_.offsets[v + 1];
  if (!frame.valid)
  {
    for (Index s = begin; s < end; ++s)
    {
      blocks.clearFaceContribution(stars_.faces[s], stars_.corner[s]);
    }
    return;
  }
  // Tangent 3D vector of tangent coordinates g: t_1 g_0 + t_2 g_1.
  const auto tangentVector = [&frame](const Eigen::Vector2d& g) -> Eigen::Vector3d
  { return g[0] * frame.tangent1 + g[1] * frame.tangent2; };

  // ∂E/∂N_i = Σ_f −(v vᵀ + (φ c/s) n nᵀ)ᵀ g_f = Σ_f −g_f + (1 − φ c/s) ⟨n, g_f⟩ n.
  Eigen::Vector2d vertexNormalGradient = Eigen::Vector2d::Zero();
  for (int p = 0; p < frame.pointCount; ++p)
  {
    const Index j = begin + p;
    const Eigen::Vector2d g = pointGradients_.col(j);
    const Eigen::Vector2d a = tangentCoordinates_.col(j);
    const double sine = a.norm();
    vertexNormalGradient -= g;
    if (sine > 0.0)
    {
      const Eigen::Vector2d n = perpendicular(a) / sine;
      vertexNormalGradient += ((1.0 - angleOverSines_[j] * cosines_[j]) * n.dot(g)) * n;
    }
  }
  // ∂E/∂(A_f N_f) = (I − N_i N_iᵀ) ∂E/∂N_i / |Σ A N|, the same for every face of the star.
  const Eigen::Vector3d areaVectorGradient =
    tangentVector(vertexNormalGradient) / frame.areaVectorNorm;

  int p = 0;
  for (Index s = begin; s < end; ++s)
  {
    const Index f = stars_.faces[s];
    FaceSensitivity sensitivity;
    sensitivity.areaVector = areaVectorGradient;
    if (slotHasPoint_[s])
    {
      // ∂E/∂N_f = (v μᵀ + (φ/s) n nᵀ)ᵀ g = c g + (φ/s − c) ⟨n, g⟩ n − ⟨a, g⟩ N_i (μ = c v − s N_i).
      const Index j = begin + p;
      const Eigen::Vector2d g = pointGradients_.col(j);
      const Eigen::Vector2d a = tangentCoordinates_.col(j);
      const double sine = a.norm();
      const double c = cosines_[j];
      Eigen::Vector2d tangential = c * g;
      if (sine > 0.0)
      {
        const Eigen::Vector2d n = perpendicular(a) / sine;
        tangential += ((angleOverSines_[j] - c) * n.dot(g)) * n;
      }
      sensitivity.normal = tangentVector(tangential) - a.dot(g) * frame.vertexNormal;
      sensitivity.cornerAngle = cornerAngleSensitivities_[j];
      ++p;
    }
    blocks.setFaceContribution(f, stars_.corner[s], sensitivity, vertices, faces_, geometry);
  }
}

IntrinsicCovarianceEnergy::IntrinsicCovarianceEnergy(
  const Eigen::MatrixX3i& faces, const VertexStars& stars)
  : VertexStarEnergy("IntrinsicCovarianceEnergy", faces, stars)
  , logMap_(faces, stars)
{
}

double IntrinsicCovarianceEnergy::evaluate(
  const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient, Eigen::VectorXd* vertexTerms)
{
  const Index nV = stars_.numberOfVertices();
  beginEvaluation(vertices); // N_ijk, A_ijk, θ

  EvaluationAbort abort(shouldAbort_); // polled every 1,024 vertices
#pragma omp parallel for schedule(static)
  for (Index v = 0; v < nV; ++v)
  {
    if (abort.skip(v))
    {
      continue;
    }
    if (!hasTerm_[v])
    {
      terms_[v] = 0.0;
      continue; // its gradient slots stay zero (set by reset())
    }
    // Ñ_f = log_{N_i}(N_f) in tangent coordinates, weights θ_i^f.
    const IntrinsicStarFrame frame = logMap_.map(v, geometry_);
    // λ_i = λ_min(Ã_i), Ã_i = Σ θ Ñ Ñᵀ, and its unit eigenvector u.
    double lambda = 0.0;
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    if (frame.pointCount > 0)
    {
      smallestWeightedScatterEigenpair(
        logMap_.points(v, frame), logMap_.weights(v, frame), lambda, u);
    }
    terms_[v] = lambda;
    if (!gradient)
    {
      continue;
    }
    // dλ = uᵀ dÃ u: ∂λ/∂Ñ_f = 2θ ⟨Ñ_f, u⟩ u, ∂λ/∂θ = ⟨Ñ_f, u⟩².
    const auto points = logMap_.points(v, frame);
    const auto weights = logMap_.weights(v, frame);
    for (int p = 0; p < frame.pointCount; ++p)
    {
      const double projection = points.col(p).dot(u);
      logMap_.addPointSensitivity(
        v, p, (2.0 * weights[p] * projection) * u, projection * projection);
    }
    logMap_.writeFaceContributions(v, frame, vertices, geometry_, gradientBlocks_);
  }
  abort.throwIfStopped(energyName_);
  return finishEvaluation(gradient, vertexTerms);
}

IntrinsicMaxWidthEnergy::IntrinsicMaxWidthEnergy(
  const Eigen::MatrixX3i& faces, const VertexStars& stars)
  : VertexStarEnergy("IntrinsicMaxWidthEnergy", faces, stars)
  , logMap_(faces, stars)
{
}

double IntrinsicMaxWidthEnergy::evaluate(
  const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient, Eigen::VectorXd* vertexTerms)
{
  const Index nV = stars_.numberOfVertices();
  beginEvaluation(vertices); // N_ijk, A_ijk, θ

  EvaluationAbort abort(shouldAbort_); // polled every 1,024 vertices
#pragma omp parallel for schedule(static)
  for (Index v = 0; v < nV; ++v)
  {
    if (abort.skip(v))
    {
      continue;
    }
    if (!hasTerm_[v])
    {
      terms_[v] = 0.0;
      continue; // its gradient slots stay zero (set by reset())
    }
    // Ñ_f = log_{N_i}(N_f) in tangent coordinates.
    const IntrinsicStarFrame frame = logMap_.map(v, geometry_);
    // w_i² = min_{a<b} max_{f,g} ⟨Ñ_f − Ñ_g, u_ab⟩² (App. B.5.1).
    const auto points = logMap_.points(v, frame);
    const MinimumWidth2D width = computeMinimumWidth(points);
    terms_[v] = width.squaredWidth;
    if (!gradient)
    {
      continue;
    }
    if (width.edgeStart >= 0)
    {
      // E = h², h = ⟨D, u⟩, D = Ñ_M − Ñ_m, u = R w/|w|, w = Ñ_b − Ñ_a:
      // dE = 2h (⟨u, dD⟩ − ⟨D, ŵ⟩ ⟨u, dw⟩ / |w|).
      const Eigen::Vector2d& u = width.direction;
      const Eigen::Vector2d D = points.col(width.maximizer) - points.col(width.minimizer);
      const Eigen::Vector2d w = points.col(width.edgeEnd) - points.col(width.edgeStart);
      const double length = std::hypot(w[0], w[1]);
      const double h = D.dot(u);
      const Eigen::Vector2d extremeGradient = (2.0 * h) * u;
      const Eigen::Vector2d edgeGradient = (-2.0 * h * D.dot(w) / (length * length)) * u;
      logMap_.addPointSensitivity(v, width.maximizer, extremeGradient, 0.0);
      logMap_.addPointSensitivity(v, width.minimizer, -extremeGradient, 0.0);
      logMap_.addPointSensitivity(v, width.edgeEnd, edgeGradient, 0.0);
      logMap_.addPointSensitivity(v, width.edgeStart, -edgeGradient, 0.0);
    }
    logMap_.writeFaceContributions(v, frame, vertices, geometry_, gradientBlocks_);
  }
  abort.throwIfStopped(energyName_);
  return finishEvaluation(gradient, vertexTerms);
}

} // namespace developability

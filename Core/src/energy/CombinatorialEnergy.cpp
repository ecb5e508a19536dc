#include "developability/energy/CombinatorialEnergy.h"
#include "EvaluationAbort.h"

#include "developability/Errors.h"
#include "developability/mesh/MeshGeometry.h"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <limits>
#include <string>

namespace developability
{

namespace
{

/// The unit normal of the face in star slot @p slot.
Eigen::Vector3d slotNormal(const VertexStars& stars, const FaceGeometry& geometry, Index slot)
{
  return geometry.normals.row(stars.faces[slot]).transpose();
}

/// Mean N̄ of the arc of @p length slots starting at position @p start of the cyclic star of the
/// vertex whose slots begin at @p base (k faces), and its deviation Σ_σ |N_σ − N̄|², in two passes.
void arcMeanAndDeviation(const VertexStars& stars, const FaceGeometry& geometry, Index base,
  Index k, Index start, Index length, Eigen::Vector3d& mean, double& deviation)
{
  mean.setZero();
  for (Index j = 0; j < length; ++j)
  {
    mean += slotNormal(stars, geometry, base + (start + j) % k);
  }
  mean /= static_cast<double>(length);
  deviation = 0.0;
  for (Index j = 0; j < length; ++j)
  {
    deviation += (slotNormal(stars, geometry, base + (start + j) % k) - mean).squaredNorm();
  }
}

} // namespace

// --- CombinatorialEnergy ----------------------------------------------------------------------

CombinatorialEnergy::CombinatorialEnergy(const Eigen::MatrixX3i& faces, const VertexStars& stars)
  : VertexStarEnergy("CombinatorialEnergy", faces, stars, true, TipAngles::NotNeeded)
{
  const Index numberOfSlots = static_cast<Index>(stars.faces.size());
  prefixNormalSum_.resize(numberOfSlots, 3);
  prefixSquaredSum_.resize(numberOfSlots);
}

double CombinatorialEnergy::evaluate(
  const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient, Eigen::VectorXd* vertexTerms)
{
  const Index nV = stars_.numberOfVertices();
  beginEvaluation(vertices); // N_σ, A_σ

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
    const Index base = stars_.offsets[v];
    const Index k = stars_.faceDegree(v);

    // Prefix sums Σ_{u ≤ t} N_u and Σ_{u ≤ t} |N_u|² along the cyclic star (N = 0 if zero area).
    Eigen::Vector3d runningSum = Eigen::Vector3d::Zero();
    double runningSquared = 0.0;
    for (Index t = 0; t < k; ++t)
    {
      const Eigen::Vector3d N = slotNormal(stars_, geometry_, base + t);
      runningSum += N;
      runningSquared += N.squaredNorm();
      prefixNormalSum_.row(base + t) = runningSum.transpose();
      prefixSquaredSum_[base + t] = runningSquared;
    }
    const Eigen::Vector3d totalSum = runningSum;
    const double totalSquared = runningSquared;
    // Σ over positions [0, t) of the star.
    const auto normalSumBefore = [&](Index t) -> Eigen::Vector3d
    {
      return t == 0 ? Eigen::Vector3d::Zero()
                    : Eigen::Vector3d(prefixNormalSum_.row(base + t - 1).transpose());
    };
    const auto squaredSumBefore = [&](Index t)
    { return t == 0 ? 0.0 : prefixSquaredSum_[base + t - 1]; };

    // min_P π(P) over F_1 = [c_1, c_2), F_2 = [c_2, c_1 + k): per arc
    // (1/n) Σ|N_σ − N̄|² = (Σ|N_σ|² − |ΣN_σ|²/n) / n.
    double bestPi = std::numeric_limits<double>::infinity();
    Index bestFirstCut = 0;
    Index bestSecondCut = 1;
    for (Index c1 = 0; c1 + 1 < k; ++c1)
    {
      const Eigen::Vector3d sumBeforeC1 = normalSumBefore(c1);
      const double squaredBeforeC1 = squaredSumBefore(c1);
      for (Index c2 = c1 + 1; c2 < k; ++c2)
      {
        const double n1 = static_cast<double>(c2 - c1);
        const double n2 = static_cast<double>(k) - n1;
        const Eigen::Vector3d sum1 = normalSumBefore(c2) - sumBeforeC1;
        const double squared1 = squaredSumBefore(c2) - squaredBeforeC1;
        const Eigen::Vector3d sum2 = totalSum - sum1;
        const double squared2 = totalSquared - squared1;
        const double pi =
          (squared1 - sum1.squaredNorm() / n1) / n1 + (squared2 - sum2.squaredNorm() / n2) / n2;
        if (pi < bestPi)
        {
          bestPi = pi;
          bestFirstCut = c1;
          bestSecondCut = c2;
        }
      }
    }

    // π at the minimizing partition, recomputed in two passes: N̄_p, then Σ|N_σ − N̄_p|².
    const Index arcStart[2] = { bestFirstCut, bestSecondCut };
    const Index arcLength[2] = { bestSecondCut - bestFirstCut, k - (bestSecondCut - bestFirstCut) };
    Eigen::Vector3d arcMean[2];
    double pi = 0.0;
    for (int p = 0; p < 2; ++p)
    {
      double deviation = 0.0;
      arcMeanAndDeviation(
        stars_, geometry_, base, k, arcStart[p], arcLength[p], arcMean[p], deviation);
      pi += deviation / static_cast<double>(arcLength[p]);
    }
    terms_[v] = pi;
    if (!gradient)
    {
      continue;
    }
    // App. B.2: ∂π/∂N_σ = (2/n_p)(N_σ − N̄_p) for σ ∈ F_p (the N̄_p terms cancel: Σ(N_σ − N̄_p) = 0).
    for (int p = 0; p < 2; ++p)
    {
      const double scale = 2.0 / static_cast<double>(arcLength[p]);
      for (Index j = 0; j < arcLength[p]; ++j)
      {
        const Index s = base + (arcStart[p] + j) % k;
        FaceSensitivity sensitivity;
        sensitivity.normal = scale * (slotNormal(stars_, geometry_, s) - arcMean[p]);
        gradientBlocks_.setFaceContribution(
          stars_.faces[s], stars_.corner[s], sensitivity, vertices, faces_, geometry_);
      }
    }
  }
  abort.throwIfStopped(energyName_);
  return finishEvaluation(gradient, vertexTerms); // E^P = Σ_i E_i^P
}

// --- CombinatorialMaxEnergy -------------------------------------------------------------------

CombinatorialMaxEnergy::CombinatorialMaxEnergy(
  const Eigen::MatrixX3i& faces, const VertexStars& stars)
  : VertexStarEnergy("CombinatorialMaxEnergy", faces, stars, true, TipAngles::NotNeeded)
{
  for (Index v = 0; v < stars.numberOfVertices(); ++v)
  {
    if (hasTerm_[v])
    {
      maximalStarSize_ = std::max(maximalStarSize_, stars.faceDegree(v));
    }
  }
#ifdef _OPENMP
  reserveThreadScratch(omp_get_max_threads());
#else
  reserveThreadScratch(1);
#endif
}

void CombinatorialMaxEnergy::reserveThreadScratch(int numberOfThreads)
{
  if (numberOfThreads <= scratchThreads_)
  {
    return;
  }
  const size_t perThread = scratchPerThread();
  threadScratch_.resize(perThread * static_cast<size_t>(numberOfThreads));
  scratchThreads_ = numberOfThreads;
}

double CombinatorialMaxEnergy::evaluate(
  const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient, Eigen::VectorXd* vertexTerms)
{
  const Index nV = stars_.numberOfVertices();
#ifdef _OPENMP
  reserveThreadScratch(omp_get_max_threads());
#endif
  beginEvaluation(vertices); // N_σ, A_σ
  const size_t perThread = scratchPerThread();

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
#ifdef _OPENMP
    const size_t thread = static_cast<size_t>(omp_get_thread_num());
#else
    const size_t thread = 0;
#endif
    const Index base = stars_.offsets[v];
    const Index k = stars_.faceDegree(v);
    // distance[a k + b] = d(a, b) = |N_a − N_b|²; width[(L−1) k + a] = D of the arc of L faces
    // starting at position a; normals[3 a ..]: N_a.
    double* const distance = threadScratch_.data() + thread * perThread;
    double* const width = distance + k * k;

    // The star's normals side by side, then d(a, b) for all pairs, once.
    double* const normals = width + k * k;
    for (Index a = 0; a < k; ++a)
    {
      const Index f = stars_.faces[base + a];
      normals[3 * a + 0] = geometry_.normals(f, 0);
      normals[3 * a + 1] = geometry_.normals(f, 1);
      normals[3 * a + 2] = geometry_.normals(f, 2);
    }
    for (Index a = 0; a < k; ++a)
    {
      distance[a * k + a] = 0.0;
      for (Index b = a + 1; b < k; ++b)
      {
        const double d0 = normals[3 * a + 0] - normals[3 * b + 0];
        const double d1 = normals[3 * a + 1] - normals[3 * b + 1];
        const double d2 = normals[3 * a + 2] - normals[3 * b + 2];
        const double d = d0 * d0 + d1 * d1 + d2 * d2;
        distance[a * k + b] = d;
        distance[b * k + a] = d;
      }
    }
    // D[a, a] = 0; D[a, b] = max(D[a, b−1], D[a+1, b], d(a, b)) by increasing arc length.
    for (Index a = 0; a < k; ++a)
    {
      width[a] = 0.0;
    }
    for (Index length = 2; length < k; ++length)
    {
      const double* shorter = width + (length - 2) * k;
      double* current = width + (length - 1) * k;
      // The arc [a, a + length − 1]: its last position wraps once a + length − 1 reaches k.
      const Index unwrapped = k - length + 1;
      for (Index a = 0; a < unwrapped; ++a)
      {
        current[a] =
          std::max(std::max(shorter[a], shorter[a + 1]), distance[a * k + a + length - 1]);
      }
      for (Index a = unwrapped; a < k; ++a)
      {
        const Index next = a + 1 == k ? 0 : a + 1;
        current[a] =
          std::max(std::max(shorter[a], shorter[next]), distance[a * k + a + length - 1 - k]);
      }
    }

    // min_P π^max(P), π^max = max(D(F_1), D(F_2)), F_1 = [c_1, c_2), F_2 = [c_2, c_1 + k).
    double bestPi = std::numeric_limits<double>::infinity();
    Index bestFirstCut = 0;
    Index bestSecondCut = 1;
    for (Index c1 = 0; c1 + 1 < k; ++c1)
    {
      for (Index c2 = c1 + 1; c2 < k; ++c2)
      {
        const Index length1 = c2 - c1;
        const double pi =
          std::max(width[(length1 - 1) * k + c1], width[(k - length1 - 1) * k + c2]);
        if (pi < bestPi)
        {
          bestPi = pi;
          bestFirstCut = c1;
          bestSecondCut = c2;
        }
      }
    }
    terms_[v] = bestPi;
    if (!gradient)
    {
      continue;
    }

    // The maximizing arc of the minimizing partition (F_1 on ties) and its maximizing pair.
    const Index length1 = bestSecondCut - bestFirstCut;
    const bool firstArcIsWider =
      width[(length1 - 1) * k + bestFirstCut] >= width[(k - length1 - 1) * k + bestSecondCut];
    const Index arcStart = firstArcIsWider ? bestFirstCut : bestSecondCut;
    const Index arcLength = firstArcIsWider ? length1 : k - length1;
    double bestDistance = -1.0;
    Index first = -1;
    Index second = -1;
    for (Index i = 0; i < arcLength; ++i)
    {
      const Index a = arcStart + i < k ? arcStart + i : arcStart + i - k;
      for (Index j = i + 1; j < arcLength; ++j)
      {
        const Index b = arcStart + j < k ? arcStart + j : arcStart + j - k;
        if (distance[a * k + b] > bestDistance)
        {
          bestDistance = distance[a * k + b];
          first = a;
          second = b;
        }
      }
    }
    for (Index s = base; s < base + k; ++s)
    {
      gradientBlocks_.clearFaceContribution(stars_.faces[s], stars_.corner[s]);
    }
    if (first < 0)
    {
      continue; // the wider arc is a single face: π^max = 0 and its gradient vanishes
    }
    // ∇|N_1 − N_2|²: ∂/∂N_1 = 2(N_1 − N_2), ∂/∂N_2 = −2(N_1 − N_2).
    const Index s1 = base + first;
    const Index s2 = base + second;
    FaceSensitivity sensitivity;
    sensitivity.normal =
      2.0 * (slotNormal(stars_, geometry_, s1) - slotNormal(stars_, geometry_, s2));
    gradientBlocks_.setFaceContribution(
      stars_.faces[s1], stars_.corner[s1], sensitivity, vertices, faces_, geometry_);
    sensitivity.normal = -sensitivity.normal;
    gradientBlocks_.setFaceContribution(
      stars_.faces[s2], stars_.corner[s2], sensitivity, vertices, faces_, geometry_);
  }
  abort.throwIfStopped(energyName_);
  return finishEvaluation(gradient, vertexTerms); // Σ_i min_P π^max(P)
}

} // namespace developability

#include "developability/energy/CovarianceMaxEnergy.h"
#include "EvaluationAbort.h"

#include "developability/Errors.h"
#include "developability/mesh/MeshGeometry.h"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace developability
{

namespace
{

/// Zero normals (zero-area faces) are no sites.
bool isSite(const Eigen::Vector3d& normal)
{
  return normal.squaredNorm() > 0.0;
}

/// w = (b − a) × (c − a) for the sites (a, b, c), evaluated at the vertex opposite the longest
/// chord (the three expressions are equal in exact arithmetic; this one is the most accurate). The
/// longest chord of unit vectors is the one of smallest cosine, given as @p cosAB = ⟨a, b⟩ etc.
/// Returns false for a redundant triple: the sine of that largest angle is at most
/// kRedundantSiteSine (or w = 0).
bool circumcentreVector(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
  const Eigen::Vector3d& c, double cosAB, double cosBC, double cosCA, Eigen::Vector3d& w,
  double& w2)
{
  Eigen::Vector3d d, e;
  if (cosBC <= cosAB && cosBC <= cosCA)
  {
    d = b - a; // base a: (b − a) × (c − a)
    e = c - a;
  }
  else if (cosCA <= cosAB)
  {
    d = c - b; // base b: (c − b) × (a − b)
    e = a - b;
  }
  else
  {
    d = a - c; // base c: (a − c) × (b − c)
    e = b - c;
  }
  w = d.cross(e);
  w2 = w.squaredNorm();
  const double sineBound =
    kRedundantSiteSine * kRedundantSiteSine * d.squaredNorm() * e.squaredNorm();
  return w2 > 0.0 && w2 > sineBound;
}

/// φ(u) = max_f ⟨u, N_f⟩² and the first face (in star order) attaining it.
double objective(
  const Eigen::Vector3d* normals, int count, const Eigen::Vector3d& u, int& maximizingNormal)
{
  double maximum = -1.0;
  maximizingNormal = -1;
  for (int f = 0; f < count; ++f)
  {
    if (!isSite(normals[f]))
    {
      continue;
    }
    const double projection = u.dot(normals[f]);
    const double value = projection * projection;
    if (value > maximum)
    {
      maximum = value;
      maximizingNormal = f;
    }
  }
  return maximum;
}

/// True when φ(w/|w|) ≥ β with @p scaledBound = β |w|², i.e. ⟨w, N_f⟩² ≥ β |w|² for some f
/// (no normalization), testing first the face @p likelyFace and then the others; @p likelyFace
/// becomes the face that reached the bound.
bool objectiveReaches(const Eigen::Vector3d* normals, int count, const Eigen::Vector3d& w,
  double scaledBound, int& likelyFace)
{
  const double first = w.dot(normals[likelyFace]);
  if (first * first >= scaledBound)
  {
    return true;
  }
  for (int f = 0; f < count; ++f)
  {
    const double projection = w.dot(normals[f]); // zero normals give 0
    if (projection * projection >= scaledBound)
    {
      likelyFace = f;
      return true;
    }
  }
  return false;
}

/// Running minimum of φ over the candidate circumcentres of one star.
class CandidateSearch
{
public:
  CandidateSearch(const Eigen::Vector3d* normals, int count, int firstSite)
    : normals_(normals)
    , count_(count)
    , likelyFace_(firstSite)
  {
    best_.value = std::numeric_limits<double>::infinity();
  }

  /// Considers the circumcentre v of the sites a = σ_0 N_{n_0}, b, c (n_k = −1: a constant site),
  /// given the cosines ⟨a, b⟩, ⟨b, c⟩, ⟨c, a⟩, and keeps it when φ(v) is below the best so far
  /// (ties keep the earlier candidate). v is rejected without normalizing as soon as ⟨v, a⟩² or
  /// some ⟨v, N_f⟩² reaches the best φ; only then is φ(v) evaluated in full.
  void consider(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
    double cosAB, double cosBC, double cosCA, const int (&siteNormal)[3],
    const double (&siteSign)[3])
  {
    Eigen::Vector3d w;
    double w2 = 0.0;
    if (!circumcentreVector(a, b, c, cosAB, cosBC, cosCA, w, w2))
    {
      return; // redundant sites
    }
    // φ(v) ≥ ⟨v, a⟩² and ≥ ⟨v, N_f⟩²: skip v once one of them reaches the best φ.
    const double scaledBound = best_.value * w2;
    const double wa = w.dot(a);
    if (wa * wa >= scaledBound || objectiveReaches(normals_, count_, w, scaledBound, likelyFace_))
    {
      return;
    }
    const double norm = std::sqrt(w2);
    const Eigen::Vector3d v = w / norm;
    int maximizingNormal = -1;
    const double value = objective(normals_, count_, v, maximizingNormal);
    if (value < best_.value)
    {
      best_.value = value;
      best_.direction = v;
      best_.circumcentreNorm = norm;
      best_.maximizingNormal = maximizingNormal;
      best_.sites[0] = a;
      best_.sites[1] = b;
      best_.sites[2] = c;
      for (int k = 0; k < 3; ++k)
      {
        best_.siteNormal[k] = siteNormal[k];
        best_.siteSign[k] = siteSign[k];
      }
    }
  }

  bool found() const { return best_.maximizingNormal >= 0; }
  const MaximalCovarianceSolution& best() const { return best_; }

private:
  const Eigen::Vector3d* normals_;
  int count_;
  int likelyFace_; ///< the face that last rejected a candidate (checked first)
  MaximalCovarianceSolution best_;
};

/// Every candidate of a star (the enumeration of the file comment): the symmetric triples
/// (N_i, −N_i, N_j), i < j, then the triples of distinct faces i < j < l with sites
/// (N_i, σ_j N_j, σ_l N_l), up to a global sign. O(k³) triples.
/// The symmetric triples (N_i, −N_i, N_j), i < j: circumcentre ∝ N_i × N_j (the hinge stars,
/// λ = 0).
void considerSymmetricTriples(const Eigen::Vector3d* normals, int count, CandidateSearch& search)
{
  for (int i = 0; i < count; ++i)
  {
    if (!isSite(normals[i]))
    {
      continue;
    }
    const Eigen::Vector3d& Ni = normals[i];
    const double cosII = -Ni.squaredNorm();
    for (int j = i + 1; j < count; ++j)
    {
      if (!isSite(normals[j]))
      {
        continue;
      }
      const double cosIJ = Ni.dot(normals[j]);
      const int siteNormal[3] = { i, i, j };
      const double siteSign[3] = { 1.0, -1.0, 1.0 };
      search.consider(Ni, -Ni, normals[j], cosII, -cosIJ, cosIJ, siteNormal, siteSign);
    }
  }
}

void considerAllTriples(const Eigen::Vector3d* normals, int count, CandidateSearch& search)
{
  considerSymmetricTriples(normals, count, search);
  // Triples of distinct faces i < j < l with sites (N_i, σ_j N_j, σ_l N_l), up to a global sign.
  for (int i = 0; i < count; ++i)
  {
    if (!isSite(normals[i]))
    {
      continue;
    }
    const Eigen::Vector3d& Ni = normals[i];
    for (int j = i + 1; j < count; ++j)
    {
      if (!isSite(normals[j]))
      {
        continue;
      }
      const double cosIJ = Ni.dot(normals[j]);
      for (int l = j + 1; l < count; ++l)
      {
        if (!isSite(normals[l]))
        {
          continue;
        }
        const double cosJL = normals[j].dot(normals[l]);
        const double cosLI = normals[l].dot(Ni);
        for (int signs = 0; signs < 4; ++signs)
        {
          const double signJ = (signs & 1) ? -1.0 : 1.0;
          const double signL = (signs & 2) ? -1.0 : 1.0;
          const int siteNormal[3] = { i, j, l };
          const double siteSign[3] = { 1.0, signJ, signL };
          search.consider(Ni, signJ * normals[j], signL * normals[l], signJ * cosIJ,
            signJ * signL * cosJL, signL * cosLI, siteNormal, siteSign);
        }
      }
    }
  }
}

/// A deterministic pseudo-random number in [−1, 1) for (@p index, @p component) (splitmix64):
/// the perturbation that puts the hull's points in general position, the same on every run and
/// thread.
double perturbation(int index, int component)
{
  std::uint64_t z = 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(3 * index + component + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/// The triangles (outward, as point triples) of the convex hull of @p points (at least 4, in
/// general position: the caller perturbs them), by the incremental algorithm: O(n²) time.
/// Returns no triangle when the points span no volume.
std::vector<std::array<int, 3>> convexHull(const std::vector<Eigen::Vector3d>& points)
{
  const int n = static_cast<int>(points.size());
  std::vector<std::array<int, 3>> faces;
  if (n < 4)
  {
    return faces;
  }
  // A first tetrahedron: the farthest point from point 0, then from their line, then from their
  // plane.
  int p1 = 0;
  for (int k = 1; k < n; ++k)
  {
    p1 = (points[k] - points[0]).squaredNorm() > (points[p1] - points[0]).squaredNorm() ? k : p1;
  }
  const Eigen::Vector3d axis = points[p1] - points[0];
  int p2 = 0;
  double farthest = -1.0;
  for (int k = 0; k < n; ++k)
  {
    const double d = axis.cross(points[k] - points[0]).squaredNorm();
    if (d > farthest)
    {
      farthest = d;
      p2 = k;
    }
  }
  const Eigen::Vector3d planeNormal = axis.cross(points[p2] - points[0]);
  int p3 = 0;
  farthest = -1.0;
  for (int k = 0; k < n; ++k)
  {
    const double d = std::abs(planeNormal.dot(points[k] - points[0]));
    if (d > farthest)
    {
      farthest = d;
      p3 = k;
    }
  }
  const double scale = axis.norm();
  if (!(scale > 0.0) || !(farthest > 1e-24 * scale * scale * scale))
  {
    return faces; // (nearly) planar: no volume
  }
  if (planeNormal.dot(points[p3] - points[0]) > 0.0)
  {
    std::swap(p1, p2); // orient (0, p1, p2) with p3 below
  }
  faces = { { 0, p1, p2 }, { 0, p3, p1 }, { p1, p3, p2 }, { p2, p3, 0 } };
  std::vector<char> alive(faces.size(), 1);
  auto normalOf = [&points](const std::array<int, 3>& f)
  { return (points[f[1]] - points[f[0]]).cross(points[f[2]] - points[f[0]]); };
  std::vector<Eigen::Vector3d> normals = { normalOf(faces[0]), normalOf(faces[1]),
    normalOf(faces[2]), normalOf(faces[3]) };
  std::vector<char> used(static_cast<size_t>(n), 0);
  used[0] = used[p1] = used[p2] = used[p3] = 1;
  std::map<std::pair<int, int>, int> edgeFace; // directed edge -> live face
  for (int f = 0; f < 4; ++f)
  {
    for (int e = 0; e < 3; ++e)
    {
      edgeFace[{ faces[f][e], faces[f][(e + 1) % 3] }] = f;
    }
  }
  std::vector<int> visible;
  for (int p = 0; p < n; ++p)
  {
    if (used[p])
    {
      continue;
    }
    visible.clear();
    for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    {
      if (alive[f] && normals[f].dot(points[p] - points[faces[f][0]]) > 1e-15 * normals[f].norm())
      {
        visible.push_back(f);
      }
    }
    if (visible.empty())
    {
      continue; // inside
    }
    // The horizon: edges of visible faces whose other face is not visible.
    std::vector<std::pair<int, int>> horizon;
    for (const int f : visible)
    {
      alive[f] = 2; // visible, to be removed
    }
    for (const int f : visible)
    {
      for (int e = 0; e < 3; ++e)
      {
        const int a = faces[f][e];
        const int b = faces[f][(e + 1) % 3];
        const auto twin = edgeFace.find({ b, a });
        if (twin != edgeFace.end() && alive[twin->second] == 1)
        {
          horizon.emplace_back(a, b);
        }
      }
    }
    for (const int f : visible)
    {
      alive[f] = 0;
      for (int e = 0; e < 3; ++e)
      {
        edgeFace.erase({ faces[f][e], faces[f][(e + 1) % 3] });
      }
    }
    for (const auto& [a, b] : horizon)
    {
      const int f = static_cast<int>(faces.size());
      faces.push_back({ a, b, p });
      normals.push_back(normalOf(faces.back()));
      alive.push_back(1);
      edgeFace[{ a, b }] = f;
      edgeFace[{ b, p }] = f;
      edgeFace[{ p, a }] = f;
    }
    used[p] = 1;
  }
  std::vector<std::array<int, 3>> hull;
  for (size_t f = 0; f < faces.size(); ++f)
  {
    if (alive[f] == 1)
    {
      hull.push_back(faces[f]);
    }
  }
  return hull;
}

/// The candidates of a large star: the sites ±N_f (zero normals skipped, equal normals once) are
/// points on the unit sphere, the spherical Voronoi vertices of the sites are the circumcentres
/// of the facets of their convex hull (its Delaunay triangulation), so those facets (found on
/// the sites perturbed by 1e-9, for general position) are the triples to consider, each with
/// its own exact sites; the symmetric triples (N_i, −N_i, N_j) are considered too (the hinge
/// stars, λ = 0, whose hull is flat). O(k²) instead of O(k³) triples.
void considerHullCandidates(const Eigen::Vector3d* normals, int count, CandidateSearch& search)
{
  std::vector<int> siteFace;
  for (int f = 0; f < count; ++f)
  {
    if (!isSite(normals[f]))
    {
      continue;
    }
    bool repeated = false;
    for (const int g : siteFace)
    {
      repeated = repeated || normals[g] == normals[f];
    }
    if (!repeated)
    {
      siteFace.push_back(f);
    }
  }
  const int m = static_cast<int>(siteFace.size());
  // Point 2s is +N_s, point 2s + 1 is −N_s.
  std::vector<Eigen::Vector3d> points(static_cast<size_t>(2 * m));
  for (int s = 0; s < m; ++s)
  {
    const Eigen::Vector3d unit = normals[siteFace[s]].normalized();
    for (int sign = 0; sign < 2; ++sign)
    {
      const int p = 2 * s + sign;
      const Eigen::Vector3d jitter(perturbation(p, 0), perturbation(p, 1), perturbation(p, 2));
      points[p] = (sign ? -unit : unit) + 1e-9 * jitter;
    }
  }
  for (const std::array<int, 3>& facet : convexHull(points))
  {
    // Up to a global sign, the first site positive.
    int face[3];
    double sign[3];
    for (int k = 0; k < 3; ++k)
    {
      face[k] = siteFace[facet[k] / 2];
      sign[k] = facet[k] % 2 ? -1.0 : 1.0;
    }
    const double flip = sign[0];
    const Eigen::Vector3d a = (sign[0] * flip) * normals[face[0]];
    const Eigen::Vector3d b = (sign[1] * flip) * normals[face[1]];
    const Eigen::Vector3d c = (sign[2] * flip) * normals[face[2]];
    const int siteNormal[3] = { face[0], face[1], face[2] };
    const double siteSign[3] = { sign[0] * flip, sign[1] * flip, sign[2] * flip };
    search.consider(a, b, c, a.dot(b), b.dot(c), c.dot(a), siteNormal, siteSign);
  }
  considerSymmetricTriples(normals, count, search);
}

} // namespace

MaximalCovarianceSolution minimizeMaximalCovariance(const Eigen::Vector3d* normals, int count)
{
  int firstSite = -1;
  for (int f = 0; f < count && firstSite < 0; ++f)
  {
    firstSite = isSite(normals[f]) ? f : -1;
  }
  if (firstSite < 0)
  {
    return MaximalCovarianceSolution(); // no site: λ = 0, no gradient
  }
  CandidateSearch search(normals, count, firstSite);
  if (count > kEnumeratedStarSize)
  {
    considerHullCandidates(normals, count, search);
  }
  else
  {
    considerAllTriples(normals, count, search);
  }
  if (!search.found())
  {
    // All normals parallel (flat star): u ⟂ N from the triple (N, −N, e), e the axis of smallest
    // |N| component.
    const Eigen::Vector3d& N = normals[firstSite];
    Eigen::Index axis = 0;
    N.cwiseAbs().minCoeff(&axis);
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
    const int siteNormal[3] = { firstSite, firstSite, -1 };
    const double siteSign[3] = { 1.0, -1.0, 0.0 };
    search.consider(N, -N, e, -N.squaredNorm(), -N[axis], N[axis], siteNormal, siteSign);
  }
  return search.best();
}

void addMaximalCovarianceNormalGradient(const Eigen::Vector3d* normals,
  const MaximalCovarianceSolution& solution, Eigen::Vector3d* gradient)
{
  if (solution.maximizingNormal < 0)
  {
    return;
  }
  // λ = ⟨v, N_M⟩², v = w/|w|, w = (b − a) × (c − a) = a × b + b × c + c × a.
  const Eigen::Vector3d& v = solution.direction;
  const Eigen::Vector3d& M = normals[solution.maximizingNormal];
  const double vM = v.dot(M);
  // ∂⟨v, N_M⟩/∂w = (I − v vᵀ) N_M / |w| =: g.
  const Eigen::Vector3d g = (M - vM * v) / solution.circumcentreNorm;
  const Eigen::Vector3d& a = solution.sites[0];
  const Eigen::Vector3d& b = solution.sites[1];
  const Eigen::Vector3d& c = solution.sites[2];
  // ∂w/∂a = [· × (b − c)] etc., so ∂λ/∂a = 2⟨v, N_M⟩ (b − c) × g (cyclically).
  const Eigen::Vector3d siteGradients[3] = { (2.0 * vM) * (b - c).cross(g),
    (2.0 * vM) * (c - a).cross(g), (2.0 * vM) * (a - b).cross(g) };
  for (int k = 0; k < 3; ++k)
  {
    if (solution.siteNormal[k] >= 0)
    {
      gradient[solution.siteNormal[k]] += solution.siteSign[k] * siteGradients[k]; // site = σ N
    }
  }
  gradient[solution.maximizingNormal] += (2.0 * vM) * v; // ∂λ/∂N_M at fixed v
}

CovarianceMaxEnergy::CovarianceMaxEnergy(const Eigen::MatrixX3i& faces, const VertexStars& stars)
  : VertexStarEnergy("CovarianceMaxEnergy", faces, stars, true, TipAngles::NotNeeded)
{
  slotNormals_.assign(stars.faces.size(), Eigen::Vector3d::Zero());
  slotNormalGradients_.assign(stars.faces.size(), Eigen::Vector3d::Zero());
  directions_.resize(stars.numberOfVertices(), 3);
}

double CovarianceMaxEnergy::evaluate(
  const Eigen::MatrixX3d& vertices, Eigen::MatrixX3d* gradient, Eigen::VectorXd* vertexTerms)
{
  const Index nV = stars_.numberOfVertices();
  beginEvaluation(vertices); // N_ijk (zero for zero-area faces)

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
      directions_.row(v).setZero();
      continue; // its gradient slots stay zero (set by reset())
    }
    const Index begin = stars_.offsets[v];
    const int count = static_cast<int>(stars_.offsets[v + 1] - begin);
    // The normals N_f, f ∈ St(i), in star order.
    for (int s = 0; s < count; ++s)
    {
      slotNormals_[begin + s] = geometry_.normals.row(stars_.faces[begin + s]).transpose();
    }
    // λ_i^max = min over the Voronoi-vertex candidates v of φ(v) = max_f ⟨v, N_f⟩² (eq. 6).
    const MaximalCovarianceSolution solution =
      minimizeMaximalCovariance(&slotNormals_[begin], count);
    terms_[v] = solution.value;
    directions_.row(v) = solution.direction.transpose();
    if (!gradient)
    {
      continue;
    }
    // ∂λ_i/∂N_f through v(a, b, c) and N_M (App. B.4), then the face chain rule (eq. 8).
    for (int s = 0; s < count; ++s)
    {
      slotNormalGradients_[begin + s].setZero();
    }
    addMaximalCovarianceNormalGradient(
      &slotNormals_[begin], solution, &slotNormalGradients_[begin]);
    for (int s = 0; s < count; ++s)
    {
      const Index f = stars_.faces[begin + s];
      const int c = stars_.corner[begin + s];
      if (slotNormalGradients_[begin + s].isZero(0.0))
      {
        gradientBlocks_.clearFaceContribution(f, c);
        continue;
      }
      FaceSensitivity sensitivity;
      sensitivity.normal = slotNormalGradients_[begin + s];
      gradientBlocks_.setFaceContribution(f, c, sensitivity, vertices, faces_, geometry_);
    }
  }
  abort.throwIfStopped(energyName_);
  return finishEvaluation(gradient, vertexTerms); // E^max = Σ λ_i^max
}

} // namespace developability

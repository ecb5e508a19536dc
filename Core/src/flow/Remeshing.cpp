#include "developability/flow/Remeshing.h"

#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

namespace developability
{
namespace
{

/// A triangle with a single small corner is a cap (flip) rather than a needle (collapse) when the
/// edge opposite that corner exceeds this fraction of the sum of the other two edges.
constexpr double capOppositeEdgeRatio = 0.1;

/// A new triangle is degenerate when |(f_j − f_i) × (f_k − f_i)| ≤ this · (longest edge)²:
/// 100 times stricter than validateTriangleMesh(), so accepted edits always pass validation.
constexpr double degenerateAreaRatio = 1e-12;

/// A corner is small below the threshold; a NaN angle (non-finite coordinates) counts as small so
/// that it reaches the validation.
bool isSmallAngle(double angle, double minimumAngle)
{
  return !(angle >= minimumAngle);
}

int countSmallCorners(const TriangleGeometry& geometry, double minimumAngle)
{
  int count = 0;
  for (int corner = 0; corner < 3; ++corner)
  {
    count += isSmallAngle(geometry.angles[corner], minimumAngle) ? 1 : 0;
  }
  return count;
}

bool isNonDegenerate(const std::array<Eigen::Vector3d, 3>& p)
{
  const double doubleArea = (p[1] - p[0]).cross(p[2] - p[0]).norm();
  const double longest2 = std::max(
    { (p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(), (p[0] - p[2]).squaredNorm() });
  return doubleArea > degenerateAreaRatio * longest2;
}

TriangleGeometry geometryOf(const std::array<Eigen::Vector3d, 3>& p)
{
  return computeTriangleGeometry(p[0], p[1], p[2]);
}

/// A trigonometry-free filter in front of countSmallCorners(geometryOf(p)) > 0, which costs three
/// atan2 per face (most of a remeshing call once the rest was linear): false only when every
/// corner is certainly not small, u·w ≤ (cos θ_min − 1e-9) |u| |w| for its edges u, w. A small
/// corner has u·w / |u||w| = cos θ > cos θ_min, far above that bound next to rounding (~1e-16),
/// so the filter never drops one; zero-length edges and NaN pass it to the exact test.
bool mayHaveSmallCorner(const std::array<Eigen::Vector3d, 3>& p, double cosineBound)
{
  for (int corner = 0; corner < 3; ++corner)
  {
    const Eigen::Vector3d u = p[(corner + 1) % 3] - p[corner];
    const Eigen::Vector3d w = p[(corner + 2) % 3] - p[corner];
    const double lengths = u.norm() * w.norm();
    if (!(lengths > 0.0 && u.dot(w) <= cosineBound * lengths))
    {
      return true;
    }
  }
  return false;
}

/// The bound of mayHaveSmallCorner() for @p minimumAngle.
double smallCornerCosineBound(double minimumAngle)
{
  return std::cos(minimumAngle) - 1e-9;
}

/// The repair a triangle with a small corner needs (paper §4.3), and the corner it is about: for a
/// flip the corner opposite the longest edge, for a collapse the small corner opposite the short
/// edge.
enum class Repair
{
  FlipLongestEdge,
  CollapseShortEdge,
};

std::pair<Repair, int> planRepair(
  const TriangleGeometry& geometry, double minimumAngle, const std::array<Eigen::Vector3d, 3>& p)
{
  int largest = 0;
  int smallest = 0;
  for (int corner = 1; corner < 3; ++corner)
  {
    largest = geometry.angles[corner] > geometry.angles[largest] ? corner : largest;
    smallest = geometry.angles[corner] < geometry.angles[smallest] ? corner : smallest;
  }
  if (countSmallCorners(geometry, minimumAngle) >= 2)
  {
    return { Repair::FlipLongestEdge, largest };
  }
  // One small corner at s: a needle when its opposite edge is short against the other two.
  const Eigen::Vector3d& ps = p[smallest];
  const Eigen::Vector3d& pu = p[(smallest + 1) % 3];
  const Eigen::Vector3d& pw = p[(smallest + 2) % 3];
  const double opposite = (pw - pu).norm();
  const double others = (pu - ps).norm() + (pw - ps).norm();
  if (opposite > capOppositeEdgeRatio * others)
  {
    return { Repair::FlipLongestEdge, largest };
  }
  return { Repair::CollapseShortEdge, smallest };
}

/// True when the O(#F) scan finds a small corner or an index out of range (either needs the full,
/// validated path).
bool needsRemeshing(const TriangleMesh& mesh, double minimumAngle)
{
  const Index nV = mesh.numberOfVertices();
  const double cosineBound = smallCornerCosineBound(minimumAngle);
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    std::array<Eigen::Vector3d, 3> p;
    for (int c = 0; c < 3; ++c)
    {
      const Index v = mesh.faces(f, c);
      if (v < 0 || v >= nV)
      {
        return true;
      }
      p[c] = mesh.vertices.row(v).transpose();
    }
    if (mayHaveSmallCorner(p, cosineBound) && countSmallCorners(geometryOf(p), minimumAngle) > 0)
    {
      return true;
    }
  }
  return false;
}

/// A face list with live vertex → face incidences, edited in place by flips and collapses. Vertex
/// indices never change (removed vertices only become isolated); faces keep their slots.
class SmallAngleEditor
{
public:
  SmallAngleEditor(const TriangleMesh& mesh, const RemeshingOptions& options)
    : positions_(mesh.vertices)
    , vertexRemoved_(static_cast<size_t>(mesh.numberOfVertices()), 0)
    , collapsedInto_(static_cast<size_t>(mesh.numberOfVertices()), -1)
    , fixed_(options.fixedVertices)
    , minimumAngle_(options.minimumAngle)
  {
    faces_.reserve(static_cast<size_t>(mesh.numberOfFaces()));
    for (Index f = 0; f < mesh.numberOfFaces(); ++f)
    {
      faces_.push_back(mesh.faces.row(f).transpose());
    }
    faceAlive_.assign(faces_.size(), 1);
    fixed_.resize(static_cast<size_t>(mesh.numberOfVertices()), 0);
  }

  /// One pass over the triangles with a small corner, worst first. Returns the number of edits.
  Index runPass(RemeshingResult& counters)
  {
    startPass();
    // Triangles with a small corner, ordered by their smallest angle (ties by index).
    std::vector<std::pair<double, Index>> candidates;
    const double cosineBound = smallCornerCosineBound(minimumAngle_);
    for (Index f = 0; f < static_cast<Index>(faces_.size()); ++f)
    {
      const std::array<Eigen::Vector3d, 3> p = cornerPositions(faces_[f]);
      if (!mayHaveSmallCorner(p, cosineBound))
      {
        continue;
      }
      const TriangleGeometry g = geometryOf(p);
      if (countSmallCorners(g, minimumAngle_) > 0)
      {
        candidates.emplace_back(g.angles.minCoeff(), f);
      }
    }
    std::sort(candidates.begin(), candidates.end());

    Index edits = 0;
    for (const auto& candidate : candidates)
    {
      const Index f = candidate.second;
      // A triangle near an earlier edit of this pass waits for the next pass; an untouched one
      // is still exactly the triangle measured above.
      if (!faceAlive_[f] || touched_[faces_[f][0]] || touched_[faces_[f][1]] ||
        touched_[faces_[f][2]])
      {
        continue;
      }
      const std::array<Eigen::Vector3d, 3> p = cornerPositions(faces_[f]);
      const auto [repair, corner] = planRepair(geometryOf(p), minimumAngle_, p);
      if (repair == Repair::FlipLongestEdge)
      {
        const bool flipped = tryFlip(f, corner);
        counters.flips += flipped ? 1 : 0;
        counters.refusedFlips += flipped ? 0 : 1;
        edits += flipped ? 1 : 0;
      }
      else
      {
        const bool collapsed = tryCollapse(f, corner);
        counters.collapses += collapsed ? 1 : 0;
        counters.refusedCollapses += collapsed ? 0 : 1;
        edits += collapsed ? 1 : 0;
      }
    }
    return edits;
  }

  /// All #V vertices (removed ones unreferenced) and the live faces in slot order.
  TriangleMesh currentMesh() const
  {
    TriangleMesh mesh;
    mesh.vertices = positions_;
    mesh.faces.resize(
      static_cast<Index>(std::count(faceAlive_.begin(), faceAlive_.end(), static_cast<char>(1))),
      3);
    Index row = 0;
    for (size_t f = 0; f < faces_.size(); ++f)
    {
      if (faceAlive_[f])
      {
        mesh.faces.row(row++) = faces_[f].transpose();
      }
    }
    return mesh;
  }

  bool isRemoved(Index v) const { return vertexRemoved_[v] != 0; }
  /// The vertex @p v is now: itself, or the kept endpoint of the collapses that removed it.
  Index survivorOf(Index v) const
  {
    while (collapsedInto_[v] >= 0)
    {
      v = collapsedInto_[v];
    }
    return v;
  }

private:
  /// Drops dead faces, rebuilds the incidences and clears the touched marks.
  void startPass()
  {
    std::vector<Eigen::Vector3i> alive;
    alive.reserve(faces_.size());
    for (size_t f = 0; f < faces_.size(); ++f)
    {
      if (faceAlive_[f])
      {
        alive.push_back(faces_[f]);
      }
    }
    faces_ = std::move(alive);
    faceAlive_.assign(faces_.size(), 1);
    vertexFaces_.assign(static_cast<size_t>(positions_.rows()), {});
    for (Index f = 0; f < static_cast<Index>(faces_.size()); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        vertexFaces_[faces_[f][c]].push_back(f);
      }
    }
    touched_.assign(static_cast<size_t>(positions_.rows()), 0);
  }

  Eigen::Vector3d position(Index v) const { return positions_.row(v).transpose(); }

  std::array<Eigen::Vector3d, 3> cornerPositions(const Eigen::Vector3i& t) const
  {
    return { position(t[0]), position(t[1]), position(t[2]) };
  }

  static bool contains(const Eigen::Vector3i& t, Index v)
  {
    return t[0] == v || t[1] == v || t[2] == v;
  }

  static Index thirdVertex(const Eigen::Vector3i& t, Index a, Index b)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (t[c] != a && t[c] != b)
      {
        return t[c];
      }
    }
    return -1;
  }

  static void eraseValue(std::vector<Index>& list, Index value)
  {
    list.erase(std::remove(list.begin(), list.end(), value), list.end());
  }

  /// The face other than @p excluded containing edge ab, or −1 (ab is a boundary edge).
  Index otherFaceOfEdge(Index a, Index b, Index excluded) const
  {
    for (const Index f : vertexFaces_[a])
    {
      if (f != excluded && contains(faces_[f], b))
      {
        return f;
      }
    }
    return -1;
  }

  bool hasEdge(Index u, Index v) const
  {
    for (const Index f : vertexFaces_[u])
    {
      if (contains(faces_[f], v))
      {
        return true;
      }
    }
    return false;
  }

  /// The one-ring of @p v, sorted.
  std::vector<Index> neighbours(Index v) const
  {
    std::vector<Index> ring;
    for (const Index f : vertexFaces_[v])
    {
      for (int c = 0; c < 3; ++c)
      {
        if (faces_[f][c] != v)
        {
          ring.push_back(faces_[f][c]);
        }
      }
    }
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    return ring;
  }

  /// In a manifold fan, an interior vertex has as many neighbours as faces, a boundary one more.
  bool isBoundaryVertex(Index v) const { return neighbours(v).size() > vertexFaces_[v].size(); }

  bool isFixed(Index v) const { return fixed_[v] != 0; }

  /// Flips the edge ab opposite corner @p corner of face f = (c, a, b) (rotated): f and its
  /// neighbour g = (b, a, d) become (a, d, c) and (d, b, c).
  bool tryFlip(Index f, int corner)
  {
    const Eigen::Vector3i t = faces_[f];
    const Index c = t[corner];
    const Index a = t[(corner + 1) % 3];
    const Index b = t[(corner + 2) % 3];
    // The edge must be interior, and the new edge cd new.
    const Index g = otherFaceOfEdge(a, b, f);
    if (g < 0)
    {
      return false;
    }
    const Index d = thirdVertex(faces_[g], a, b);
    if (d == c || hasEdge(c, d))
    {
      return false;
    }
    const Eigen::Vector3i first(a, d, c);
    const Eigen::Vector3i second(d, b, c);
    const std::array<Eigen::Vector3d, 3> firstPositions = cornerPositions(first);
    const std::array<Eigen::Vector3d, 3> secondPositions = cornerPositions(second);
    if (!isNonDegenerate(firstPositions) || !isNonDegenerate(secondPositions))
    {
      return false;
    }
    // No fold-over: each new normal agrees with the neighbour's normal and with the normal of the
    // quad (c, a, d, b) (the sum of the two area vectors). The small-angle face's own normal is
    // not used: a cap's normal is ill-conditioned and would refuse flips that fold nothing.
    const TriangleGeometry oldF = geometryOf(cornerPositions(t));
    const TriangleGeometry oldG = geometryOf(cornerPositions(faces_[g]));
    const Eigen::Vector3d quadNormal = oldF.area * oldF.normal + oldG.area * oldG.normal;
    const TriangleGeometry newFirst = geometryOf(firstPositions);
    const TriangleGeometry newSecond = geometryOf(secondPositions);
    for (const TriangleGeometry* created : { &newFirst, &newSecond })
    {
      if (!(created->normal.dot(quadNormal) > 0.0) || !(created->normal.dot(oldG.normal) > 0.0))
      {
        return false;
      }
    }
    // The pair must lose small corners, or keep as many with a larger smallest corner (a cap
    // whose flip leaves corners between half the threshold and the threshold). The pair
    // (small corners, −smallest corner) decreases lexicographically, so flips cannot cycle and
    // the passes terminate.
    const int newSmall =
      countSmallCorners(newFirst, minimumAngle_) + countSmallCorners(newSecond, minimumAngle_);
    const int oldSmall =
      countSmallCorners(oldF, minimumAngle_) + countSmallCorners(oldG, minimumAngle_);
    const double newSmallest = std::min(newFirst.angles.minCoeff(), newSecond.angles.minCoeff());
    const double oldSmallest = std::min(oldF.angles.minCoeff(), oldG.angles.minCoeff());
    if (newSmall > oldSmall || (newSmall == oldSmall && !(newSmallest > oldSmallest)))
    {
      return false;
    }

    // Apply: f ← (a, d, c), g ← (d, b, c); a leaves g, b leaves f, c joins g, d joins f.
    faces_[f] = first;
    faces_[g] = second;
    eraseValue(vertexFaces_[a], g);
    eraseValue(vertexFaces_[b], f);
    vertexFaces_[c].push_back(g);
    vertexFaces_[d].push_back(f);
    for (const Index v : { a, b, c, d })
    {
      touched_[v] = 1;
    }
    return true;
  }

  /// Collapses the edge ab opposite the small corner @p corner of face f = (c, a, b) (rotated),
  /// with g = (b, a, d) the face across ab (absent on the boundary).
  bool tryCollapse(Index f, int corner)
  {
    const Eigen::Vector3i t = faces_[f];
    const Index c = t[corner];
    const Index a = t[(corner + 1) % 3];
    const Index b = t[(corner + 2) % 3];
    const Index g = otherFaceOfEdge(a, b, f);
    const bool boundaryEdge = g < 0;
    const Index d = boundaryEdge ? -1 : thirdVertex(faces_[g], a, b);
    const bool aBoundary = isBoundaryVertex(a);
    const bool bBoundary = isBoundaryVertex(b);

    // Which endpoint survives, and where: never move a fixed vertex, keep the boundary in place.
    if (isFixed(a) && isFixed(b))
    {
      return false;
    }
    if (!boundaryEdge && aBoundary && bBoundary)
    {
      return false;
    }
    Index kept = std::min(a, b);
    Eigen::Vector3d target = 0.5 * (position(a) + position(b));
    auto keepEndpoint = [&](Index v)
    {
      kept = v;
      target = position(v);
    };
    if (boundaryEdge)
    {
      if (isFixed(a) || isFixed(b))
      {
        keepEndpoint(isFixed(a) ? a : b);
      }
    }
    else if (aBoundary || bBoundary)
    {
      const Index boundaryEnd = aBoundary ? a : b;
      const Index interiorEnd = aBoundary ? b : a;
      if (isFixed(interiorEnd))
      {
        return false;
      }
      keepEndpoint(boundaryEnd);
    }
    else if (isFixed(a) || isFixed(b))
    {
      keepEndpoint(isFixed(a) ? a : b);
    }
    const Index removed = kept == a ? b : a;

    // Link condition: the one-rings of a and b share exactly the opposite vertices.
    const std::vector<Index> ringA = neighbours(a);
    const std::vector<Index> ringB = neighbours(b);
    std::vector<Index> common;
    std::set_intersection(
      ringA.begin(), ringA.end(), ringB.begin(), ringB.end(), std::back_inserter(common));
    std::vector<Index> opposite = { c };
    if (!boundaryEdge)
    {
      opposite.push_back(d);
    }
    std::sort(opposite.begin(), opposite.end());
    if (common != opposite)
    {
      return false;
    }
    // Each opposite vertex loses one face: keep ≥ 3 at interior vertices, ≥ 1 on the boundary.
    for (const Index o : opposite)
    {
      const size_t required = isBoundaryVertex(o) ? 1 : 3;
      if (vertexFaces_[o].size() - 1 < required)
      {
        return false;
      }
    }
    const size_t mergedFaces = vertexFaces_[a].size() + vertexFaces_[b].size() - opposite.size();
    if (mergedFaces < ((aBoundary || bBoundary) ? 1u : 3u))
    {
      return false;
    }

    // Every surviving triangle of the merged star keeps a positive area, its orientation and its
    // number of small corners at most.
    for (const Index endpoint : { a, b })
    {
      for (const Index h : vertexFaces_[endpoint])
      {
        if (h == f || h == g)
        {
          continue;
        }
        const std::array<Eigen::Vector3d, 3> before = cornerPositions(faces_[h]);
        std::array<Eigen::Vector3d, 3> after = before;
        for (int k = 0; k < 3; ++k)
        {
          after[k] = faces_[h][k] == endpoint ? target : before[k];
        }
        if (!isNonDegenerate(after))
        {
          return false;
        }
        const TriangleGeometry old = geometryOf(before);
        const TriangleGeometry moved = geometryOf(after);
        if (!(moved.normal.dot(old.normal) > 0.0) ||
          countSmallCorners(moved, minimumAngle_) > countSmallCorners(old, minimumAngle_))
        {
          return false;
        }
      }
    }

    // Apply: move the kept vertex, delete f (and g), re-attach the removed vertex's other faces.
    positions_.row(kept) = target.transpose();
    for (const Index h : std::vector<Index>(vertexFaces_[removed]))
    {
      if (h == f || h == g)
      {
        faceAlive_[h] = 0;
        for (int k = 0; k < 3; ++k)
        {
          if (faces_[h][k] != removed)
          {
            eraseValue(vertexFaces_[faces_[h][k]], h);
          }
        }
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        faces_[h][k] = faces_[h][k] == removed ? kept : faces_[h][k];
      }
      vertexFaces_[kept].push_back(h);
    }
    vertexFaces_[removed].clear();
    vertexRemoved_[removed] = 1;
    collapsedInto_[removed] = kept;
    touched_[a] = 1;
    touched_[b] = 1;
    return true;
  }

  Eigen::MatrixX3d positions_;
  std::vector<Eigen::Vector3i> faces_;
  std::vector<char> faceAlive_;
  std::vector<std::vector<Index>> vertexFaces_;
  std::vector<char> vertexRemoved_;
  std::vector<Index> collapsedInto_; ///< per vertex: the kept endpoint of its collapse, or −1
  std::vector<char> touched_;
  std::vector<char> fixed_;
  double minimumAngle_;
};

/// Guards the edits: the mesh after a pass must be a valid manifold with the input's Euler
/// characteristic and boundary-loop count and no more zero-area triangles than the input's
/// @p inputZeroAreaFaces (edits never make one; one the optimizer made may be beyond repair).
/// Throws TopologyError otherwise (an internal error).
void verifyPass(const TriangleMesh& current, Index eulerCharacteristic, Index boundaryLoops,
  Index inputZeroAreaFaces, int pass)
{
  const std::string where = "remeshSmallAngles: internal error after pass " + std::to_string(pass);
  try
  {
    const HalfedgeMesh connectivity(current.faces, current.numberOfVertices());
    connectivity.validate();
    if (connectivity.eulerCharacteristic() != eulerCharacteristic ||
      connectivity.numberOfBoundaryLoops() != boundaryLoops)
    {
      throw TopologyError("Euler characteristic or boundary loops changed");
    }
  }
  catch (const std::exception& error)
  {
    throw TopologyError(where + ": " + error.what());
  }
  // The combinatorial checks are the HalfedgeMesh's above; the geometric ones remain.
  MeshValidationReport report = validateTriangleGeometry(current);
  if (report.zeroAreaFaces <= inputZeroAreaFaces)
  {
    report.zeroAreaFaces = 0;
  }
  if (!report.isValid())
  {
    throw TopologyError(where + ": " + report.describe());
  }
}

void throwIfAborted(const RemeshingOptions& options)
{
  if (options.shouldAbort && options.shouldAbort())
  {
    throw OperationAborted("aborted while remeshing");
  }
}

} // namespace

RemeshingResult remeshSmallAngles(const TriangleMesh& mesh, const RemeshingOptions& options)
{
  const Index nV = mesh.numberOfVertices();
  if (!std::isfinite(options.minimumAngle) || options.minimumAngle < 0.0 ||
    options.minimumAngle >= M_PI / 3.0)
  {
    throw InvalidInputError("remeshSmallAngles: minimumAngle must lie in [0, pi/3)");
  }
  if (options.maximumPasses < 0)
  {
    throw InvalidInputError("remeshSmallAngles: maximumPasses must be >= 0");
  }
  if (!options.fixedVertices.empty() && static_cast<Index>(options.fixedVertices.size()) != nV)
  {
    throw InvalidInputError("remeshSmallAngles: fixedVertices has " +
      std::to_string(options.fixedVertices.size()) + " entries for " + std::to_string(nV) +
      " vertices");
  }

  RemeshingResult result;
  // Cheap exit: no small corner, nothing to do (the common case after every optimizer step).
  if (!needsRemeshing(mesh, options.minimumAngle))
  {
    result.mesh = mesh;
    result.vertexSource.resize(static_cast<size_t>(nV));
    for (Index v = 0; v < nV; ++v)
    {
      result.vertexSource[v] = v;
    }
    result.vertexDestination = result.vertexSource;
    return result;
  }

  throwIfAborted(options);
  // Full path: validate, then remember the invariants the edits must keep. A zero-area triangle
  // (an optimizer step can squash one flat) is what remeshing repairs, not an input error.
  MeshValidationReport inputReport = validateTriangleMesh(mesh);
  const Index inputZeroAreaFaces = inputReport.zeroAreaFaces;
  inputReport.zeroAreaFaces = 0;
  if (!inputReport.isValid())
  {
    requireValidTriangleMesh(mesh); // throws the typed error with the full description
  }
  const HalfedgeMesh input(mesh.faces, nV);
  const Index eulerCharacteristic = input.eulerCharacteristic();
  const Index boundaryLoops = input.numberOfBoundaryLoops();

  // Passes of flips and collapses, each verified.
  SmallAngleEditor editor(mesh, options);
  for (int pass = 0; pass < options.maximumPasses; ++pass)
  {
    throwIfAborted(options);
    if (editor.runPass(result) == 0)
    {
      break;
    }
    throwIfAborted(options);
    verifyPass(editor.currentMesh(), eulerCharacteristic, boundaryLoops, inputZeroAreaFaces, pass);
  }

  // Compact: drop the collapsed-away vertices, renumber the faces.
  const TriangleMesh edited = editor.currentMesh();
  std::vector<Index> inputToOutput(static_cast<size_t>(nV), -1);
  for (Index v = 0; v < nV; ++v)
  {
    if (!editor.isRemoved(v))
    {
      inputToOutput[v] = static_cast<Index>(result.vertexSource.size());
      result.vertexSource.push_back(v);
    }
  }
  result.vertexDestination.resize(static_cast<size_t>(nV));
  for (Index v = 0; v < nV; ++v)
  {
    result.vertexDestination[v] = inputToOutput[editor.survivorOf(v)];
  }
  const Index nOut = static_cast<Index>(result.vertexSource.size());
  result.mesh.vertices.resize(nOut, 3);
  for (Index o = 0; o < nOut; ++o)
  {
    result.mesh.vertices.row(o) = edited.vertices.row(result.vertexSource[o]);
  }
  result.mesh.faces.resize(edited.numberOfFaces(), 3);
  for (Index f = 0; f < edited.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      result.mesh.faces(f, c) = inputToOutput[edited.faces(f, c)];
    }
  }

  // Small corners that are left.
  for (Index f = 0; f < result.mesh.numberOfFaces(); ++f)
  {
    result.remainingSmallAngles +=
      countSmallCorners(geometryOf({ result.mesh.vertices.row(result.mesh.faces(f, 0)).transpose(),
                          result.mesh.vertices.row(result.mesh.faces(f, 1)).transpose(),
                          result.mesh.vertices.row(result.mesh.faces(f, 2)).transpose() }),
        options.minimumAngle);
  }
  return result;
}

} // namespace developability

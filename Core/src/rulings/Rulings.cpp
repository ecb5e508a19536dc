#include "developability/rulings/Rulings.h"

#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace developability
{

namespace
{

/// Line samples bucketed in a uniform grid of cubic cells, for "is a line near this point".
class SampleGrid
{
public:
  explicit SampleGrid(double cell)
    : cell_(cell)
  {
  }
  void add(const Eigen::Vector3d& p, Index line) { cells_[key(p)].push_back({ p, line }); }
  /// True when a sample of a line other than @p line lies within @p radius of @p p.
  bool near(const Eigen::Vector3d& p, double radius, Index line) const
  {
    const long long i = coordinate(p.x()), j = coordinate(p.y()), k = coordinate(p.z());
    const int reach = static_cast<int>(std::ceil(radius / cell_));
    for (long long a = i - reach; a <= i + reach; ++a)
    {
      for (long long b = j - reach; b <= j + reach; ++b)
      {
        for (long long c = k - reach; c <= k + reach; ++c)
        {
          const auto found = cells_.find(pack(a, b, c));
          if (found == cells_.end())
          {
            continue;
          }
          for (const auto& [q, owner] : found->second)
          {
            if (owner != line && (q - p).squaredNorm() < radius * radius)
            {
              return true;
            }
          }
        }
      }
    }
    return false;
  }

private:
  long long coordinate(double x) const { return static_cast<long long>(std::floor(x / cell_)); }
  static long long pack(long long i, long long j, long long k)
  {
    return ((i & 0x1FFFFF) << 42) | ((j & 0x1FFFFF) << 21) | (k & 0x1FFFFF);
  }
  long long key(const Eigen::Vector3d& p) const
  {
    return pack(coordinate(p.x()), coordinate(p.y()), coordinate(p.z()));
  }
  double cell_;
  std::unordered_map<long long, std::vector<std::pair<Eigen::Vector3d, Index>>> cells_;
};

} // namespace

RulingsResult traceRulings(const TriangleMesh& mesh, const Eigen::MatrixX3d& rulingDirection,
  const Eigen::VectorXd& energy, const std::vector<Index>* patchId, const RulingsOptions& options)
{
  const Index nV = mesh.numberOfVertices();
  const Index nF = mesh.numberOfFaces();
  if (rulingDirection.rows() != nV || energy.size() != nV)
  {
    throw InvalidInputError("the rulings need one ruling direction and one energy per vertex");
  }
  if (patchId && static_cast<Index>(patchId->size()) != nF)
  {
    throw InvalidInputError("the rulings need one PatchId per triangle");
  }
  if (!(options.spacing > 0.0) || !std::isfinite(options.spacing))
  {
    throw InvalidInputError("the rulings' spacing must be a positive number");
  }
  if (!(options.energyThreshold >= 0.0) || !(options.agreement >= 0.0 && options.agreement <= 1.0))
  {
    throw InvalidInputError(
      "the rulings' energy threshold must be >= 0 and their agreement in [0, 1]");
  }
  RulingsResult result;
  if (nF == 0)
  {
    return result;
  }
  const HalfedgeMesh connectivity(mesh.faces, nV);
  const Eigen::Vector3d lo = mesh.vertices.colwise().minCoeff();
  const Eigen::Vector3d hi = mesh.vertices.colwise().maxCoeff();
  const double diagonal = std::max((hi - lo).norm(), 1e-300);
  const double spacing = options.spacing * diagonal;

  // Bent triangles: a triangle sharing one of their corners is turned by more than bentAngle.
  std::vector<Eigen::Vector3d> faceNormal(static_cast<size_t>(nF), Eigen::Vector3d::Zero());
  std::vector<std::vector<Index>> facesAt(static_cast<size_t>(nV));
  for (Index f = 0; f < nF; ++f)
  {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d n = (Eigen::Vector3d(mesh.vertices.row(mesh.faces(f, 1))) - a)
                                .cross(Eigen::Vector3d(mesh.vertices.row(mesh.faces(f, 2))) - a);
    faceNormal[f] = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      facesAt[mesh.faces(f, k)].push_back(f);
    }
  }
  const double bentCosine = std::cos(options.bentAngle * 3.14159265358979323846 / 180.0);
  std::vector<char> bent(static_cast<size_t>(nF), 0);
  for (Index f = 0; f < nF; ++f)
  {
    for (int k = 0; k < 3 && !bent[f]; ++k)
    {
      for (const Index g : facesAt[mesh.faces(f, k)])
      {
        if (faceNormal[f].dot(faceNormal[g]) < bentCosine)
        {
          bent[f] = 1;
          break;
        }
      }
    }
  }

  // Per triangle that carries a line: its pencil of rulings. In the triangle's plane (a frame
  // centred at its centroid, scaled by its longest edge) each corner's ruling is a line
  // L_k = (m_k, −m_k·q_k) in homogeneous coordinates (m_k its normal, q_k the corner); the pencil
  // is the point F (homogeneous, |F| = 1) nearest to lying on all three, the eigenvector of the
  // smallest eigenvalue of Σ L_k L_kᵀ. The ruling at a point q of the triangle is the line through
  // q and F: towards a finite F where the rulings meet (a cone's apex), along F's direction where
  // they are parallel (F at infinity, a cylinder). So a line crosses each triangle in one straight
  // segment, and on a cone or a cylinder, whose corner rulings meet in one point or are parallel,
  // that segment is the generator itself.
  struct Pencil
  {
    Eigen::Vector3d origin, first, second; // the frame: centroid, in-plane unit axes
    double scale = 1.0;                    // its unit length: the longest edge
    Eigen::Vector3d focus;                 // F = (x, y, w) in the frame
  };
  std::vector<Eigen::Vector3d> direction(static_cast<size_t>(nF), Eigen::Vector3d::Zero());
  std::vector<Pencil> pencil(static_cast<size_t>(nF));
  std::vector<char> usable(static_cast<size_t>(nF), 0);
  for (Index f = 0; f < nF; ++f)
  {
    const Eigen::Vector3d& normal = faceNormal[f];
    if (normal.isZero())
    {
      continue; // a zero-area triangle
    }
    Eigen::Vector3d r[3];
    bool ok = true;
    for (int k = 0; k < 3; ++k)
    {
      const Index v = mesh.faces(f, k);
      r[k] = rulingDirection.row(v).transpose();
      ok = ok && std::isfinite(energy[v]) && energy[v] <= options.energyThreshold &&
        r[k].allFinite() && r[k].norm() > 0.5;
    }
    if (!ok || !bent[f])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      r[k].normalize();
    }
    for (int k = 1; k < 3; ++k)
    {
      if (r[k].dot(r[0]) < 0.0)
      {
        r[k] = -r[k];
      }
    }
    if (std::abs(r[0].dot(r[1])) < options.agreement ||
      std::abs(r[0].dot(r[2])) < options.agreement || std::abs(r[1].dot(r[2])) < options.agreement)
    {
      continue;
    }
    Eigen::Vector3d d = r[0] + r[1] + r[2];
    d -= d.dot(normal) * normal;
    if (!(d.norm() > 1e-6 * 3.0))
    {
      continue;
    }
    Pencil& p = pencil[f];
    const Eigen::Vector3d x[3] = { mesh.vertices.row(mesh.faces(f, 0)).transpose(),
      mesh.vertices.row(mesh.faces(f, 1)).transpose(),
      mesh.vertices.row(mesh.faces(f, 2)).transpose() };
    p.origin = (x[0] + x[1] + x[2]) / 3.0;
    p.first = (x[1] - x[0]).normalized();
    p.second = normal.cross(p.first);
    p.scale = std::max({ (x[1] - x[0]).norm(), (x[2] - x[1]).norm(), (x[0] - x[2]).norm() });
    Eigen::Matrix3d lines = Eigen::Matrix3d::Zero();
    bool inPlane = true;
    for (int k = 0; k < 3 && inPlane; ++k)
    {
      const Eigen::Vector2d along(r[k].dot(p.first), r[k].dot(p.second));
      inPlane = along.norm() > 0.5; // within 60° of the plane
      const Eigen::Vector2d m = Eigen::Vector2d(-along.y(), along.x()).normalized();
      const Eigen::Vector2d q(
        (x[k] - p.origin).dot(p.first) / p.scale, (x[k] - p.origin).dot(p.second) / p.scale);
      const Eigen::Vector3d line(m.x(), m.y(), -m.dot(q));
      lines += line * line.transpose();
    }
    if (!inPlane)
    {
      continue;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(lines);
    p.focus = eigen.eigenvectors().col(0);
    direction[f] = d.normalized();
    usable[f] = 1;
    ++result.usableTriangles;
  }

  // The ruling at @p point of @p face: the line of its pencil through the point, unit, on the
  // side of @p reference (the triangle's mean corner ruling where the point is the pencil's focus).
  const auto rulingAt =
    [&](Index face, const Eigen::Vector3d& point, const Eigen::Vector3d& reference)
  {
    const Pencil& p = pencil[face];
    const Eigen::Vector3d offset = (point - p.origin) / p.scale;
    const double u = offset.dot(p.first), v = offset.dot(p.second);
    const Eigen::Vector3d& F = p.focus;
    Eigen::Vector3d d = (F.x() - u * F.z()) * p.first + (F.y() - v * F.z()) * p.second;
    d = d.norm() > 1e-9 ? Eigen::Vector3d(d.normalized()) : direction[face];
    return d.dot(reference) < 0.0 ? Eigen::Vector3d(-d) : d;
  };
  // Where the ray point + s heading leaves @p face (in its plane), not by @p entered: the
  // distance s and the halfedge; halfedge −1 when it leaves by none.
  const auto exitAlong =
    [&](Index face, const Eigen::Vector3d& point, const Eigen::Vector3d& heading, Index entered)
  {
    const Index h0 = connectivity.faceHalfedge(face);
    std::pair<double, Index> exit = { std::numeric_limits<double>::infinity(), -1 };
    Index h = h0;
    do
    {
      if (h != entered)
      {
        const Eigen::Vector3d p = mesh.vertices.row(connectivity.tail(h));
        const Eigen::Vector3d q = mesh.vertices.row(connectivity.head(h));
        // point + s heading = p + t (q − p) in the plane: with the in-plane normal m of the
        // edge, s = m·(p − point) / m·heading.
        const Eigen::Vector3d m = faceNormal[face].cross(q - p);
        const double denominator = m.dot(heading);
        if (denominator < -1e-300 || denominator > 1e-300)
        {
          const double distance = m.dot(p - point) / denominator;
          if (distance > 1e-12 * diagonal && distance < exit.first)
          {
            exit = { distance, h };
          }
        }
      }
      h = connectivity.next(h);
    } while (h != h0);
    return exit;
  };

  SampleGrid samples(spacing);
  // Walks from @p point in triangle @p face along @p heading; returns the points after it and
  // the triangle of each segment up to it. In each triangle the segment is the line of its pencil
  // through the point where it enters.
  struct Walk
  {
    std::vector<Eigen::Vector3d> points;
    std::vector<Index> faces;
  };
  const auto walk = [&](Eigen::Vector3d point, Index face, Eigen::Vector3d heading, Index line)
  {
    Walk walked;
    std::vector<Eigen::Vector3d>& points = walked.points;
    double length = 0.0;
    Index entered = -1; // the halfedge we came in by (in this face)
    for (Index steps = 0; steps <= 4 * nF && length <= 2.0 * diagonal; ++steps)
    {
      const Eigen::Vector3d along = rulingAt(face, point, heading);
      const auto exit = exitAlong(face, point, along, entered);
      if (exit.second < 0 || !std::isfinite(exit.first))
      {
        break;
      }
      if (steps > 0 && along.dot(heading) < options.agreement)
      {
        break; // the ruling turns: not one straight line
      }
      const Eigen::Vector3d exitPoint = point + exit.first * along;
      if (samples.near(exitPoint, 0.5 * spacing, line))
      {
        break; // too close to another line: end here
      }
      points.push_back(exitPoint);
      walked.faces.push_back(face);
      length += exit.first;
      point = exitPoint;
      heading = along;
      const Index across = connectivity.twin(exit.second);
      const Index next = connectivity.face(across);
      if (next < 0 || !usable[next])
      {
        break; // the boundary (a seam of a cut mesh), or a seam or disagreeing rulings
      }
      face = next;
      entered = across;
    }
    return walked;
  };

  for (Index f = 0; f < nF; ++f)
  {
    if (!usable[f])
    {
      continue;
    }
    const Eigen::Vector3d centre =
      (mesh.vertices.row(mesh.faces(f, 0)) + mesh.vertices.row(mesh.faces(f, 1)) +
        mesh.vertices.row(mesh.faces(f, 2)))
        .transpose() /
      3.0;
    const Index line = static_cast<Index>(result.lines.size());
    if (samples.near(centre, spacing, line))
    {
      continue;
    }
    ++result.seeds;
    const Eigen::Vector3d seedDirection = rulingAt(f, centre, direction[f]);
    const Walk forward = walk(centre, f, seedDirection, line);
    const Walk backward = walk(centre, f, -seedDirection, line);
    RulingLine traced;
    traced.points.assign(backward.points.rbegin(), backward.points.rend());
    traced.points.push_back(centre);
    traced.points.insert(traced.points.end(), forward.points.begin(), forward.points.end());
    traced.faces.assign(backward.faces.rbegin(), backward.faces.rend());
    traced.faces.insert(traced.faces.end(), forward.faces.begin(), forward.faces.end());
    for (size_t k = 1; k < traced.points.size(); ++k)
    {
      traced.length += (traced.points[k] - traced.points[k - 1]).norm();
    }
    if (traced.points.size() < 2 || traced.length < spacing)
    {
      continue;
    }
    const Eigen::Vector3d from = traced.points.front();
    const Eigen::Vector3d chord = traced.points.back() - from;
    const double chordLength = chord.norm();
    for (const Eigen::Vector3d& p : traced.points)
    {
      const Eigen::Vector3d offset = p - from;
      const double deviation = chordLength > 0.0
        ? (offset - offset.dot(chord / chordLength) * (chord / chordLength)).norm()
        : offset.norm();
      traced.chordDeviation = std::max(traced.chordDeviation, deviation);
    }
    traced.piece = patchId ? (*patchId)[f] : -1;
    // Samples every half spacing along the line, for the separation of later lines.
    for (size_t k = 0; k < traced.points.size(); ++k)
    {
      samples.add(traced.points[k], line);
      if (k + 1 < traced.points.size())
      {
        const Eigen::Vector3d step = traced.points[k + 1] - traced.points[k];
        const int pieces = static_cast<int>(std::ceil(step.norm() / (0.5 * spacing)));
        for (int s = 1; s < pieces; ++s)
        {
          samples.add(traced.points[k] + (static_cast<double>(s) / pieces) * step, line);
        }
      }
    }
    result.lines.push_back(std::move(traced));
  }
  return result;
}

} // namespace developability

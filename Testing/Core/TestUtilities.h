#pragma once
// Helpers shared by the Core tests: central finite differences and relative errors.

#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/TriangleMesh.h"

#include <Eigen/Core>

#include <algorithm>
#include <functional>
#include <utility>

namespace developability::testing
{

/// A mesh with its connectivity and vertex stars, as energies need them.
struct PreparedMesh
{
  TriangleMesh mesh;
  HalfedgeMesh connectivity;
  VertexStars stars;
  explicit PreparedMesh(TriangleMesh m)
    : mesh(std::move(m))
    , connectivity(mesh.faces, mesh.numberOfVertices())
    , stars(buildVertexStars(connectivity))
  {
  }
};

/// Central finite-difference gradient of a function of the #V×3 positions.
inline Eigen::MatrixX3d finiteDifferenceGradient(
  const std::function<double(const Eigen::MatrixX3d&)>& function, const Eigen::MatrixX3d& x,
  double h = 1e-6)
{
  Eigen::MatrixX3d gradient(x.rows(), 3);
  Eigen::MatrixX3d probe = x;
  for (Eigen::Index v = 0; v < x.rows(); ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double original = probe(v, c);
      probe(v, c) = original + h;
      const double plus = function(probe);
      probe(v, c) = original - h;
      const double minus = function(probe);
      probe(v, c) = original;
      gradient(v, c) = (plus - minus) / (2.0 * h);
    }
  }
  return gradient;
}

/// |a − b| / max(|b|, tiny) in the Frobenius norm.
template <class A, class B>
double relativeError(const A& a, const B& b)
{
  const double scale = std::max(b.norm(), 1e-300);
  return (a - b).norm() / scale;
}

} // namespace developability::testing

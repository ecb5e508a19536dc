#include "developability/EnergyAssembly.h"

#include <Eigen/Geometry>

#include "developability/Errors.h"

#include <algorithm>
#include <string>

namespace developability
{

void VertexTermGradient::reset(Index numberOfFaces)
{
  blocks_.assign(static_cast<size_t>(27) * numberOfFaces, 0.0);
}

void VertexTermGradient::setFaceContribution(Index f, int ownerCorner, const FaceSensitivity& s,
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, const FaceGeometry& geometry)
{
  double* block = &blocks_[static_cast<size_t>(27) * f + 9 * ownerCorner];
  const double area = geometry.areas[f];
  if (!(area > 0.0))
  {
    std::fill(block, block + 9, 0.0);
    return;
  }
  const Eigen::Vector3d N = geometry.normals.row(f).transpose();
  const Eigen::Vector3d p[3] = { vertices.row(faces(f, 0)).transpose(),
    vertices.row(faces(f, 1)).transpose(), vertices.row(faces(f, 2)).transpose() };
  Eigen::Vector3d gradTheta[3] = { Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
    Eigen::Vector3d::Zero() };
  if (s.cornerAngle != 0.0)
  {
    const int c = ownerCorner;
    tipAngleGradients(p[c], p[(c + 1) % 3], p[(c + 2) % 3], N, gradTheta[c], gradTheta[(c + 1) % 3],
      gradTheta[(c + 2) % 3]);
  }
  for (int t = 0; t < 3; ++t)
  {
    const Eigen::Vector3d e = p[(t + 2) % 3] - p[(t + 1) % 3]; // edge opposite corner t
    const Eigen::Vector3d g = (e.cross(N).dot(s.normal) / (2.0 * area)) * N +
      0.5 * s.areaVector.cross(e) + s.cornerAngle * gradTheta[t];
    block[3 * t + 0] = g[0];
    block[3 * t + 1] = g[1];
    block[3 * t + 2] = g[2];
  }
}

void VertexTermGradient::clearFaceContribution(Index f, int ownerCorner)
{
  double* block = &blocks_[static_cast<size_t>(27) * f + 9 * ownerCorner];
  std::fill(block, block + 9, 0.0);
}

void VertexTermGradient::gather(const VertexStars& stars, Eigen::MatrixX3d& gradient) const
{
  const Index nV = stars.numberOfVertices();
  if (gradient.rows() != nV)
  {
    gradient.resize(nV, 3);
  }
#pragma omp parallel for schedule(static)
  for (Index v = 0; v < nV; ++v)
  {
    double g0 = 0.0, g1 = 0.0, g2 = 0.0;
    for (Index s = stars.offsets[v]; s < stars.offsets[v + 1]; ++s)
    {
      const double* block = &blocks_[static_cast<size_t>(27) * stars.faces[s]];
      const int t = stars.corner[s];
      for (int c = 0; c < 3; ++c)
      {
        g0 += block[9 * c + 3 * t + 0];
        g1 += block[9 * c + 3 * t + 1];
        g2 += block[9 * c + 3 * t + 2];
      }
    }
    gradient(v, 0) = g0;
    gradient(v, 1) = g1;
    gradient(v, 2) = g2;
  }
}

VertexStarEnergy::VertexStarEnergy(
  const char* energyName, const Eigen::MatrixX3i& faces, const VertexStars& stars)
  : energyName_(energyName)
  , faces_(faces)
  , stars_(stars)
{
  const Index nV = stars.numberOfVertices();
  hasTerm_.resize(static_cast<size_t>(nV));
  for (Index v = 0; v < nV; ++v)
  {
    hasTerm_[v] = hasEnergyTerm(stars, v) ? 1 : 0;
  }
  terms_ = Eigen::VectorXd::Zero(nV);
  gradientBlocks_.reset(static_cast<Index>(faces.rows()));
}

void VertexStarEnergy::beginEvaluation(const Eigen::MatrixX3d& vertices)
{
  const Index nV = stars_.numberOfVertices();
  if (vertices.rows() != nV)
  {
    throw InvalidInputError(std::string(energyName_) + ": expected " + std::to_string(nV) +
      " vertices, got " + std::to_string(vertices.rows()));
  }
  updateFaceGeometry(vertices, faces_, geometry_); // N_f, A_f, θ (zero normal for zero area)
}

double VertexStarEnergy::finishEvaluation(
  Eigen::MatrixX3d* gradient, Eigen::VectorXd* vertexTerms) const
{
  double total = 0.0;
  for (Index v = 0; v < terms_.size(); ++v)
  {
    total += terms_[v];
  }
  if (vertexTerms)
  {
    *vertexTerms = terms_;
  }
  if (gradient)
  {
    gradientBlocks_.gather(stars_, *gradient);
  }
  return total;
}

} // namespace developability

#include "developability/energy/EnergyAssembly.h"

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

namespace
{

/// ∂E_owner/∂f_t of one owner corner @p c of a face with unit normal @p N, area @p area > 0 and
/// corners @p p, into the 9 doubles of @p block (see VertexTermGradient::setFaceContribution()).
inline void writeContribution(double* block, int c, const FaceSensitivity& s,
  const Eigen::Vector3d& N, double area, const Eigen::Vector3d p[3])
{
  const int c1 = c == 2 ? 0 : c + 1;
  const int c2 = c == 0 ? 2 : c - 1;
  const Eigen::Vector3d u = p[c1] - p[c]; // f_{c+1} − f_c
  const Eigen::Vector3d w = p[c2] - p[c]; // f_{c+2} − f_c
  // Edges opposite the corners: e_c = f_{c+2} − f_{c+1} = w − u, e_{c+1} = f_c − f_{c+2} = −w,
  // e_{c+2} = f_{c+1} − f_c = u.
  Eigen::Vector3d g[3];
  // Normal term (eq. 8): N ((e_t × N)·s) / (2A) = N (e_t·(N × s)) / (2A).
  const Eigen::Vector3d normalSide = N.cross(s.normal) / (2.0 * area);
  const double normalU = u.dot(normalSide);
  const double normalW = w.dot(normalSide);
  g[c] = (normalW - normalU) * N;
  g[c1] = -normalW * N;
  g[c2] = normalU * N;
  if (s.areaVector[0] != 0.0 || s.areaVector[1] != 0.0 || s.areaVector[2] != 0.0)
  {
    // Area-vector term (eq. 7): ½ s × e_t.
    const Eigen::Vector3d su = 0.5 * s.areaVector.cross(u);
    const Eigen::Vector3d sw = 0.5 * s.areaVector.cross(w);
    g[c] += sw - su;
    g[c1] -= sw;
    g[c2] += su;
  }
  if (s.cornerAngle != 0.0)
  {
    // Tip angle term (eq. 9): ∇_{c+1} θ_c = −N × u / |u|², ∇_{c+2} θ_c = N × w / |w|²,
    // ∇_c θ_c = −(both).
    const Eigen::Vector3d gradientJ = (-s.cornerAngle / u.squaredNorm()) * N.cross(u);
    const Eigen::Vector3d gradientK = (s.cornerAngle / w.squaredNorm()) * N.cross(w);
    g[c] -= gradientJ + gradientK;
    g[c1] += gradientJ;
    g[c2] += gradientK;
  }
  for (int t = 0; t < 3; ++t)
  {
    block[3 * t + 0] = g[t][0];
    block[3 * t + 1] = g[t][1];
    block[3 * t + 2] = g[t][2];
  }
}

} // namespace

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
  writeContribution(block, ownerCorner, s, N, area, p);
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

FaceColoring colorFacesBySharedVertices(
  const Eigen::MatrixX3i& faces, const VertexStars& stars, Index chunkSize)
{
  FaceColoring coloring;
  coloring.chunkSize = std::max<Index>(chunkSize, 1);
  coloring.numberOfFaces = static_cast<Index>(faces.rows());
  const Index nF = coloring.numberOfFaces;
  const Index nChunks = (nF + coloring.chunkSize - 1) / coloring.chunkSize;
  std::vector<Index> group(static_cast<size_t>(nChunks), -1);
  std::vector<Index> groupSizes;
  std::vector<char> taken;
  for (Index chunk = 0; chunk < nChunks; ++chunk)
  {
    taken.assign(groupSizes.size() + 1, 0);
    const Index end = std::min(nF, (chunk + 1) * coloring.chunkSize);
    for (Index f = chunk * coloring.chunkSize; f < end; ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const Index v = faces(f, c);
        for (Index s = stars.offsets[v]; s < stars.offsets[v + 1]; ++s)
        {
          const Index other = stars.faces[s] / coloring.chunkSize;
          const Index g = group[static_cast<size_t>(other)];
          if (other != chunk && g >= 0)
          {
            taken[static_cast<size_t>(g)] = 1;
          }
        }
      }
    }
    Index g = 0;
    while (taken[static_cast<size_t>(g)])
    {
      ++g;
    }
    if (g == static_cast<Index>(groupSizes.size()))
    {
      groupSizes.push_back(0);
    }
    group[static_cast<size_t>(chunk)] = g;
    ++groupSizes[static_cast<size_t>(g)];
  }
  coloring.groupOffsets.assign(groupSizes.size() + 1, 0);
  for (size_t g = 0; g < groupSizes.size(); ++g)
  {
    coloring.groupOffsets[g + 1] = coloring.groupOffsets[g] + groupSizes[g];
  }
  coloring.chunks.resize(static_cast<size_t>(nChunks));
  std::vector<Index> next(coloring.groupOffsets.begin(), coloring.groupOffsets.end() - 1);
  for (Index chunk = 0; chunk < nChunks; ++chunk)
  {
    coloring.chunks[static_cast<size_t>(next[static_cast<size_t>(group[static_cast<size_t>(chunk)])]++)] =
      chunk;
  }
  return coloring;
}

VertexStarEnergy::VertexStarEnergy(const char* energyName, const Eigen::MatrixX3i& faces,
  const VertexStars& stars, bool gradientBlocks, TipAngles tipAngles)
  : energyName_(energyName)
  , faces_(faces)
  , stars_(stars)
  , tipAngles_(tipAngles)
{
  const Index nV = stars.numberOfVertices();
  hasTerm_.resize(static_cast<size_t>(nV));
  for (Index v = 0; v < nV; ++v)
  {
    hasTerm_[v] = hasEnergyTerm(stars, v) ? 1 : 0;
  }
  terms_ = Eigen::VectorXd::Zero(nV);
  if (gradientBlocks)
  {
    gradientBlocks_.reset(static_cast<Index>(faces.rows()));
  }
}

void VertexStarEnergy::beginEvaluation(const Eigen::MatrixX3d& vertices)
{
  const Index nV = stars_.numberOfVertices();
  if (vertices.rows() != nV)
  {
    throw InvalidInputError(std::string(energyName_) + ": expected " + std::to_string(nV) +
      " vertices, got " + std::to_string(vertices.rows()));
  }
  if (tipAngles_ == TipAngles::Needed)
  {
    updateFaceGeometry(vertices, faces_, geometry_); // N_f, A_f, θ (zero normal for zero area)
  }
  else
  {
    updateFaceNormalsAndAreas(vertices, faces_, geometry_);
  }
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
  if (gradient && gradientBlocks_.allocated())
  {
    gradientBlocks_.gather(stars_, *gradient);
  }
  return total;
}

} // namespace developability

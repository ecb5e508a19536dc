#include "cut/Punctures.h"
#include "mesh/DisjointSets.h"

#include <cmath>
#include <utility>

namespace developability
{
namespace cut
{

MeshComponents findComponents(const HalfedgeMesh& connectivity)
{
  const Index nV = connectivity.numberOfVertices();
  const Index nF = connectivity.numberOfFaces();
  const Index nE = connectivity.numberOfEdges();
  DisjointSets faceSets(nF);
  for (Index e = 0; e < nE; ++e)
  {
    if (!connectivity.isBoundaryEdge(e))
    {
      faceSets.unite(connectivity.face(2 * e), connectivity.face(2 * e + 1));
    }
  }
  std::vector<Index> vertexComponent(static_cast<size_t>(nV), -1);
  std::vector<char> isBoundary(static_cast<size_t>(nV), 0);
  std::vector<char> componentHasBoundary(static_cast<size_t>(nF), 0); // indexed by face root
  for (Index v = 0; v < nV; ++v)
  {
    const Index h = connectivity.vertexHalfedge(v);
    if (h < 0)
    {
      continue;
    }
    vertexComponent[v] = faceSets.find(connectivity.face(h));
    isBoundary[v] = connectivity.isBoundaryVertex(v) ? 1 : 0;
    if (isBoundary[v])
    {
      componentHasBoundary[vertexComponent[v]] = 1;
    }
  }
  return { std::move(vertexComponent), std::move(isBoundary), std::move(componentHasBoundary) };
}

CutSources selectSources(const HalfedgeMesh& connectivity, const MeshComponents& components,
  const Eigen::VectorXd& vertexEnergy, const Eigen::VectorXd& angleDefect,
  const SeamCutOptions& options)
{
  const Index nV = connectivity.numberOfVertices();
  const Index nF = connectivity.numberOfFaces();
  const std::vector<Index>& vertexComponent = components.vertexComponent;
  const std::vector<char>& isBoundary = components.isBoundary;
  CutSources sources;
  std::vector<char>& isSource = sources.isSource;
  isSource.assign(static_cast<size_t>(nV), 0);
  std::vector<char> componentHasSource(static_cast<size_t>(nF), 0);
  for (Index v = 0; v < nV; ++v)
  {
    if (vertexComponent[v] < 0)
    {
      continue;
    }
    if ((!isBoundary[v] && vertexEnergy[v] > options.energyThreshold) ||
      isCurvedVertex(components, angleDefect, options.angleDefectThreshold, v))
    {
      sources.punctures.push_back(v);
      isSource[v] = 1;
    }
    if (isBoundary[v])
    {
      isSource[v] = 1;
    }
    if (isSource[v])
    {
      componentHasSource[vertexComponent[v]] = 1;
    }
  }
  // A closed component without puncture: its vertex of largest energy is the root.
  std::vector<Index> componentRoot(static_cast<size_t>(nF), -1);
  for (Index v = 0; v < nV; ++v)
  {
    const Index c = vertexComponent[v];
    if (c >= 0 && !componentHasSource[c] &&
      (componentRoot[c] < 0 || vertexEnergy[v] > vertexEnergy[componentRoot[c]]))
    {
      componentRoot[c] = v;
    }
  }
  for (Index c = 0; c < nF; ++c)
  {
    if (componentRoot[c] >= 0)
    {
      isSource[componentRoot[c]] = 1;
    }
  }
  return sources;
}

} // namespace cut
} // namespace developability

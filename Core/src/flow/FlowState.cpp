#include "flow/FlowState.h"

#include "developability/flow/Subdivision.h"

#include <algorithm>
#include <array>
#include <utility>

namespace developability
{

void subdivideState(FlowState& state)
{
  const Index oldVertices = state.mesh.numberOfVertices();
  SubdivisionStep step = subdivideMidpointOnce(state.mesh);
  const Index newVertices = step.mesh.numberOfVertices();
  Eigen::MatrixX3d anchor(newVertices, 3);
  anchor.topRows(oldVertices) = state.anchor;
  state.fixed.resize(static_cast<size_t>(newVertices));
  state.vertexOrigin.resize(static_cast<size_t>(newVertices));
  for (Index k = 0; k < newVertices - oldVertices; ++k)
  {
    const auto& parents = step.edgeVertexParents[k];
    anchor.row(oldVertices + k) =
      0.5 * (state.anchor.row(parents[0]) + state.anchor.row(parents[1]));
    state.fixed[oldVertices + k] = (state.fixed[parents[0]] && state.fixed[parents[1]]) ? 1 : 0;
    state.vertexOrigin[oldVertices + k] = state.vertexOrigin[parents[0]];
  }
  std::vector<Index> faceOrigin(step.faceParent.size());
  for (size_t f = 0; f < faceOrigin.size(); ++f)
  {
    faceOrigin[f] = state.faceOrigin[step.faceParent[f]];
  }
  state.faceOrigin.swap(faceOrigin);
  state.anchor = anchor;
  state.mesh = std::move(step.mesh);
  state.connectivityChanged = true;
}

RemeshingResult remeshState(
  FlowState& state, double minimumAngle, const std::function<bool()>& shouldAbort)
{
  RemeshingOptions remeshing;
  remeshing.minimumAngle = minimumAngle;
  remeshing.fixedVertices = state.fixed;
  remeshing.shouldAbort = shouldAbort;
  RemeshingResult result = remeshSmallAngles(state.mesh, remeshing);
  if (!result.changed())
  {
    return result;
  }
  // Vertices follow their source; faces keep the origin of the old face with the same vertices,
  // else of an old face at the source of their first vertex.
  const Index nV = result.mesh.numberOfVertices();
  std::vector<char> fixed(static_cast<size_t>(nV));
  std::vector<Index> vertexOrigin(static_cast<size_t>(nV));
  Eigen::MatrixX3d anchor(nV, 3);
  for (Index v = 0; v < nV; ++v)
  {
    const Index source = result.vertexSource[v];
    fixed[v] = state.fixed[source];
    vertexOrigin[v] = state.vertexOrigin[source];
    anchor.row(v) = state.anchor.row(source);
  }
  // The old faces by sorted vertex triple, in a sorted array (one allocation, where a std::map
  // made one per face); stable, so a repeated triple keeps its first face.
  using FaceKey = std::pair<std::array<Index, 3>, Index>;
  std::vector<FaceKey> oldFaceOrigin(static_cast<size_t>(state.mesh.numberOfFaces()));
  std::vector<Index> originAtVertex(static_cast<size_t>(state.mesh.numberOfVertices()), 0);
  for (Index f = 0; f < state.mesh.numberOfFaces(); ++f)
  {
    std::array<Index, 3> key = { state.mesh.faces(f, 0), state.mesh.faces(f, 1),
      state.mesh.faces(f, 2) };
    for (Index corner : key)
    {
      originAtVertex[corner] = state.faceOrigin[f];
    }
    std::sort(key.begin(), key.end());
    oldFaceOrigin[f] = { key, state.faceOrigin[f] };
  }
  const auto byKey = [](const FaceKey& a, const FaceKey& b) { return a.first < b.first; };
  std::stable_sort(oldFaceOrigin.begin(), oldFaceOrigin.end(), byKey);
  std::vector<Index> faceOrigin(static_cast<size_t>(result.mesh.numberOfFaces()));
  for (Index f = 0; f < result.mesh.numberOfFaces(); ++f)
  {
    std::array<Index, 3> key;
    for (int c = 0; c < 3; ++c)
    {
      key[c] = result.vertexSource[result.mesh.faces(f, c)];
    }
    const Index first = key[0];
    std::sort(key.begin(), key.end());
    const auto it =
      std::lower_bound(oldFaceOrigin.begin(), oldFaceOrigin.end(), FaceKey{ key, 0 }, byKey);
    faceOrigin[f] =
      it != oldFaceOrigin.end() && it->first == key ? it->second : originAtVertex[first];
  }
  // Inherited anchors follow their owner; a removed vertex's own anchor joins them.
  const Index oldVertices = state.mesh.numberOfVertices();
  std::vector<Index> inheritedOwner;
  std::vector<Eigen::RowVector3d> inherited;
  for (Index k = 0; k < static_cast<Index>(state.inheritedOwner.size()); ++k)
  {
    inheritedOwner.push_back(result.vertexDestination[state.inheritedOwner[k]]);
    inherited.push_back(state.inheritedAnchor.row(k));
  }
  for (Index v = 0; v < oldVertices; ++v)
  {
    const Index destination = result.vertexDestination[v];
    if (destination >= 0 && result.vertexSource[destination] != v)
    {
      inheritedOwner.push_back(destination);
      inherited.push_back(state.anchor.row(v));
    }
  }
  state.inheritedAnchor.resize(static_cast<Index>(inherited.size()), 3);
  for (size_t k = 0; k < inherited.size(); ++k)
  {
    state.inheritedAnchor.row(static_cast<Index>(k)) = inherited[k];
  }
  state.inheritedOwner.swap(inheritedOwner);
  state.mesh = result.mesh;
  state.fixed.swap(fixed);
  state.vertexOrigin.swap(vertexOrigin);
  state.faceOrigin.swap(faceOrigin);
  state.anchor = anchor;
  state.connectivityChanged = true;
  return result;
}

} // namespace developability

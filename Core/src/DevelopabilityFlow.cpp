#include "developability/DevelopabilityFlow.h"

#include "developability/CovarianceEnergy.h"
#include "developability/Errors.h"
#include "developability/HalfedgeMesh.h"
#include "developability/MeshGeometry.h"
#include "developability/Remeshing.h"
#include "developability/Subdivision.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <string>

namespace developability
{
namespace
{

using RowMajorPositions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// Centre and scale of the map x ↦ (x − centre) / scale to a unit bounding-box diagonal.
struct Normalization
{
  Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
  double scale = 1.0;
};

Normalization unitDiagonalNormalization(const Eigen::MatrixX3d& vertices)
{
  Normalization n;
  if (vertices.rows() == 0)
  {
    return n;
  }
  const Eigen::RowVector3d lo = vertices.colwise().minCoeff();
  const Eigen::RowVector3d hi = vertices.colwise().maxCoeff();
  n.centre = 0.5 * (lo + hi);
  const double diagonal = (hi - lo).norm();
  n.scale = diagonal > 0.0 ? diagonal : 1.0;
  return n;
}

Eigen::VectorXd flatten(const Eigen::MatrixX3d& positions)
{
  Eigen::VectorXd x(3 * positions.rows());
  Eigen::Map<RowMajorPositions>(x.data(), positions.rows(), 3) = positions;
  return x;
}

/// Each vertex's share a_i of the total area (⅓ of its faces' areas), Σ a_i = 1.
Eigen::VectorXd vertexAreaShares(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces)
{
  const FaceGeometry geometry = computeFaceGeometry(vertices, faces);
  Eigen::VectorXd shares = Eigen::VectorXd::Zero(vertices.rows());
  for (Index f = 0; f < static_cast<Index>(faces.rows()); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      shares[faces(f, c)] += geometry.areas[f] / 3.0;
    }
  }
  const double total = shares.sum();
  const double vertexCount = static_cast<double>(vertices.rows());
  return total > 0.0 ? Eigen::VectorXd(shares * (vertexCount / total)) : shares;
}

/// Number of corners whose tip angle is below @p minimumAngle (< π/2), without trigonometry:
/// θ < θ_min ⇔ u·v > cos θ_min |u| |v| for the corner's edges u, v (a zero-length edge counts as
/// small). Called after every accepted step, so it must stay cheap.
Index countSmallAngles(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, double minimumAngle)
{
  const double cosine = std::cos(minimumAngle);
  Index count = 0;
  for (Index f = 0; f < static_cast<Index>(faces.rows()); ++f)
  {
    const Eigen::Vector3d p[3] = { vertices.row(faces(f, 0)).transpose(),
      vertices.row(faces(f, 1)).transpose(), vertices.row(faces(f, 2)).transpose() };
    const Eigen::Vector3d e[3] = { p[1] - p[0], p[2] - p[1], p[0] - p[2] }; // e[c]: corner c → c+1
    const double length[3] = { e[0].norm(), e[1].norm(), e[2].norm() };
    for (int c = 0; c < 3; ++c)
    {
      // Corner c between e[c] and −e[c+2].
      const int previous = (c + 2) % 3;
      const double lengths = length[c] * length[previous];
      count += (lengths == 0.0 || -e[c].dot(e[previous]) > cosine * lengths) ? 1 : 0;
    }
  }
  return count;
}

/// The mesh being flowed (normalized coordinates) with everything carried along with it.
struct FlowState
{
  TriangleMesh mesh;
  std::vector<char> fixed; ///< per vertex
  Eigen::MatrixX3d anchor; ///< fidelity targets f⁰ per vertex
  std::vector<Index> vertexOrigin;
  std::vector<Index> faceOrigin;
  bool connectivityChanged = false;
};

/// Connectivity, stars and energy of one topology (the energy keeps references to the first two).
struct TopologyState
{
  Eigen::MatrixX3i faces;
  HalfedgeMesh connectivity;
  VertexStars stars;
  std::unique_ptr<DevelopabilityEnergy> energy;
  Eigen::VectorXd areaShares;

  TopologyState(const FlowState& state, EnergyType type)
    : faces(state.mesh.faces)
    , connectivity(faces, state.mesh.numberOfVertices())
    , stars(buildVertexStars(connectivity))
    , energy(createEnergy(type, faces, stars))
    , areaShares(vertexAreaShares(state.anchor, faces))
  {
  }
};

/// One 4-1 subdivision of the state: midpoints get the midpoint of their parents' anchors, are
/// fixed when both parents are, and descend from their first parent; children from their parent.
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

/// Applies remeshSmallAngles() to the state. Returns the remeshing result's counts.
RemeshingResult remeshState(FlowState& state, double minimumAngle)
{
  RemeshingOptions remeshing;
  remeshing.minimumAngle = minimumAngle;
  remeshing.fixedVertices = state.fixed;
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
  std::map<std::array<Index, 3>, Index> oldFaceOrigin;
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
    oldFaceOrigin.emplace(key, state.faceOrigin[f]);
  }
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
    const auto it = oldFaceOrigin.find(key);
    faceOrigin[f] = it != oldFaceOrigin.end() ? it->second : originAtVertex[first];
  }
  state.mesh = result.mesh;
  state.fixed.swap(fixed);
  state.vertexOrigin.swap(vertexOrigin);
  state.faceOrigin.swap(faceOrigin);
  state.anchor = anchor;
  state.connectivityChanged = true;
  return result;
}

} // namespace

DevelopabilityFlowResult runDevelopabilityFlow(
  const TriangleMesh& input, const DevelopabilityFlowOptions& options, const Progress& progress)
{
  if (!isEnergyTypeImplemented(options.energyType))
  {
    throw InvalidInputError(
      "unknown energy type " + std::to_string(static_cast<int>(options.energyType)));
  }
  const int optimizerValue = static_cast<int>(options.optimizer);
  if (optimizerValue < 0 || optimizerValue > static_cast<int>(OptimizerType::FixedStep))
  {
    throw InvalidInputError("unknown optimizer " + std::to_string(optimizerValue));
  }
  if (options.subdivisionLevels < 0)
  {
    throw InvalidInputError("subdivisionLevels must be non-negative");
  }
  if (!options.fixedVertices.empty() &&
    static_cast<Index>(options.fixedVertices.size()) != input.numberOfVertices())
  {
    throw InvalidInputError("fixedVertices has " + std::to_string(options.fixedVertices.size()) +
      " entries for " + std::to_string(input.numberOfVertices()) + " vertices");
  }

  DevelopabilityFlowResult result;
  result.mesh = input;
  result.vertexOrigin.resize(static_cast<size_t>(input.numberOfVertices()));
  std::iota(result.vertexOrigin.begin(), result.vertexOrigin.end(), 0);
  result.faceOrigin.resize(static_cast<size_t>(input.numberOfFaces()));
  std::iota(result.faceOrigin.begin(), result.faceOrigin.end(), 0);
  if (input.empty())
  {
    result.vertexEnergy = Eigen::VectorXd::Zero(input.numberOfVertices());
    result.gaussianCurvature = Eigen::VectorXd::Zero(input.numberOfVertices());
    result.rulingDirection = Eigen::MatrixX3d::Zero(input.numberOfVertices(), 3);
    return result;
  }
  requireValidTriangleMesh(input);

  const bool evaluateOnly = options.maximumIterations <= 0;
  if (!evaluateOnly)
  {
    // Optimize on normalized coordinates (f − c)/s.
    const Normalization normalization = unitDiagonalNormalization(input.vertices);
    FlowState state;
    state.mesh.vertices = (input.vertices.rowwise() - normalization.centre) / normalization.scale;
    state.mesh.faces = input.faces;
    state.fixed = options.fixedVertices.empty()
      ? std::vector<char>(static_cast<size_t>(input.numberOfVertices()), 0)
      : options.fixedVertices;
    state.anchor = state.mesh.vertices;
    state.vertexOrigin = result.vertexOrigin;
    state.faceOrigin = result.faceOrigin;

    const int levels = options.subdivisionLevels;
    bool stop = false;
    bool historyStarted = false;
    for (int level = 0; level <= levels && !stop; ++level)
    {
      if (level > 0)
      {
        subdivideState(state);
        ++result.levels;
      }
      int remaining = options.maximumIterations;
      double levelGradientThreshold = -1.0;
      Index unfixableSmallAngles = 0;
      while (remaining > 0)
      {
        TopologyState topology(state, options.energyType);
        const Index nV = state.mesh.numberOfVertices();
        Eigen::MatrixX3d positions(nV, 3);
        Eigen::MatrixX3d gradientMatrix(nV, 3);
        const double weight = options.fidelityWeight;
        // Objective: E(f) + w Σ a_i |f_i − f_i⁰|², fixed rows of the gradient zeroed.
        const Objective objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd* gradient)
        {
          positions = Eigen::Map<const RowMajorPositions>(x.data(), nV, 3);
          double value =
            topology.energy->evaluate(positions, gradient ? &gradientMatrix : nullptr, nullptr);
          if (weight > 0.0)
          {
            const Eigen::MatrixX3d displacement = positions - state.anchor;
            value +=
              weight * (displacement.rowwise().squaredNorm().transpose() * topology.areaShares)(0);
            if (gradient)
            {
              gradientMatrix += 2.0 * weight *
                (displacement.array().colwise() * topology.areaShares.array()).matrix();
            }
          }
          if (gradient)
          {
            for (Index v = 0; v < nV; ++v)
            {
              if (state.fixed[v])
              {
                gradientMatrix.row(v).setZero();
              }
            }
            gradient->resize(3 * nV);
            Eigen::Map<RowMajorPositions>(gradient->data(), nV, 3) = gradientMatrix;
          }
          return value;
        };

        OptimizerOptions optimizer;
        optimizer.type = options.optimizer;
        optimizer.maximumIterations = remaining;
        optimizer.gradientTolerance = options.gradientTolerance;
        optimizer.gradientThreshold = levelGradientThreshold;
        optimizer.memory = options.lbfgsMemory;
        optimizer.stepSize = options.stepSize;
        // After each step: record the energy alone, and stop for remeshing when new small angles
        // appeared (more than the last remeshing could not fix).
        std::vector<double> energyAfterSteps;
        optimizer.afterIteration = [&](const Eigen::VectorXd& x, double value, int)
        {
          positions = Eigen::Map<const RowMajorPositions>(x.data(), nV, 3);
          energyAfterSteps.push_back(
            weight > 0.0 ? topology.energy->evaluate(positions, nullptr, nullptr) : value);
          return options.remesh &&
            countSmallAngles(positions, state.mesh.faces, options.remeshMinimumAngle) >
            unfixableSmallAngles;
        };
        const int done = options.maximumIterations - remaining;
        Progress levelProgress;
        levelProgress.shouldAbort = progress.shouldAbort;
        levelProgress.report = [&](double fraction)
        {
          const double withinLevel =
            (done + fraction * remaining) / static_cast<double>(options.maximumIterations);
          progress.reportFraction((level + withinLevel) / (levels + 1));
        };

        const OptimizerResult run =
          minimize(objective, flatten(state.mesh.vertices), optimizer, levelProgress);
        if (!historyStarted)
        {
          positions = state.mesh.vertices;
          result.energyHistory.push_back(weight > 0.0
              ? topology.energy->evaluate(positions, nullptr, nullptr)
              : run.valueHistory.front());
          historyStarted = true;
        }
        result.energyHistory.insert(
          result.energyHistory.end(), energyAfterSteps.begin(), energyAfterSteps.end());
        if (levelGradientThreshold < 0.0)
        {
          levelGradientThreshold = options.gradientTolerance * run.initialGradientNorm;
        }
        result.iterations += run.iterations;
        result.evaluations += run.evaluations;
        remaining -= run.iterations;
        state.mesh.vertices = Eigen::Map<const RowMajorPositions>(run.x.data(), nV, 3);
        result.stopReason = run.stopReason;
        if (run.stopReason == StopReason::Aborted)
        {
          result.aborted = true;
          stop = true;
          break;
        }
        if (run.stopReason != StopReason::Interrupted)
        {
          break; // this level is done
        }
        const RemeshingResult remeshed = remeshState(state, options.remeshMinimumAngle);
        result.flips += remeshed.flips;
        result.collapses += remeshed.collapses;
        unfixableSmallAngles = remeshed.remainingSmallAngles;
      }
      if (options.remesh && !result.aborted)
      {
        // Small angles made by the level's last steps: fix them before subdividing or returning.
        const RemeshingResult remeshed = remeshState(state, options.remeshMinimumAngle);
        result.flips += remeshed.flips;
        result.collapses += remeshed.collapses;
      }
    }
    result.converged = result.stopReason == StopReason::GradientTolerance ||
      result.stopReason == StopReason::Stagnation;
    result.mesh.vertices =
      (state.mesh.vertices * normalization.scale).rowwise() + normalization.centre;
    result.mesh.faces = state.mesh.faces;
    result.vertexOrigin = state.vertexOrigin;
    result.faceOrigin = state.faceOrigin;
    result.connectivityChanged = state.connectivityChanged;
  }

  // Outputs on the final mesh in the input's coordinates (the energies are scale invariant).
  const HalfedgeMesh connectivity(result.mesh.faces, result.mesh.numberOfVertices());
  const VertexStars stars = buildVertexStars(connectivity);
  const std::unique_ptr<DevelopabilityEnergy> energy =
    createEnergy(options.energyType, result.mesh.faces, stars);
  result.totalEnergy = energy->evaluate(result.mesh.vertices, nullptr, &result.vertexEnergy);
  ++result.evaluations;
  if (evaluateOnly || result.energyHistory.empty())
  {
    result.energyHistory = { result.totalEnergy };
  }
  else
  {
    // The same energy on the mapped-back mesh: make history and TotalEnergy agree to the digit.
    result.energyHistory.back() = result.totalEnergy;
  }
  result.gaussianCurvature =
    computeAngleDefects(computeFaceGeometry(result.mesh.vertices, result.mesh.faces), stars);
  result.rulingDirection =
    computeNormalCovariance(result.mesh.vertices, result.mesh.faces, stars).rulingDirection;
  progress.reportFraction(1.0);
  return result;
}

} // namespace developability

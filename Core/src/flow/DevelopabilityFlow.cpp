#include "developability/flow/DevelopabilityFlow.h"

#include "developability/energy/CovarianceEnergy.h"
#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/flow/Remeshing.h"
#include "developability/flow/Subdivision.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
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

/// The normalization of the bounding box of the vertices that @p referenced marks (those of the
/// faces: isolated vertices, however far away, must not shrink the surface to nothing). Without
/// overflow or underflow for any finite coordinates whose box diagonal is finite; throws
/// InvalidInputError when that diagonal exceeds the largest double.
Normalization unitDiagonalNormalization(
  const Eigen::MatrixX3d& vertices, const std::vector<char>& referenced)
{
  Normalization n;
  Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::RowVector3d hi = -lo;
  for (Index v = 0; v < vertices.rows(); ++v)
  {
    if (referenced[v])
    {
      lo = lo.cwiseMin(vertices.row(v));
      hi = hi.cwiseMax(vertices.row(v));
    }
  }
  if (!(lo.array() <= hi.array()).all())
  {
    return n;
  }
  n.centre = 0.5 * lo + 0.5 * hi; // = 0.5 (lo + hi) bit for bit, without overflow
  double diagonal = (hi - lo).norm();
  if (!(diagonal > 1e-150 && diagonal < 1e150))
  {
    diagonal = (hi - lo).stableNorm(); // no overflow or underflow of the squares
  }
  if (!std::isfinite(diagonal))
  {
    throw InvalidInputError("coordinates too large: the bounding-box diagonal of the mesh "
                            "exceeds the largest double; scale the mesh down");
  }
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
    const auto it = std::lower_bound(
      oldFaceOrigin.begin(), oldFaceOrigin.end(), FaceKey{ key, 0 }, byKey);
    faceOrigin[f] =
      it != oldFaceOrigin.end() && it->first == key ? it->second : originAtVertex[first];
  }
  state.mesh = result.mesh;
  state.fixed.swap(fixed);
  state.vertexOrigin.swap(vertexOrigin);
  state.faceOrigin.swap(faceOrigin);
  state.anchor = anchor;
  state.connectivityChanged = true;
  return result;
}

/// The per-vertex outputs of SPEC §4 of @p vertices, stored in @p snapshot: E_i with @p energy
/// (built on @p faces and @p stars), Ω_i and the rulings. All are scale invariant, so normalized
/// coordinates give the values of the input's. Returns Σ_i E_i.
void evaluateSnapshotArrays(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces,
  const VertexStars& stars, DevelopabilityEnergy& energy, DevelopabilityFlowSnapshot& snapshot)
{
  snapshot.totalEnergy = energy.evaluate(vertices, nullptr, &snapshot.vertexEnergy);
  snapshot.gaussianCurvature = computeAngleDefects(computeFaceGeometry(vertices, faces), stars);
  snapshot.rulingDirection = computeNormalCovariance(vertices, faces, stars).rulingDirection;
}

} // namespace

double displacementLimitPenalty(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3d& anchor,
  double limit, Eigen::MatrixX3d* gradient)
{
  if (!(limit > 0.0))
  {
    return 0.0;
  }
  double penalty = 0.0;
  for (Index v = 0; v < static_cast<Index>(positions.rows()); ++v)
  {
    const Eigen::RowVector3d displacement = positions.row(v) - anchor.row(v);
    const double distance = displacement.norm();
    if (distance > limit)
    {
      const double excess = distance - limit;
      penalty += displacementLimitStiffness * excess * excess;
      if (gradient)
      {
        gradient->row(v) += (2.0 * displacementLimitStiffness * excess / distance) * displacement;
      }
    }
  }
  return penalty;
}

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
  if (!std::isfinite(options.maximumDisplacement) || options.maximumDisplacement < 0.0)
  {
    throw InvalidInputError("maximumDisplacement must be finite and non-negative");
  }
  if (options.snapshotInterval < 0)
  {
    throw InvalidInputError("snapshotInterval must be non-negative");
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
    // Optimize on normalized coordinates (f − c)/s. Isolated vertices take no part (no face, no
    // energy term, no area): they wait at the centre and get their input positions back.
    std::vector<char> referenced(static_cast<size_t>(input.numberOfVertices()), 0);
    for (Index f = 0; f < input.numberOfFaces(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        referenced[input.faces(f, c)] = 1;
      }
    }
    const Normalization normalization = unitDiagonalNormalization(input.vertices, referenced);
    FlowState state;
    state.mesh.vertices = (input.vertices.rowwise() - normalization.centre) / normalization.scale;
    for (Index v = 0; v < input.numberOfVertices(); ++v)
    {
      if (!referenced[v])
      {
        state.mesh.vertices.row(v).setZero();
      }
    }
    // Back to the input's frame, isolated vertices to their input positions.
    auto mapBack = [&](const Eigen::MatrixX3d& normalized, const std::vector<Index>& origin)
    {
      Eigen::MatrixX3d mapped = (normalized * normalization.scale).rowwise() + normalization.centre;
      for (Index v = 0; v < mapped.rows(); ++v)
      {
        if (!referenced[origin[v]])
        {
          mapped.row(v) = input.vertices.row(origin[v]);
        }
      }
      return mapped;
    };
    state.mesh.faces = input.faces;
    state.fixed = options.fixedVertices.empty()
      ? std::vector<char>(static_cast<size_t>(input.numberOfVertices()), 0)
      : options.fixedVertices;
    state.anchor = state.mesh.vertices;
    state.vertexOrigin = result.vertexOrigin;
    state.faceOrigin = result.faceOrigin;

    // Snapshots (snapshotInterval): the input, then every N-th accepted iteration over all levels.
    const bool recording = options.snapshotInterval > 0 && static_cast<bool>(options.onSnapshot);
    if (recording)
    {
      TopologyState topology(state, options.energyType);
      DevelopabilityFlowSnapshot snapshot;
      snapshot.mesh = input;
      snapshot.vertexOrigin = state.vertexOrigin;
      snapshot.faceOrigin = state.faceOrigin;
      evaluateSnapshotArrays(
        state.mesh.vertices, state.mesh.faces, topology.stars, *topology.energy, snapshot);
      options.onSnapshot(snapshot);
    }

    const int levels = options.subdivisionLevels;
    const double triggerAngle = remeshTriggerFraction * options.remeshMinimumAngle;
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
      // Corners below triggerAngle that the last remeshing could not repair.
      Index unfixableSmallAngles = 0;
      // A restart after remeshing begins its first (steepest-descent) line search with the step
      // the previous run of the level took there, not with the default length: late in a level
      // that saves the 3–5 halvings that would bring the default down to it (measured).
      double restartStepLength = OptimizerOptions().initialStepLength;
      while (remaining > 0)
      {
        TopologyState topology(state, options.energyType);
        const Index nV = state.mesh.numberOfVertices();
        Eigen::MatrixX3d positions(nV, 3);
        Eigen::MatrixX3d gradientMatrix(nV, 3);
        const double weight = options.fidelityWeight;
        const bool penalized = weight > 0.0 || options.maximumDisplacement > 0.0;
        double lastEnergy = 0.0; // E alone at the last evaluated point, for the history
        // Objective: E(f) + displacement limit + w Σ a_i |f_i − f_i⁰|², fixed rows of the
        // gradient zeroed.
        const Objective objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd* gradient)
        {
          positions = Eigen::Map<const RowMajorPositions>(x.data(), nV, 3);
          double value =
            topology.energy->evaluate(positions, gradient ? &gradientMatrix : nullptr, nullptr);
          lastEnergy = value;
          value += displacementLimitPenalty(positions, state.anchor, options.maximumDisplacement,
            gradient ? &gradientMatrix : nullptr);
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
        optimizer.initialStepLength = restartStepLength;
        // After each step: record the energy alone, and stop for remeshing when corners fell
        // below triggerAngle (more than the last remeshing left).
        std::vector<double> energyAfterSteps;
        const int iterationsBefore = result.iterations;
        optimizer.afterIteration = [&](const Eigen::VectorXd& x, double value, int iteration)
        {
          positions = Eigen::Map<const RowMajorPositions>(x.data(), nV, 3);
          // The optimizer evaluated the objective at x last (OptimizerOptions::afterIteration).
          energyAfterSteps.push_back(penalized ? lastEnergy : value);
          const int globalIteration = iterationsBefore + iteration;
          if (recording && globalIteration % options.snapshotInterval == 0)
          {
            // The mesh after this step, before any remeshing, mapped back to the input's frame.
            DevelopabilityFlowSnapshot snapshot;
            snapshot.iteration = globalIteration;
            snapshot.level = level;
            snapshot.mesh.vertices = mapBack(positions, state.vertexOrigin);
            snapshot.mesh.faces = state.mesh.faces;
            snapshot.vertexOrigin = state.vertexOrigin;
            snapshot.faceOrigin = state.faceOrigin;
            evaluateSnapshotArrays(
              positions, state.mesh.faces, topology.stars, *topology.energy, snapshot);
            options.onSnapshot(snapshot);
          }
          return options.remesh &&
            countSmallAngles(positions, state.mesh.faces, triggerAngle) > unfixableSmallAngles;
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
          result.energyHistory.push_back(penalized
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
        if (run.steepestStepLength > 0.0)
        {
          restartStepLength = run.steepestStepLength;
        }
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
        unfixableSmallAngles =
          countSmallAngles(state.mesh.vertices, state.mesh.faces, triggerAngle);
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
    result.mesh.vertices = mapBack(state.mesh.vertices, state.vertexOrigin);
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
  if (options.snapshotInterval > 0 && options.onSnapshot)
  {
    DevelopabilityFlowSnapshot snapshot;
    snapshot.iteration = result.iterations;
    snapshot.level = result.levels;
    snapshot.final = true;
    snapshot.mesh = result.mesh;
    snapshot.vertexEnergy = result.vertexEnergy;
    snapshot.gaussianCurvature = result.gaussianCurvature;
    snapshot.rulingDirection = result.rulingDirection;
    snapshot.totalEnergy = result.totalEnergy;
    snapshot.vertexOrigin = result.vertexOrigin;
    snapshot.faceOrigin = result.faceOrigin;
    options.onSnapshot(snapshot);
  }
  progress.reportFraction(1.0);
  return result;
}

} // namespace developability

#include "developability/flow/DevelopabilityFlow.h"
#include "developability/flow/Subdivision.h"

#include "developability/Errors.h"
#include "developability/flow/Remeshing.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "flow/EvaluationThreads.h"
#include "flow/FlowObjective.h"
#include "flow/FlowState.h"

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <utility>

namespace developability
{
namespace
{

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

/// The positions as one flat vector, row by row (the optimizer's unknowns).
Eigen::VectorXd flatten(const Eigen::MatrixX3d& positions)
{
  Eigen::VectorXd x(3 * positions.rows());
  Eigen::Map<RowMajorPositions>(x.data(), positions.rows(), 3) = positions;
  return x;
}

/// Number of corners whose tip angle is below @p minimumAngle (< π/2), without trigonometry:
/// θ < θ_min ⇔ u·v > cos θ_min |u| |v| for the corner's edges u, v (a zero-length edge counts as
/// small). Called after every accepted step, so it must stay cheap: in parallel (an integer sum,
/// the same for any thread count).
Index countSmallAngles(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, double minimumAngle)
{
  const double cosine = std::cos(minimumAngle);
  Index count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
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

/// The per-vertex outputs of @p vertices, stored in @p snapshot: E_i with @p energy (built on
/// @p faces and @p stars), their sum Σ_i E_i, Ω_i and the rulings. All are scale invariant, so
/// normalized coordinates give the values of the input's.
void evaluateSnapshotArrays(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces,
  const VertexStars& stars, DevelopabilityEnergy& energy, DevelopabilityFlowSnapshot& snapshot)
{
  DevelopabilityEvaluation evaluation = evaluateDevelopability(vertices, faces, stars, energy);
  snapshot.totalEnergy = evaluation.totalEnergy;
  snapshot.vertexEnergy = std::move(evaluation.vertexEnergy);
  snapshot.gaussianCurvature = std::move(evaluation.gaussianCurvature);
  snapshot.rulingDirection = std::move(evaluation.rulingDirection);
}

/// Throws InvalidInputError for the options runDevelopabilityFlow() refuses.
void validateFlowOptions(const TriangleMesh& input, const DevelopabilityFlowOptions& options)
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
}

/// The vertices of the faces of @p input (1), the isolated ones (0).
std::vector<char> referencedVertices(const TriangleMesh& input)
{
  std::vector<char> referenced(static_cast<size_t>(input.numberOfVertices()), 0);
  for (Index f = 0; f < input.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      referenced[input.faces(f, c)] = 1;
    }
  }
  return referenced;
}

/// What a level carries from one optimizer run to the next (the restarts after remeshing).
struct LevelState
{
  int level = 0;     ///< subdivisions before it
  int remaining = 0; ///< accepted iterations left in the level's budget
  /// Absolute gradient threshold of the level: the tolerance relative to its first run's start.
  double gradientThreshold = -1.0;
  /// Corners below triggerAngle that the last remeshing could not repair.
  Index unfixableSmallAngles = 0;
  /// A restart after remeshing begins its first (steepest-descent) line search with the step
  /// the previous run of the level took there, not with the default length: late in a level
  /// that saves the 3–5 halvings that would bring the default down to it (measured).
  double restartStepLength = OptimizerOptions().initialStepLength;
  /// The energy after each accepted iteration of the level (over all its runs).
  std::vector<double> energies;
  /// A level after the first whose energy stalled (levelStallFraction): it ends.
  bool stalled = false;

  /// Whether this level's energy fell by less than levelStallFraction over its last
  /// levelStallWindow iterations (never for the first level).
  bool hasStalled() const
  {
    const size_t n = energies.size();
    if (level == 0 || n <= static_cast<size_t>(levelStallWindow))
    {
      return false;
    }
    const double earlier = energies[n - 1 - levelStallWindow];
    return earlier - energies[n - 1] < levelStallFraction * std::abs(earlier);
  }
};

/// The flow proper (options.maximumIterations > 0) on normalized coordinates: the levels with
/// their subdivisions, the optimizer runs of each level with remeshing restarts, the snapshots,
/// and the flowed mesh written back into the result in the input's frame.
class FlowRun
{
public:
  /// Normalizes @p input; @p result holds the identity origins and receives the flow's outputs.
  FlowRun(const TriangleMesh& input, const DevelopabilityFlowOptions& options,
    const Progress& progress, DevelopabilityFlowResult& result);

  /// Runs every level (or until an abort) and stores the flowed mesh in the result.
  void run();

private:
  /// Back to the input's frame, isolated vertices to their input positions.
  Eigen::MatrixX3d mapBack(
    const Eigen::MatrixX3d& normalized, const std::vector<Index>& origin) const;
  /// Snapshot 0: the input itself.
  void recordInputSnapshot();
  /// Optimizer runs on the current mesh until the level's budget is spent, it converges or an
  /// abort, remeshing between runs and after the last.
  void runLevel(int level);
  /// One optimizer run on the current topology. Returns true when it stopped for remeshing.
  bool optimizeOnce(LevelState& level);
  /// The optimizer's options for the next run of @p level.
  OptimizerOptions optimizerOptions(const LevelState& level) const;
  /// The progress of a run of @p level, mapped into the whole flow's [0, 1].
  Progress levelProgress(const LevelState& level) const;
  /// After an accepted step to @p positions: a snapshot when due; returns true to stop for
  /// remeshing when corners fell below triggerAngle (more than the last remeshing left).
  bool afterStep(const Eigen::MatrixX3d& positions, int globalIteration, const LevelState& level,
    const TopologyState& topology);
  /// Adds the run's counts to the result and takes its end point. Returns true when it stopped
  /// for remeshing.
  bool finishRun(const OptimizerResult& run, LevelState& level);
  /// Remeshes the current mesh and counts the flips and collapses.
  /// False when aborted (result.aborted is then set, the state unchanged).
  bool remesh();
  /// The flowed mesh, its origins and the run's flags into the result.
  void assembleResult();

  const TriangleMesh& input;
  const DevelopabilityFlowOptions& options;
  const Progress& progress;
  DevelopabilityFlowResult& result;
  /// Isolated vertices take no part (no face, no energy term, no area).
  const std::vector<char> referenced;
  const Normalization normalization;
  FlowState state;
  /// Snapshots (snapshotInterval): the input, then every N-th accepted iteration over all levels.
  const bool recording;
  const double triggerAngle;
  bool historyStarted = false;
  /// One thread or all for the evaluations, as measured on the machine as it is (restores the
  /// caller's count at the end).
  EvaluationThreads evaluationThreads;
};

FlowRun::FlowRun(const TriangleMesh& input, const DevelopabilityFlowOptions& options,
  const Progress& progress, DevelopabilityFlowResult& result)
  : input(input)
  , options(options)
  , progress(progress)
  , result(result)
  , referenced(referencedVertices(input))
  , normalization(unitDiagonalNormalization(input.vertices, referenced))
  , recording(options.snapshotInterval > 0 && static_cast<bool>(options.onSnapshot))
  , triggerAngle(remeshTriggerFraction * options.remeshMinimumAngle)
{
  // Optimize on normalized coordinates (f − c)/s. Isolated vertices wait at the centre and get
  // their input positions back.
  state.mesh.vertices = (input.vertices.rowwise() - normalization.centre) / normalization.scale;
  for (Index v = 0; v < input.numberOfVertices(); ++v)
  {
    if (!referenced[v])
    {
      state.mesh.vertices.row(v).setZero();
    }
  }
  state.mesh.faces = input.faces;
  state.fixed = options.fixedVertices.empty()
    ? std::vector<char>(static_cast<size_t>(input.numberOfVertices()), 0)
    : options.fixedVertices;
  state.anchor = state.mesh.vertices;
  state.vertexOrigin = result.vertexOrigin;
  state.faceOrigin = result.faceOrigin;
}

void FlowRun::run()
{
  if (recording)
  {
    recordInputSnapshot();
  }
  for (int level = 0; level <= options.subdivisionLevels && !result.aborted; ++level)
  {
    if (level > 0)
    {
      subdivideState(state);
      ++result.levels;
    }
    runLevel(level);
  }
  assembleResult();
}

Eigen::MatrixX3d FlowRun::mapBack(
  const Eigen::MatrixX3d& normalized, const std::vector<Index>& origin) const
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
}

void FlowRun::recordInputSnapshot()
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

void FlowRun::runLevel(int level)
{
  LevelState schedule;
  schedule.level = level;
  schedule.remaining = options.maximumIterations;
  if (options.subdivisionLevels > 0)
  {
    progress.reportStage("level " + std::to_string(level + 1) + " of " +
      std::to_string(options.subdivisionLevels + 1));
  }
  progress.reportFraction(static_cast<double>(level) / (options.subdivisionLevels + 1));
  while (schedule.remaining > 0)
  {
    if (!optimizeOnce(schedule))
    {
      break; // this level is done, or aborted
    }
    if (!remesh())
    {
      break; // aborted
    }
    schedule.unfixableSmallAngles =
      countSmallAngles(state.mesh.vertices, state.mesh.faces, triggerAngle);
  }
  if (options.remesh && !result.aborted)
  {
    // Small angles made by the level's last steps: fix them before subdividing or returning.
    remesh();
  }
  if (!result.aborted)
  {
    progress.reportFraction(static_cast<double>(level + 1) / (options.subdivisionLevels + 1));
  }
}

bool FlowRun::optimizeOnce(LevelState& level)
{
  TopologyState topology(state, options.energyType);
  if (progress.abortRequested()) // the topology's setup is linear, but long on large meshes
  {
    result.aborted = true;
    result.stopReason = StopReason::Aborted;
    return false;
  }
  const Index nV = state.mesh.numberOfVertices();
  Eigen::MatrixX3d positions(nV, 3);
  // Objective: E(f) + displacement limit + w Σ a_i |f_i − f_i⁰|², fixed rows of the gradient
  // zeroed.
  FlowObjective flowObjective(topology, state.anchor, state.inheritedAnchor, state.inheritedOwner,
    state.fixed, options.fidelityWeight, options.maximumDisplacement);
  flowObjective.setAbortCheck(progress.shouldAbort);
  evaluationThreads.startMesh(static_cast<long>(nV));
  const Objective objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd* gradient)
  {
    const EvaluationThreads::Scope timed(evaluationThreads);
    return flowObjective(x, gradient);
  };

  OptimizerOptions optimizer = optimizerOptions(level);
  // After each step: record the energy alone, and stop for remeshing when corners fell
  // below triggerAngle (more than the last remeshing left).
  std::vector<double> energyAfterSteps;
  const int iterationsBefore = result.iterations;
  optimizer.afterIteration = [&](const Eigen::VectorXd& x, double value, int iteration)
  {
    positions = Eigen::Map<const RowMajorPositions>(x.data(), nV, 3);
    // The optimizer evaluated the objective at x last (OptimizerOptions::afterIteration).
    const double energy = flowObjective.penalized() ? flowObjective.lastEnergy() : value;
    energyAfterSteps.push_back(energy);
    level.energies.push_back(energy);
    const bool remeshNow = afterStep(positions, iterationsBefore + iteration, level, topology);
    level.stalled = level.hasStalled();
    return remeshNow || level.stalled;
  };
  const Progress runProgress = levelProgress(level);

  const OptimizerResult run =
    minimize(objective, flatten(state.mesh.vertices), optimizer, runProgress);
  if (!historyStarted && !run.valueHistory.empty()) // empty: aborted in its first evaluation
  {
    positions = state.mesh.vertices;
    result.energyHistory.push_back(flowObjective.penalized()
        ? topology.energy->evaluate(positions, nullptr, nullptr)
        : run.valueHistory.front());
    historyStarted = true;
  }
  result.energyHistory.insert(
    result.energyHistory.end(), energyAfterSteps.begin(), energyAfterSteps.end());
  return finishRun(run, level);
}

OptimizerOptions FlowRun::optimizerOptions(const LevelState& level) const
{
  OptimizerOptions optimizer;
  optimizer.type = options.optimizer;
  optimizer.maximumIterations = level.remaining;
  optimizer.gradientTolerance = options.gradientTolerance;
  optimizer.gradientThreshold = level.gradientThreshold;
  optimizer.memory = options.lbfgsMemory;
  optimizer.stepSize = options.stepSize;
  optimizer.initialStepLength = level.restartStepLength;
  return optimizer;
}

Progress FlowRun::levelProgress(const LevelState& level) const
{
  const int done = options.maximumIterations - level.remaining;
  const int remaining = level.remaining;
  const int levelIndex = level.level;
  const int levels = options.subdivisionLevels;
  Progress runProgress;
  runProgress.shouldAbort = progress.shouldAbort;
  runProgress.report = [this, done, remaining, levelIndex, levels](double fraction)
  {
    // A run reports 1 when it stops, also when it stops early for remeshing and the level goes
    // on: the level's end is reported by runLevel(), so that the progress never goes back.
    if (fraction >= 1.0)
    {
      return;
    }
    const double withinLevel =
      (done + fraction * remaining) / static_cast<double>(options.maximumIterations);
    progress.reportFraction((levelIndex + withinLevel) / (levels + 1));
  };
  return runProgress;
}

bool FlowRun::afterStep(const Eigen::MatrixX3d& positions, int globalIteration,
  const LevelState& level, const TopologyState& topology)
{
  if (recording && globalIteration % options.snapshotInterval == 0)
  {
    // The mesh after this step, before any remeshing, mapped back to the input's frame.
    DevelopabilityFlowSnapshot snapshot;
    snapshot.iteration = globalIteration;
    snapshot.level = level.level;
    snapshot.mesh.vertices = mapBack(positions, state.vertexOrigin);
    snapshot.mesh.faces = state.mesh.faces;
    snapshot.vertexOrigin = state.vertexOrigin;
    snapshot.faceOrigin = state.faceOrigin;
    evaluateSnapshotArrays(positions, state.mesh.faces, topology.stars, *topology.energy, snapshot);
    options.onSnapshot(snapshot);
  }
  return options.remesh &&
    countSmallAngles(positions, state.mesh.faces, triggerAngle) > level.unfixableSmallAngles;
}

bool FlowRun::finishRun(const OptimizerResult& run, LevelState& level)
{
  if (level.gradientThreshold < 0.0)
  {
    level.gradientThreshold = options.gradientTolerance * run.initialGradientNorm;
  }
  result.iterations += run.iterations;
  result.evaluations += run.evaluations;
  if (run.steepestStepLength > 0.0)
  {
    level.restartStepLength = run.steepestStepLength;
  }
  level.remaining -= run.iterations;
  state.mesh.vertices =
    Eigen::Map<const RowMajorPositions>(run.x.data(), state.mesh.numberOfVertices(), 3);
  result.stopReason = run.stopReason;
  if (run.stopReason == StopReason::Aborted)
  {
    result.aborted = true;
    return false;
  }
  if (level.stalled)
  {
    result.stopReason = StopReason::Stagnation;
    return false;
  }
  return run.stopReason == StopReason::Interrupted;
}

bool FlowRun::remesh()
{
  try
  {
    const RemeshingResult remeshed =
      remeshState(state, options.remeshMinimumAngle, progress.shouldAbort);
    result.flips += remeshed.flips;
    result.collapses += remeshed.collapses;
    return true;
  }
  catch (const OperationAborted&)
  {
    // remeshState() changes the state only after a complete remeshing: the last step's mesh.
    result.aborted = true;
    result.stopReason = StopReason::Aborted;
    return false;
  }
}

void FlowRun::assembleResult()
{
  result.converged = result.stopReason == StopReason::GradientTolerance ||
    result.stopReason == StopReason::Stagnation;
  result.mesh.vertices = mapBack(state.mesh.vertices, state.vertexOrigin);
  result.mesh.faces = state.mesh.faces;
  result.vertexOrigin = state.vertexOrigin;
  result.faceOrigin = state.faceOrigin;
  result.connectivityChanged = state.connectivityChanged;
}

/// The result before any flow: the input with identity origins.
DevelopabilityFlowResult identityResult(const TriangleMesh& input)
{
  DevelopabilityFlowResult result;
  result.mesh = input;
  result.vertexOrigin.resize(static_cast<size_t>(input.numberOfVertices()));
  std::iota(result.vertexOrigin.begin(), result.vertexOrigin.end(), 0);
  result.faceOrigin.resize(static_cast<size_t>(input.numberOfFaces()));
  std::iota(result.faceOrigin.begin(), result.faceOrigin.end(), 0);
  return result;
}

/// The outputs on the final mesh in the input's coordinates (the energies are scale invariant):
/// E_i, Σ_i E_i (also the last value of the history), Ω_i and the rulings.
void evaluateOutputs(DevelopabilityFlowResult& result, EnergyType type, bool evaluateOnly)
{
  DevelopabilityEvaluation evaluation = evaluateDevelopability(result.mesh, type);
  result.totalEnergy = evaluation.totalEnergy;
  result.vertexEnergy = std::move(evaluation.vertexEnergy);
  result.gaussianCurvature = std::move(evaluation.gaussianCurvature);
  result.rulingDirection = std::move(evaluation.rulingDirection);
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
}

/// The last snapshot: the result itself.
void sendFinalSnapshot(
  const DevelopabilityFlowResult& result, const DevelopabilityFlowOptions& options)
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

} // namespace

DevelopabilityFlowResult runDevelopabilityFlow(
  const TriangleMesh& input, const DevelopabilityFlowOptions& options, const Progress& progress)
{
  validateFlowOptions(input, options);
  DevelopabilityFlowResult result = identityResult(input);
  if (input.empty())
  {
    result.vertexEnergy = Eigen::VectorXd::Zero(input.numberOfVertices());
    result.gaussianCurvature = Eigen::VectorXd::Zero(input.numberOfVertices());
    result.rulingDirection = Eigen::MatrixX3d::Zero(input.numberOfVertices(), 3);
    return result;
  }
  requireValidTriangleMesh(input);

  const bool evaluateOnly = options.maximumIterations <= 0;
  if (!evaluateOnly && options.subdivisionLevels > 0)
  {
    // The finest level's mesh, energy state and optimizer memory: about 400 bytes per triangle
    // (measured: 200 MB for the 422,000 triangles of a 3-level bunny).
    requireMemoryForSubdivision("the flow's " + std::to_string(options.subdivisionLevels) +
        " subdivision levels",
      subdivisionCounts(input, options.subdivisionLevels), 400.0);
  }
  if (!evaluateOnly && progress.abortRequested())
  {
    result.aborted = true; // before any step: the input, evaluated
    result.stopReason = StopReason::Aborted;
  }
  else if (!evaluateOnly)
  {
    FlowRun flow(input, options, progress, result);
    flow.run();
  }
  evaluateOutputs(result, options.energyType, evaluateOnly);
  if (options.snapshotInterval > 0 && options.onSnapshot)
  {
    sendFinalSnapshot(result, options);
  }
  progress.reportFraction(1.0);
  return result;
}

} // namespace developability

#include "developability/optim/Optimizer.h"

#include "developability/Errors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace developability
{
namespace
{
constexpr std::array<const char*, 3> kOptimizerTypeNames = { "LBFGS", "GradientDescent",
  "FixedStep" };

/// Room reserved for the value history up front; longer runs grow it geometrically.
constexpr int kReservedHistory = 1 << 16;

/// The L-BFGS memory: the last m pairs s = x_{k+1} − x_k, y = ∇f_{k+1} − ∇f_k in a ring buffer of
/// preallocated n × m matrices, and the two-loop recursion over them (Nocedal & Wright, Alg. 7.4).
class LimitedMemory
{
public:
  LimitedMemory(Eigen::Index n, int m)
    : steps(n, m)
    , gradientChanges(n, m)
    , inverseCurvatures(m)
    , coefficients(m)
  {
  }

  bool empty() const { return count == 0; }
  void reset() { count = 0; }

  /// Stores the pair of the step @p xOld → @p xNew; skips it (returns false) when sᵀy is not
  /// positive and finite, so that the implied inverse Hessian stays positive definite.
  bool add(const Eigen::VectorXd& xNew, const Eigen::VectorXd& xOld, const Eigen::VectorXd& gNew,
    const Eigen::VectorXd& gOld)
  {
    // Test the pair before it overwrites the oldest one (lazy expressions, no temporaries).
    const double sy = (xNew - xOld).dot(gNew - gOld);
    const double yy = (gNew - gOld).squaredNorm();
    if (!(std::isfinite(sy) && std::isfinite(yy) && sy > 0.0 && yy > 0.0))
    {
      return false;
    }
    const int capacity = static_cast<int>(steps.cols());
    const int slot = count == 0 ? 0 : (newest + 1) % capacity;
    steps.col(slot).noalias() = xNew - xOld;
    gradientChanges.col(slot).noalias() = gNew - gOld;
    inverseCurvatures[slot] = 1.0 / sy;
    newest = slot;
    count = std::min(count + 1, capacity);
    // γ = sᵀy / yᵀy of the newest pair scales the initial inverse Hessian H₀ = γ I.
    scaling = sy / yy;
    return true;
  }

  /// d = −H g by the two-loop recursion. Precondition: !empty().
  void computeDirection(const Eigen::VectorXd& gradient, Eigen::VectorXd& direction)
  {
    const int capacity = static_cast<int>(steps.cols());
    direction = gradient;
    // First loop, newest to oldest: αᵢ = ρᵢ sᵢᵀq, q ← q − αᵢ yᵢ.
    for (int k = 0; k < count; ++k)
    {
      const int i = (newest - k + capacity) % capacity;
      coefficients[i] = inverseCurvatures[i] * steps.col(i).dot(direction);
      direction.noalias() -= coefficients[i] * gradientChanges.col(i);
    }
    // r = H₀ q.
    direction *= scaling;
    // Second loop, oldest to newest: β = ρᵢ yᵢᵀr, r ← r + (αᵢ − β) sᵢ.
    for (int k = count - 1; k >= 0; --k)
    {
      const int i = (newest - k + capacity) % capacity;
      const double beta = inverseCurvatures[i] * gradientChanges.col(i).dot(direction);
      direction.noalias() += (coefficients[i] - beta) * steps.col(i);
    }
    direction = -direction;
  }

private:
  Eigen::MatrixXd steps;             ///< s pairs, one column each
  Eigen::MatrixXd gradientChanges;   ///< y pairs, one column each
  Eigen::VectorXd inverseCurvatures; ///< ρ = 1 / sᵀy
  Eigen::VectorXd coefficients;      ///< α of the first loop
  int count = 0;
  int newest = 0;
  double scaling = 1.0;
};

/// What one iteration did.
enum class StepOutcome
{
  Accepted, ///< the iterate moved (x, g and f are the new point's)
  Retry,    ///< nothing was accepted, but another direction may still succeed
  Failed,   ///< nothing was accepted and no other direction is left
};

void requireOption(bool condition, const char* message)
{
  if (!condition)
  {
    throw InvalidInputError(std::string("minimize: ") + message);
  }
}

void validateOptions(const OptimizerOptions& options)
{
  switch (options.type)
  {
    case OptimizerType::LBFGS:
      requireOption(options.memory >= 1, "memory must be at least 1");
      requireOption(
        options.curvatureConstant > options.armijoConstant && options.curvatureConstant < 1.0,
        "curvatureConstant must lie in (armijoConstant, 1)");
      [[fallthrough]];
    case OptimizerType::GradientDescent:
      requireOption(options.armijoConstant > 0.0 && options.armijoConstant < 1.0,
        "armijoConstant must lie in (0, 1)");
      requireOption(options.maximumTrials >= 1, "maximumTrials must be at least 1");
      requireOption(std::isfinite(options.initialStepLength) && options.initialStepLength > 0.0,
        "initialStepLength must be positive and finite");
      break;
    case OptimizerType::FixedStep:
      requireOption(std::isfinite(options.stepSize) && options.stepSize > 0.0,
        "stepSize must be positive and finite");
      break;
    default:
      throw InvalidInputError("minimize: unknown optimizer type");
  }
}

/// One run of minimize(): the iterate, its gradient and value live in the result (x) and in
/// `gradient`; every buffer is sized once in the constructor.
class DescentRun
{
public:
  DescentRun(const Objective& objective, const Eigen::VectorXd& x0, const OptimizerOptions& options,
    double backtrackingFactor)
    : objective(objective)
    , options(options)
    , backtrackingFactor(backtrackingFactor)
    , gradient(x0.size())
    , direction(x0.size())
    , trialPoint(x0.size())
    , trialGradient(x0.size())
    , memory(x0.size(), options.type == OptimizerType::LBFGS ? options.memory : 0)
  {
    result.x = x0;
    const int maximumIterations = std::max(options.maximumIterations, 0);
    result.valueHistory.reserve(
      static_cast<size_t>(std::min(maximumIterations, kReservedHistory)) + 1);
  }

  OptimizerResult run(const Progress& progress)
  {
    // f and ∇f at x₀.
    result.value = objective(result.x, &gradient);
    result.evaluations = 1;
    result.valueHistory.push_back(result.value);
    result.initialGradientNorm = gradient.norm();
    result.finalGradientNorm = result.initialGradientNorm;
    if (!std::isfinite(result.value) || !gradient.allFinite())
    {
      result.stopReason = StopReason::NonFiniteStart;
      progress.reportFraction(1.0);
      return result;
    }
    const double gradientThreshold = options.gradientThreshold >= 0.0
      ? options.gradientThreshold
      : options.gradientTolerance * result.initialGradientNorm;
    const int maximumIterations = std::max(options.maximumIterations, 0);

    while (true)
    {
      if (result.finalGradientNorm == 0.0 || result.finalGradientNorm <= gradientThreshold)
      {
        result.stopReason = StopReason::GradientTolerance;
        break;
      }
      if (result.iterations >= maximumIterations)
      {
        result.stopReason = StopReason::MaximumIterations;
        break;
      }
      progress.reportFraction(static_cast<double>(result.iterations) / maximumIterations);
      if (progress.abortRequested())
      {
        result.stopReason = StopReason::Aborted;
        break;
      }

      const StepOutcome outcome = step();
      if (outcome == StepOutcome::Failed)
      {
        result.stopReason = StopReason::LineSearchFailed;
        break;
      }
      if (outcome == StepOutcome::Retry)
      {
        continue;
      }

      // Bookkeeping of the accepted step.
      result.finalGradientNorm = gradient.norm();
      result.valueHistory.push_back(result.value);
      ++result.iterations;
      if (options.afterIteration &&
        options.afterIteration(result.x, result.value, result.iterations))
      {
        result.stopReason = StopReason::Interrupted;
        break;
      }
      if (stagnated())
      {
        result.stopReason = StopReason::Stagnation;
        break;
      }
    }
    progress.reportFraction(1.0);
    return result;
  }

private:
  StepOutcome step()
  {
    switch (options.type)
    {
      case OptimizerType::LBFGS:
        return stepLimitedMemory();
      case OptimizerType::GradientDescent:
        return stepGradientDescent();
      case OptimizerType::FixedStep:
        return stepFixed();
    }
    return StepOutcome::Failed;
  }

  /// f_{k−w} − f_k ≤ tol · |f_{k−w}| over the last w accepted steps.
  bool stagnated() const
  {
    const int window = options.stagnationWindow;
    if (options.stagnationTolerance <= 0.0 || window <= 0 || result.iterations < window)
    {
      return false;
    }
    const double earlier = result.valueHistory[static_cast<size_t>(result.iterations - window)];
    return earlier - result.value <= options.stagnationTolerance * std::abs(earlier);
  }

  /// Makes (trial point, trial gradient, value) the iterate; the old buffers become scratch.
  void moveTo(Eigen::VectorXd& point, Eigen::VectorXd& pointGradient, double value)
  {
    result.x.swap(point);
    gradient.swap(pointGradient);
    result.value = value;
  }

  /// L-BFGS direction, Lewis–Overton weak-Wolfe bisection (paper §4.3).
  StepOutcome stepLimitedMemory()
  {
    // d = −H g, or −g when the memory is empty or −H g is no descent direction.
    bool quasiNewton = !memory.empty();
    double slope = 0.0;
    if (quasiNewton)
    {
      memory.computeDirection(gradient, direction);
      slope = gradient.dot(direction);
      if (!(std::isfinite(slope) && slope < 0.0))
      {
        memory.reset();
        quasiNewton = false;
      }
    }
    if (!quasiNewton)
    {
      direction = -gradient;
      slope = -gradient.squaredNorm();
    }

    // First trial along −H g: min(2 t_prev, 1) after a quasi-Newton step, 1 (the scaled
    // Newton step) after a steepest one — whose t_prev, in the units of −g, would start the
    // search orders of magnitude short and cost a dozen doublings after every restart. Along −g
    // the largest unknown moves by initialStepLength.
    double t = !quasiNewton ? options.initialStepLength / direction.lpNorm<Eigen::Infinity>()
      : lastStepQuasiNewton ? std::min(2.0 * lastStep, 1.0)
                            : 1.0;
    double lower = 0.0;
    double upper = std::numeric_limits<double>::infinity();
    bool haveArmijoTrial = false;
    double bestTrialValue = 0.0;
    double bestTrialStep = 0.0;
    for (int trial = 0; trial < options.maximumTrials; ++trial)
    {
      trialPoint.noalias() = result.x + t * direction;
      const double value = objective(trialPoint, &trialGradient);
      ++result.evaluations;
      const bool armijo = std::isfinite(value) && trialGradient.allFinite() &&
        value <= result.value + options.armijoConstant * t * slope;
      if (!armijo)
      {
        // Sufficient decrease fails: the step is too long.
        upper = t;
      }
      else if (trialGradient.dot(direction) < options.curvatureConstant * slope)
      {
        // Weak Wolfe curvature fails: the step is too short; remember the best such trial (its
        // step only: x + t d is recomputed bit for bit if it is needed, which saves two vectors).
        lower = t;
        if (!haveArmijoTrial || value < bestTrialValue)
        {
          bestTrialValue = value;
          bestTrialStep = t;
          haveArmijoTrial = true;
        }
      }
      else
      {
        // Both conditions hold: store the pair, accept the trial.
        memory.add(trialPoint, result.x, trialGradient, gradient);
        if (!quasiNewton)
        {
          result.steepestStepLength = t * direction.lpNorm<Eigen::Infinity>();
        }
        moveTo(trialPoint, trialGradient, value);
        lastStep = t;
        lastStepQuasiNewton = quasiNewton;
        return StepOutcome::Accepted;
      }
      t = std::isinf(upper) ? 2.0 * lower : 0.5 * (lower + upper);
    }

    // The search failed. Never keep the last trial: take the best Armijo trial or stay, reset
    // the memory, and continue with steepest descent (stop if that was steepest descent already).
    ++result.lineSearchFailures;
    memory.reset();
    if (haveArmijoTrial)
    {
      // The same point and, the objective being deterministic, the same value and gradient.
      trialPoint.noalias() = result.x + bestTrialStep * direction;
      const double value = objective(trialPoint, &trialGradient);
      ++result.evaluations;
      if (!quasiNewton)
      {
        result.steepestStepLength = bestTrialStep * direction.lpNorm<Eigen::Infinity>();
      }
      moveTo(trialPoint, trialGradient, value);
      lastStep = bestTrialStep;
      lastStepQuasiNewton = false; // the memory was reset
      return StepOutcome::Accepted;
    }
    return quasiNewton ? StepOutcome::Retry : StepOutcome::Failed;
  }

  /// Armijo backtracking along −g: accept t when f(x − t g) ≤ f(x) − c1 t |g|².
  StepOutcome stepGradientDescent()
  {
    const double slope = -gradient.squaredNorm();
    // First trial: initialStepLength / |g|_∞ at the start, then twice the last accepted step.
    double t = lastStep == 0.0 ? options.initialStepLength / gradient.lpNorm<Eigen::Infinity>()
                               : 2.0 * lastStep;
    for (int trial = 0; trial < options.maximumTrials; ++trial)
    {
      trialPoint.noalias() = result.x - t * gradient;
      const double armijoBound = result.value + options.armijoConstant * t * slope;
      const double value = objective(trialPoint, nullptr);
      ++result.evaluations;
      if (std::isfinite(value) && value <= armijoBound)
      {
        // f and ∇f at the accepted point; the value must pass the same test.
        const double acceptedValue = objective(trialPoint, &trialGradient);
        ++result.evaluations;
        if (std::isfinite(acceptedValue) && trialGradient.allFinite() &&
          acceptedValue <= armijoBound)
        {
          result.steepestStepLength = t * gradient.lpNorm<Eigen::Infinity>();
          moveTo(trialPoint, trialGradient, acceptedValue);
          lastStep = t;
          return StepOutcome::Accepted;
        }
      }
      t *= backtrackingFactor;
    }
    ++result.lineSearchFailures;
    return StepOutcome::Failed;
  }

  /// x ← x − stepSize · g / |g|_∞, accepted whatever f does, undone only if f or ∇f is not finite.
  StepOutcome stepFixed()
  {
    const double t = options.stepSize / gradient.lpNorm<Eigen::Infinity>();
    trialPoint.noalias() = result.x - t * gradient;
    const double value = objective(trialPoint, &trialGradient);
    ++result.evaluations;
    if (!std::isfinite(value) || !trialGradient.allFinite())
    {
      ++result.lineSearchFailures;
      return StepOutcome::Failed;
    }
    moveTo(trialPoint, trialGradient, value);
    return StepOutcome::Accepted;
  }

  const Objective& objective;
  const OptimizerOptions& options;
  const double backtrackingFactor; ///< GradientDescent: t ← factor · t after a rejection
  OptimizerResult result;
  Eigen::VectorXd gradient; ///< ∇f at result.x
  Eigen::VectorXd direction;
  Eigen::VectorXd trialPoint;
  Eigen::VectorXd trialGradient;
  LimitedMemory memory;
  double lastStep = 0.0; ///< t of the last accepted step (0 before the first)
  bool lastStepQuasiNewton = false; ///< LBFGS: the last accepted step went along −H g
};

OptimizerResult runMinimization(const Objective& objective, const Eigen::VectorXd& x0,
  const OptimizerOptions& options, double backtrackingFactor, const Progress& progress)
{
  if (!objective)
  {
    throw InvalidInputError("minimize: the objective is empty");
  }
  validateOptions(options);
  DescentRun descent(objective, x0, options, backtrackingFactor);
  return descent.run(progress);
}
} // namespace

const char* optimizerTypeName(OptimizerType type)
{
  const int index = static_cast<int>(type);
  return index >= 0 && index < static_cast<int>(kOptimizerTypeNames.size())
    ? kOptimizerTypeNames[index]
    : "Unknown";
}

bool parseOptimizerType(const std::string& text, OptimizerType& type)
{
  for (size_t k = 0; k < kOptimizerTypeNames.size(); ++k)
  {
    if (text == kOptimizerTypeNames[k])
    {
      type = static_cast<OptimizerType>(k);
      return true;
    }
  }
  return false;
}

const char* stopReasonName(StopReason reason)
{
  switch (reason)
  {
    case StopReason::MaximumIterations:
      return "maximum iterations";
    case StopReason::GradientTolerance:
      return "gradient tolerance";
    case StopReason::Stagnation:
      return "stagnation";
    case StopReason::LineSearchFailed:
      return "line search failed";
    case StopReason::Aborted:
      return "aborted";
    case StopReason::NonFiniteStart:
      return "non-finite start";
    case StopReason::Interrupted:
      return "interrupted";
  }
  return "unknown";
}

OptimizerResult minimize(const Objective& objective, const Eigen::VectorXd& x0,
  const OptimizerOptions& options, const Progress& progress)
{
  return runMinimization(objective, x0, options, 0.5, progress);
}

OptimizerResult minimizeByGradientDescent(const Objective& objective, const Eigen::VectorXd& x0,
  const GradientDescentOptions& options, const Progress& progress)
{
  if (!(options.backtrackingFactor > 0.0 && options.backtrackingFactor < 1.0))
  {
    throw InvalidInputError("minimizeByGradientDescent: backtrackingFactor must lie in (0, 1)");
  }
  OptimizerOptions descent;
  descent.type = OptimizerType::GradientDescent;
  descent.maximumIterations = options.maximumIterations;
  descent.gradientTolerance = options.gradientTolerance;
  descent.stagnationTolerance = 0.0;
  descent.armijoConstant = options.armijoConstant;
  descent.maximumTrials = options.maximumTrials;
  descent.initialStepLength = options.initialStepLength;
  return runMinimization(objective, x0, descent, options.backtrackingFactor, progress);
}

} // namespace developability

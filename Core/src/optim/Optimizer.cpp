#include "developability/optim/Optimizer.h"

#include "developability/Errors.h"
#include "optim/DescentRun.h"

#include "NameTable.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace developability
{
namespace
{
constexpr std::array<const char*, 3> kOptimizerTypeNames = { "LBFGS", "GradientDescent",
  "FixedStep" };

/// Room reserved for the value history up front; longer runs grow it geometrically.
constexpr int kReservedHistory = 1 << 16;
} // namespace

DescentRun::DescentRun(const Objective& objective, const Eigen::VectorXd& x0,
  const OptimizerOptions& options, double backtrackingFactor)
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

OptimizerResult DescentRun::run(const Progress& progress)
{
  // f and ∇f at x₀. An objective that throws OperationAborted (an abort polled inside one
  // evaluation) stops the run at the last accepted point, here x₀ with no value.
  try
  {
    result.value = objective(result.x, &gradient);
  }
  catch (const OperationAborted&)
  {
    result.value = std::numeric_limits<double>::quiet_NaN();
    result.stopReason = StopReason::Aborted;
    progress.reportFraction(1.0);
    return result;
  }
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

    StepOutcome outcome = StepOutcome::Failed;
    try
    {
      outcome = step(); // trial points live apart from result.x until one is accepted
    }
    catch (const OperationAborted&)
    {
      result.stopReason = StopReason::Aborted;
      break;
    }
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
    if (options.afterIteration && options.afterIteration(result.x, result.value, result.iterations))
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

StepOutcome DescentRun::step()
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

bool DescentRun::stagnated() const
{
  const int window = options.stagnationWindow;
  if (options.stagnationTolerance <= 0.0 || window <= 0 || result.iterations < window)
  {
    return false;
  }
  const double earlier = result.valueHistory[static_cast<size_t>(result.iterations - window)];
  return earlier - result.value <= options.stagnationTolerance * std::abs(earlier);
}

void DescentRun::moveTo(Eigen::VectorXd& point, Eigen::VectorXd& pointGradient, double value)
{
  result.x.swap(point);
  gradient.swap(pointGradient);
  result.value = value;
}

namespace
{
/// Throws InvalidInputError with @p message unless @p condition holds.
void requireOption(bool condition, const char* message)
{
  if (!condition)
  {
    throw InvalidInputError(std::string("minimize: ") + message);
  }
}

/// Throws InvalidInputError when an option of the chosen method is outside its range.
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

/// Validates, then runs the method options.type from @p x0.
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
  return nameOf(kOptimizerTypeNames, type);
}

bool parseOptimizerType(const std::string& text, OptimizerType& type)
{
  return parseName(kOptimizerTypeNames, text, type);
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

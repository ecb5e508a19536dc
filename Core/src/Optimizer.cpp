#include "developability/Optimizer.h"

#include <cmath>

namespace developability
{

const char* stopReasonName(StopReason reason)
{
  switch (reason)
  {
    case StopReason::MaximumIterations:
      return "maximum iterations";
    case StopReason::GradientTolerance:
      return "gradient tolerance";
    case StopReason::LineSearchFailed:
      return "line search failed";
    case StopReason::Aborted:
      return "aborted";
    case StopReason::NonFiniteStart:
      return "non-finite start";
  }
  return "unknown";
}

OptimizerResult minimizeByGradientDescent(const Objective& objective, const Eigen::VectorXd& x0,
  const GradientDescentOptions& options, const Progress& progress)
{
  OptimizerResult result;
  result.x = x0;
  Eigen::VectorXd gradient(x0.size());
  result.value = objective(result.x, &gradient);
  result.evaluations = 1;
  result.valueHistory.push_back(result.value);
  result.initialGradientNorm = gradient.norm();
  result.finalGradientNorm = result.initialGradientNorm;
  if (!std::isfinite(result.value) || !gradient.allFinite())
  {
    result.stopReason = StopReason::NonFiniteStart;
    return result;
  }
  const double gradientThreshold = options.gradientTolerance * result.initialGradientNorm;
  if (result.initialGradientNorm == 0.0)
  {
    result.stopReason = StopReason::GradientTolerance;
    return result;
  }

  double step = options.initialStepLength / gradient.lpNorm<Eigen::Infinity>();
  Eigen::VectorXd trial(x0.size());
  Eigen::VectorXd trialGradient(x0.size());
  const int maximumIterations = options.maximumIterations < 0 ? 0 : options.maximumIterations;
  result.stopReason = StopReason::MaximumIterations;
  while (result.iterations < maximumIterations)
  {
    progress.reportFraction(static_cast<double>(result.iterations) / maximumIterations);
    if (progress.abortRequested())
    {
      result.stopReason = StopReason::Aborted;
      break;
    }
    if (result.finalGradientNorm <= gradientThreshold)
    {
      result.stopReason = StopReason::GradientTolerance;
      break;
    }
    // Armijo backtracking along d = −g: accept t when f(x − t g) ≤ f(x) − c1 t |g|².
    const double slope = gradient.squaredNorm();
    bool accepted = false;
    double trialValue = 0.0;
    for (int trialIndex = 0; trialIndex < options.maximumTrials; ++trialIndex)
    {
      trial = result.x - step * gradient;
      trialValue = objective(trial, nullptr);
      ++result.evaluations;
      if (std::isfinite(trialValue) &&
        trialValue <= result.value - options.armijoConstant * step * slope)
      {
        accepted = true;
        break;
      }
      step *= options.backtrackingFactor;
    }
    if (!accepted)
    {
      result.stopReason = StopReason::LineSearchFailed;
      break;
    }
    const double acceptedValue = objective(trial, &trialGradient);
    ++result.evaluations;
    if (!std::isfinite(acceptedValue) || !trialGradient.allFinite())
    {
      result.stopReason = StopReason::LineSearchFailed;
      break;
    }
    result.x.swap(trial);
    gradient.swap(trialGradient);
    result.value = acceptedValue;
    result.finalGradientNorm = gradient.norm();
    result.valueHistory.push_back(result.value);
    ++result.iterations;
    step *= 2.0; // let the step grow back after easy iterations
  }
  if (result.iterations == maximumIterations && result.finalGradientNorm <= gradientThreshold)
  {
    result.stopReason = StopReason::GradientTolerance;
  }
  progress.reportFraction(1.0);
  return result;
}

} // namespace developability

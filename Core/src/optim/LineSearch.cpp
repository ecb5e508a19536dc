#include "optim/LineSearch.h"

#include <cmath>
#include <limits>

namespace developability
{

WeakWolfeSearch weakWolfeLineSearch(const Objective& objective, const Eigen::VectorXd& x,
  double value, const Eigen::VectorXd& direction, double slope, double initialStep,
  const OptimizerOptions& options, Eigen::VectorXd& trialPoint, Eigen::VectorXd& trialGradient,
  int& evaluations)
{
  WeakWolfeSearch search;
  double t = initialStep;
  double lower = 0.0;
  double upper = std::numeric_limits<double>::infinity();
  double bestTrialValue = 0.0;
  for (int trial = 0; trial < options.maximumTrials; ++trial)
  {
    trialPoint.noalias() = x + t * direction;
    const double trialValue = objective(trialPoint, &trialGradient);
    ++evaluations;
    const bool armijo = std::isfinite(trialValue) && trialGradient.allFinite() &&
      trialValue <= value + options.armijoConstant * t * slope;
    if (!armijo)
    {
      // Sufficient decrease fails: the step is too long.
      upper = t;
    }
    else if (trialGradient.dot(direction) < options.curvatureConstant * slope)
    {
      // Weak Wolfe curvature fails: the step is too short; remember the best such trial.
      lower = t;
      if (!search.haveArmijoTrial || trialValue < bestTrialValue)
      {
        bestTrialValue = trialValue;
        search.bestTrialStep = t;
        search.haveArmijoTrial = true;
      }
    }
    else
    {
      // Both conditions hold: accept the trial.
      search.accepted = true;
      search.step = t;
      search.value = trialValue;
      return search;
    }
    t = std::isinf(upper) ? 2.0 * lower : 0.5 * (lower + upper);
  }
  return search;
}

ArmijoSearch armijoBacktracking(const Objective& objective, const Eigen::VectorXd& x, double value,
  const Eigen::VectorXd& gradient, double initialStep, const OptimizerOptions& options,
  double backtrackingFactor, Eigen::VectorXd& trialPoint, Eigen::VectorXd& trialGradient,
  int& evaluations)
{
  ArmijoSearch search;
  const double slope = -gradient.squaredNorm();
  double t = initialStep;
  for (int trial = 0; trial < options.maximumTrials; ++trial)
  {
    trialPoint.noalias() = x - t * gradient;
    const double armijoBound = value + options.armijoConstant * t * slope;
    const double trialValue = objective(trialPoint, nullptr);
    ++evaluations;
    if (std::isfinite(trialValue) && trialValue <= armijoBound)
    {
      // f and ∇f at the accepted point; the value must pass the same test.
      const double acceptedValue = objective(trialPoint, &trialGradient);
      ++evaluations;
      if (std::isfinite(acceptedValue) && trialGradient.allFinite() && acceptedValue <= armijoBound)
      {
        search.accepted = true;
        search.step = t;
        search.value = acceptedValue;
        return search;
      }
    }
    t *= backtrackingFactor;
  }
  return search;
}

} // namespace developability

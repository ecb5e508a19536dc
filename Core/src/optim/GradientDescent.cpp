#include "optim/DescentRun.h"
#include "optim/LineSearch.h"

#include <cmath>

namespace developability
{

StepOutcome DescentRun::stepGradientDescent()
{
  // First trial: initialStepLength / |g|_∞ at the start, then twice the last accepted step.
  const double t = lastStep == 0.0 ? options.initialStepLength / gradient.lpNorm<Eigen::Infinity>()
                                   : 2.0 * lastStep;
  const ArmijoSearch search = armijoBacktracking(objective, result.x, result.value, gradient, t,
    options, backtrackingFactor, trialPoint, trialGradient, result.evaluations);
  if (search.accepted)
  {
    result.steepestStepLength = search.step * gradient.lpNorm<Eigen::Infinity>();
    moveTo(trialPoint, trialGradient, search.value);
    lastStep = search.step;
    return StepOutcome::Accepted;
  }
  ++result.lineSearchFailures;
  return StepOutcome::Failed;
}

StepOutcome DescentRun::stepFixed()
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

} // namespace developability

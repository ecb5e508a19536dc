#include "optim/DescentRun.h"
#include "optim/LimitedMemory.h"
#include "optim/LineSearch.h"

#include <algorithm>
#include <cmath>

namespace developability
{

bool LimitedMemory::add(const Eigen::VectorXd& xNew, const Eigen::VectorXd& xOld,
  const Eigen::VectorXd& gNew, const Eigen::VectorXd& gOld)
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

void LimitedMemory::computeDirection(const Eigen::VectorXd& gradient, Eigen::VectorXd& direction)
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

StepOutcome DescentRun::stepLimitedMemory()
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
  const double t = !quasiNewton ? options.initialStepLength / direction.lpNorm<Eigen::Infinity>()
    : lastStepQuasiNewton       ? std::min(2.0 * lastStep, 1.0)
                                : 1.0;
  const WeakWolfeSearch search = weakWolfeLineSearch(objective, result.x, result.value, direction,
    slope, t, options, trialPoint, trialGradient, result.evaluations);
  if (search.accepted)
  {
    // Both conditions hold: store the pair, accept the trial.
    memory.add(trialPoint, result.x, trialGradient, gradient);
    if (!quasiNewton)
    {
      result.steepestStepLength = search.step * direction.lpNorm<Eigen::Infinity>();
    }
    moveTo(trialPoint, trialGradient, search.value);
    lastStep = search.step;
    lastStepQuasiNewton = quasiNewton;
    return StepOutcome::Accepted;
  }

  // The search failed. Never keep the last trial: take the best Armijo trial or stay, reset
  // the memory, and continue with steepest descent (stop if that was steepest descent already).
  ++result.lineSearchFailures;
  memory.reset();
  if (search.haveArmijoTrial)
  {
    // The same point and, the objective being deterministic, the same value and gradient.
    trialPoint.noalias() = result.x + search.bestTrialStep * direction;
    const double value = objective(trialPoint, &trialGradient);
    ++result.evaluations;
    if (!quasiNewton)
    {
      result.steepestStepLength = search.bestTrialStep * direction.lpNorm<Eigen::Infinity>();
    }
    moveTo(trialPoint, trialGradient, value);
    lastStep = search.bestTrialStep;
    lastStepQuasiNewton = false; // the memory was reset
    return StepOutcome::Accepted;
  }
  return quasiNewton ? StepOutcome::Retry : StepOutcome::Failed;
}

} // namespace developability

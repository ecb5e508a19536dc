#pragma once
/// @file DescentRun.h
/// One run of minimize() (private to Core): the loop shared by every method (gradient threshold,
/// iteration budget, abort, afterIteration, stagnation) in Optimizer.cpp, and one step of each
/// method: L-BFGS in LBFGS.cpp, gradient descent and the fixed step in GradientDescent.cpp.

#include "developability/optim/Optimizer.h"
#include "optim/LimitedMemory.h"

#include <Eigen/Core>

namespace developability
{

/// What one iteration did.
enum class StepOutcome
{
  Accepted, ///< the iterate moved (x, g and f are the new point's)
  Retry,    ///< nothing was accepted, but another direction may still succeed
  Failed,   ///< nothing was accepted and no other direction is left
};

/// One run of minimize(): the iterate, its gradient and value live in the result (x) and in
/// `gradient`; every buffer is sized once in the constructor.
class DescentRun
{
public:
  /// Sizes every buffer for @p x0; the options must be valid (validated by the caller).
  DescentRun(const Objective& objective, const Eigen::VectorXd& x0, const OptimizerOptions& options,
    double backtrackingFactor);

  /// Iterates from x₀ until a stop criterion holds; returns the result.
  OptimizerResult run(const Progress& progress);

private:
  /// One iteration of the method options.type.
  StepOutcome step();

  /// f_{k−w} − f_k ≤ tol · |f_{k−w}| over the last w accepted steps.
  bool stagnated() const;

  /// Makes (trial point, trial gradient, value) the iterate; the old buffers become scratch.
  void moveTo(Eigen::VectorXd& point, Eigen::VectorXd& pointGradient, double value);

  /// L-BFGS direction, Lewis–Overton weak-Wolfe bisection (paper §4.3).
  StepOutcome stepLimitedMemory();

  /// Armijo backtracking along −g: accept t when f(x − t g) ≤ f(x) − c1 t |g|².
  StepOutcome stepGradientDescent();

  /// x ← x − stepSize · g / |g|_∞, accepted whatever f does, undone only if f or ∇f is not finite.
  StepOutcome stepFixed();

  const Objective& objective;
  const OptimizerOptions& options;
  const double backtrackingFactor; ///< GradientDescent: t ← factor · t after a rejection
  OptimizerResult result;
  Eigen::VectorXd gradient; ///< ∇f at result.x
  Eigen::VectorXd direction;
  Eigen::VectorXd trialPoint;
  Eigen::VectorXd trialGradient;
  LimitedMemory memory;
  double lastStep = 0.0;            ///< t of the last accepted step (0 before the first)
  bool lastStepQuasiNewton = false; ///< LBFGS: the last accepted step went along −H g
};

} // namespace developability

#pragma once
/// @file LineSearch.h
/// The line searches of minimize() (private to Core, paper §4.3): the weak-Wolfe bisection of
/// Lewis & Overton (2013) for L-BFGS and Armijo backtracking along −g for gradient descent. Both
/// evaluate the trials into buffers of the caller and count the objective calls.

#include "developability/optim/Optimizer.h"

#include <Eigen/Core>

namespace developability
{

/// The outcome of weakWolfeLineSearch().
struct WeakWolfeSearch
{
  /// A trial satisfied both conditions: the trial buffers hold its point and gradient, step and
  /// value its t and f.
  bool accepted = false;
  double step = 0.0;
  double value = 0.0;
  /// Without a Wolfe point: some trial satisfied Armijo, and bestTrialStep is the t of the one
  /// with the lowest f (its step only: x + t d is recomputed bit for bit if it is needed, which
  /// saves two vectors).
  bool haveArmijoTrial = false;
  double bestTrialStep = 0.0;
};

/// The outcome of armijoBacktracking().
struct ArmijoSearch
{
  /// A trial passed the test with f alone and again with f and ∇f: the trial buffers hold its
  /// point and gradient, step and value its t and f.
  bool accepted = false;
  double step = 0.0;
  double value = 0.0;
};

/// Lewis–Overton weak-Wolfe bisection on [lo, hi) from @p x (f = @p value) along @p direction
/// with gᵀd = @p slope, first trial @p initialStep, at most options.maximumTrials trials of f and
/// ∇f together: Armijo failure (or a non-finite value or gradient) sets hi = t, curvature failure
/// sets lo = t, otherwise the trial is accepted; the next trial is (lo + hi)/2, or 2·lo while
/// hi = ∞. Adds the objective calls to @p evaluations.
WeakWolfeSearch weakWolfeLineSearch(const Objective& objective, const Eigen::VectorXd& x,
  double value, const Eigen::VectorXd& direction, double slope, double initialStep,
  const OptimizerOptions& options, Eigen::VectorXd& trialPoint, Eigen::VectorXd& trialGradient,
  int& evaluations);

/// Armijo backtracking along −@p gradient from @p x (f = @p value): accept t when
/// f(x − t g) ≤ f(x) − c1 t |g|², with f alone at the trials and f with ∇f at the accepted one
/// (which must pass the same test); t starts at @p initialStep and is multiplied by
/// @p backtrackingFactor after a rejection, for at most options.maximumTrials trials. Adds the
/// objective calls to @p evaluations.
ArmijoSearch armijoBacktracking(const Objective& objective, const Eigen::VectorXd& x, double value,
  const Eigen::VectorXd& gradient, double initialStep, const OptimizerOptions& options,
  double backtrackingFactor, Eigen::VectorXd& trialPoint, Eigen::VectorXd& trialGradient,
  int& evaluations);

} // namespace developability

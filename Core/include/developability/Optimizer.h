#pragma once
/// @file Optimizer.h
/// Descent methods on a flat vector of unknowns (they know nothing of meshes): gradient descent
/// with Armijo backtracking (paper §4.3, "to get a basic implementation up and running").

#include "developability/Progress.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace developability
{

/// f(x), and ∇f(x) into @p gradient when it is non-null.
using Objective = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd* gradient)>;

/// Why an optimization stopped.
enum class StopReason
{
  MaximumIterations, ///< the iteration budget is used up
  GradientTolerance, ///< |∇f| ≤ gradientTolerance · |∇f(x₀)|
  LineSearchFailed,  ///< no step satisfied the Armijo condition (a stationary point numerically)
  Aborted,           ///< the progress callback asked to stop
  NonFiniteStart,    ///< f or ∇f is not finite at the start
};

/// Text for a stop reason ("maximum iterations", ...).
const char* stopReasonName(StopReason reason);

struct GradientDescentOptions
{
  int maximumIterations = 100; ///< accepted steps; 0 evaluates only
  /// Stop when |∇f| ≤ gradientTolerance · |∇f(x₀)| (relative to the start).
  double gradientTolerance = 1e-3;
  double armijoConstant = 1e-4;    ///< c1 in f(x − t g) ≤ f(x) − c1 t |g|²
  double backtrackingFactor = 0.5; ///< t ← factor · t after a rejected trial
  int maximumTrials = 50;          ///< trials per line search
  /// Length of the very first trial step, measured as the largest change of one unknown
  /// (t₀ = initialStepLength / |g|_∞). Later searches start at twice the last accepted step.
  double initialStepLength = 1e-3;
};

struct OptimizerResult
{
  Eigen::VectorXd x;  ///< best point reached (the last accepted iterate)
  double value = 0.0; ///< f(x)
  double initialGradientNorm = 0.0;
  double finalGradientNorm = 0.0;
  int iterations = 0;               ///< accepted steps
  int evaluations = 0;              ///< objective evaluations, including the initial one
  std::vector<double> valueHistory; ///< f(x₀), then f after every accepted step
  StopReason stopReason = StopReason::MaximumIterations;
};

/// Minimizes @p objective from @p x0 by steepest descent with Armijo backtracking. Monotone: every
/// accepted step lowers f, so the result is the best point seen. Non-finite trial values count as
/// rejections. Progress is reported and the abort flag polled once per iteration.
OptimizerResult minimizeByGradientDescent(const Objective& objective, const Eigen::VectorXd& x0,
  const GradientDescentOptions& options, const Progress& progress = Progress());

} // namespace developability

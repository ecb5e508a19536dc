#pragma once
/// @file Optimizer.h
/// Descent methods on a flat vector of unknowns (they know nothing of meshes), paper §4.3:
/// L-BFGS with the weak-Wolfe line search of Lewis & Overton (2013), the method the paper
/// recommends for its nonsmooth energies; gradient descent with Armijo backtracking ("to get a
/// basic implementation up and running"); and a fixed-length step along the normalized gradient.

#include "developability/Progress.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace developability
{

/// f(x), and ∇f(x) into @p gradient when it is non-null (the objective may resize it to x.size()).
using Objective = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd* gradient)>;

/// The descent methods, with their fixed enumeration values (the filter property `Optimizer`).
enum class OptimizerType : int
{
  LBFGS = 0,           ///< L-BFGS, two-loop recursion, Lewis–Overton weak-Wolfe line search
  GradientDescent = 1, ///< steepest descent, Armijo backtracking
  FixedStep = 2,       ///< x ← x − stepSize · g / |g|_∞, every step accepted
};

/// The enumeration text (the plugin entry texts and CLI values): "LBFGS", "GradientDescent", "FixedStep" ("Unknown" otherwise).
const char* optimizerTypeName(OptimizerType type);
/// Parses an enumeration text (exact, case-sensitive); returns false and leaves @p type unchanged
/// when @p text names no optimizer.
bool parseOptimizerType(const std::string& text, OptimizerType& type);

/// Why an optimization stopped.
enum class StopReason
{
  MaximumIterations, ///< the iteration budget is used up
  GradientTolerance, ///< |∇f| fell to the (relative or absolute) gradient threshold
  Stagnation,        ///< f decreased by less than the stagnation tolerance over the window
  LineSearchFailed,  ///< no acceptable step was found from the current point (it is kept)
  Aborted,           ///< the progress callback asked to stop
  NonFiniteStart,    ///< f or ∇f is not finite at the start
  Interrupted,       ///< the afterIteration callback asked to stop (e.g. to remesh and restart)
};

/// Text for a stop reason ("maximum iterations", "gradient tolerance", ...).
const char* stopReasonName(StopReason reason);

/// Options of minimize(). The defaults are the L-BFGS settings recommended for the flow.
struct OptimizerOptions
{
  OptimizerType type = OptimizerType::LBFGS;
  int maximumIterations = 100; ///< accepted steps; 0 evaluates only (negative counts as 0)
  /// Stop when |∇f| ≤ gradientTolerance · |∇f(x₀)| (relative to the start).
  double gradientTolerance = 1e-3;
  /// When ≥ 0: stop when |∇f| ≤ gradientThreshold instead (absolute; gradientTolerance is ignored).
  double gradientThreshold = -1.0;
  /// Stop when f_{k−w} − f_k ≤ stagnationTolerance · |f_{k−w}| for w = stagnationWindow accepted
  /// steps (checked once k ≥ w; an increase over the window counts too, which ends the final
  /// oscillation of FixedStep). A tolerance ≤ 0 or a window ≤ 0 disables the test.
  double stagnationTolerance = 1e-10;
  int stagnationWindow = 20;
  int memory = 8;                  ///< L-BFGS: number of stored (s, y) pairs, ≥ 1
  double armijoConstant = 1e-4;    ///< c1 in f(x + t d) ≤ f(x) + c1 t gᵀd, in (0, 1)
  double curvatureConstant = 0.99; ///< L-BFGS: c2 in ∇f(x + t d)ᵀd ≥ c2 gᵀd, in (c1, 1)
  int maximumTrials = 30;          ///< trial points per line search, ≥ 1
  /// Length of the first trial along a steepest-descent direction, measured as the largest
  /// change of one unknown (t₀ = initialStepLength / |g|_∞), > 0: the first step of LBFGS and
  /// GradientDescent, and every LBFGS step after a memory reset.
  double initialStepLength = 1e-3;
  /// FixedStep: x ← x − stepSize · g / |g|_∞, so every step moves the largest unknown by stepSize
  /// (> 0).
  double stepSize = 1e-3;
  /// Called after every accepted step with the new iterate, f there and the number of accepted
  /// steps so far (1 after the first step). Returning true stops with StopReason::Interrupted at
  /// that point (the caller remeshes and restarts). Optional. Every optimizer's last objective
  /// evaluation before this call is at x itself (with the gradient), so a caller may reuse what
  /// it computed there.
  std::function<bool(const Eigen::VectorXd& x, double value, int iteration)> afterIteration;
};

struct OptimizerResult
{
  /// The point returned: the last accepted iterate, always a point where f was evaluated. For the
  /// monotone methods (LBFGS, GradientDescent) it is also the best point seen.
  Eigen::VectorXd x;
  double value = 0.0; ///< f(x), exactly the value the objective returned at x
  double initialGradientNorm = 0.0;
  double finalGradientNorm = 0.0; ///< |∇f(x)|
  int iterations = 0;             ///< accepted steps
  int evaluations = 0;            ///< objective calls, including the initial one
  /// Line searches without a Wolfe (LBFGS) or Armijo (GradientDescent) point within the trials,
  /// or a FixedStep step to a non-finite value.
  int lineSearchFailures = 0;
  /// The largest change of one unknown in the last accepted steepest-descent step of LBFGS or
  /// GradientDescent (0 if there was none): a caller that restarts the method (after remeshing)
  /// can pass it as the next run's initialStepLength, so the restart's first line search begins
  /// where the last one ended instead of at the default length.
  double steepestStepLength = 0.0;
  std::vector<double> valueHistory; ///< f(x₀), then f after every accepted step
  StopReason stopReason = StopReason::MaximumIterations;
};

/// Minimizes @p objective from @p x0 with the method options.type (paper §4.3).
///
/// - LBFGS: direction d = −H g from the two-loop recursion over the last `memory` pairs
///   (s, y) with initial scaling γ = sᵀy / yᵀy; pairs with sᵀy not positive and finite are skipped;
///   if gᵀd ≥ 0 the memory is reset and d = −g. Lewis–Overton weak-Wolfe bisection on [lo, hi),
///   evaluating f and ∇f together at every trial: Armijo failure (or a non-finite value or
///   gradient) sets hi = t, curvature failure sets lo = t, otherwise the trial is accepted; the
///   next trial is (lo + hi)/2, or 2·lo while hi = ∞. The first trial of a quasi-Newton direction
///   is min(2·t_prev, 1) (t = 1 is the natural quasi-Newton step); a steepest-descent direction
///   (empty memory: the first step and the step after a reset) starts so that the largest unknown
///   moves by initialStepLength. When `maximumTrials` trials find no Wolfe point, the search
///   fails: the trial with the lowest f among those that satisfied Armijo is accepted if there is
///   one (an accepted step, f decreases), otherwise the iterate stays where it was (trial points
///   are never kept); either way the memory is reset, lineSearchFailures is counted and the next
///   step is steepest descent. A failure without any Armijo trial stops with LineSearchFailed when
///   the memory was already empty, so two consecutive failures without progress end the run.
/// - GradientDescent: Armijo backtracking along −g, f alone at the trials and f with ∇f at the
///   accepted one; the first search starts at initialStepLength / |g|_∞, later ones at twice the
///   last accepted step; a rejection halves the step. No Armijo point in `maximumTrials` trials
///   stops with LineSearchFailed at the current iterate.
/// - FixedStep: x ← x − stepSize · g / |g|_∞, accepted even if f increases. A step to a non-finite
///   value or gradient is undone and stops with LineSearchFailed.
///
/// Every method stops on the gradient threshold, stagnation, the iteration budget, abort (polled
/// with the progress report, iterations / maximumIterations, once per iteration; the current
/// iterate is kept) and the afterIteration callback. An objective that throws OperationAborted
/// (an abort polled inside one evaluation) stops the run with Aborted at the last accepted
/// iterate (x₀ with a NaN value and no history when it was the first evaluation). A non-finite
/// f or ∇f at x₀ returns x₀ with
/// NonFiniteStart. The memory (memory × x0.size() for each of s and y) and all trial vectors are
/// allocated once, before the loop.
///
/// @throws InvalidInputError when an option is outside its documented range for the chosen method.
OptimizerResult minimize(const Objective& objective, const Eigen::VectorXd& x0,
  const OptimizerOptions& options, const Progress& progress = Progress());

/// Options of the original gradient-descent entry point (kept for existing callers).
struct GradientDescentOptions
{
  int maximumIterations = 100; ///< accepted steps; 0 evaluates only
  /// Stop when |∇f| ≤ gradientTolerance · |∇f(x₀)| (relative to the start).
  double gradientTolerance = 1e-3;
  double armijoConstant = 1e-4;    ///< c1 in f(x − t g) ≤ f(x) − c1 t |g|²
  double backtrackingFactor = 0.5; ///< t ← factor · t after a rejected trial, in (0, 1)
  int maximumTrials = 50;          ///< trials per line search
  /// Length of the very first trial step, measured as the largest change of one unknown
  /// (t₀ = initialStepLength / |g|_∞). Later searches start at twice the last accepted step.
  double initialStepLength = 1e-3;
};

/// Minimizes @p objective from @p x0 by steepest descent with Armijo backtracking: minimize() with
/// OptimizerType::GradientDescent, no stagnation test, and the given backtracking factor. Monotone:
/// every accepted step lowers f, so the result is the best point seen.
///
/// @throws InvalidInputError when an option is outside its documented range.
OptimizerResult minimizeByGradientDescent(const Objective& objective, const Eigen::VectorXd& x0,
  const GradientDescentOptions& options, const Progress& progress = Progress());

} // namespace developability

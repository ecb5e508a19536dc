#include "developability/Errors.h"
#include "developability/optim/Optimizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

using namespace developability;

namespace
{
constexpr std::array<OptimizerType, 3> kAllTypes = { OptimizerType::LBFGS,
  OptimizerType::GradientDescent, OptimizerType::FixedStep };
constexpr std::array<OptimizerType, 2> kLineSearchTypes = { OptimizerType::LBFGS,
  OptimizerType::GradientDescent };

/// f(x) = ½ xᵀ D x − bᵀ x with D = diag(1 … 10): minimum at x* = D⁻¹ b.
Objective convexQuadratic(Eigen::VectorXd& minimizer)
{
  const int n = 10;
  Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(n, 1.0, 10.0);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -2.0, 3.0);
  minimizer = b.cwiseQuotient(d);
  return [d, b](const Eigen::VectorXd& x, Eigen::VectorXd* g)
  {
    if (g)
    {
      *g = d.cwiseProduct(x) - b;
    }
    return 0.5 * x.dot(d.cwiseProduct(x)) - b.dot(x);
  };
}

/// The same form with n = 50 and D = diag(1 … 1000): condition number 1000.
Objective illConditionedQuadratic(Eigen::VectorXd& minimizer)
{
  const int n = 50;
  Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(n, 1.0, 1000.0);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, -1.0);
  minimizer = b.cwiseQuotient(d);
  return [d, b](const Eigen::VectorXd& x, Eigen::VectorXd* g)
  {
    if (g)
    {
      *g = d.cwiseProduct(x) - b;
    }
    return 0.5 * x.dot(d.cwiseProduct(x)) - b.dot(x);
  };
}

double rosenbrock(const Eigen::VectorXd& x, Eigen::VectorXd* g)
{
  const double a = 1.0 - x[0];
  const double b = x[1] - x[0] * x[0];
  if (g)
  {
    g->resize(2);
    (*g)[0] = -2.0 * a - 400.0 * x[0] * b;
    (*g)[1] = 200.0 * b;
  }
  return a * a + 100.0 * b * b;
}

/// f(x) = |x|₁ + ½ xᵀ D x − bᵀ x, nonsmooth where a coordinate is 0; its minimizer is the soft
/// threshold x*ᵢ = sign(bᵢ) max(|bᵢ| − 1, 0) / dᵢ (several coordinates sit at the kink).
Objective lassoLike(Eigen::VectorXd& minimizer)
{
  const int n = 8;
  Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(n, 1.0, 4.0);
  Eigen::VectorXd b(n);
  b << 3.0, -0.5, 0.2, -2.5, 0.9, 1.7, -1.2, 0.0;
  minimizer.resize(n);
  for (int i = 0; i < n; ++i)
  {
    minimizer[i] = std::copysign(std::max(std::abs(b[i]) - 1.0, 0.0), b[i]) / d[i];
  }
  return [d, b](const Eigen::VectorXd& x, Eigen::VectorXd* g)
  {
    if (g)
    {
      *g = d.cwiseProduct(x) - b;
      for (Eigen::Index i = 0; i < x.size(); ++i)
      {
        (*g)[i] += x[i] > 0.0 ? 1.0 : (x[i] < 0.0 ? -1.0 : 0.0);
      }
    }
    return x.lpNorm<1>() + 0.5 * x.dot(d.cwiseProduct(x)) - b.dot(x);
  };
}

/// f(x) = max_i |aᵢᵀx − bᵢ| (a Chebyshev fit): polyhedral, nonsmooth at its minimizer.
Objective chebyshevFit()
{
  const int m = 12;
  const int n = 4;
  Eigen::MatrixXd a(m, n);
  Eigen::VectorXd b(m);
  for (int i = 0; i < m; ++i)
  {
    const double s = -1.0 + 2.0 * i / (m - 1);
    a.row(i) << 1.0, s, s * s, s * s * s;
    b[i] = std::exp(s);
  }
  return [a, b](const Eigen::VectorXd& x, Eigen::VectorXd* g)
  {
    const Eigen::VectorXd residual = a * x - b;
    Eigen::Index worst = 0;
    residual.cwiseAbs().maxCoeff(&worst);
    if (g)
    {
      *g = (residual[worst] >= 0.0 ? 1.0 : -1.0) * a.row(worst).transpose();
    }
    return std::abs(residual[worst]);
  };
}

/// The objective with the sign of its gradient flipped: −g is an ascent direction.
Objective withNegatedGradient(const Objective& objective)
{
  return [objective](const Eigen::VectorXd& x, Eigen::VectorXd* g)
  {
    const double value = objective(x, g);
    if (g)
    {
      *g = -*g;
    }
    return value;
  };
}

OptimizerOptions optionsFor(OptimizerType type)
{
  OptimizerOptions options;
  options.type = type;
  return options;
}

void expectNonIncreasing(const std::vector<double>& history)
{
  for (size_t k = 1; k < history.size(); ++k)
  {
    EXPECT_LE(history[k], history[k - 1]) << "step " << k;
  }
}

/// The result point is one where f was evaluated, with exactly that value, and the history ends
/// with it.
void expectConsistentResult(const Objective& f, const OptimizerResult& r)
{
  Eigen::VectorXd g;
  EXPECT_EQ(f(r.x, &g), r.value);
  EXPECT_DOUBLE_EQ(g.norm(), r.finalGradientNorm);
  ASSERT_EQ(r.valueHistory.size(), static_cast<size_t>(r.iterations) + 1);
  EXPECT_EQ(r.valueHistory.back(), r.value);
  EXPECT_TRUE(std::isfinite(r.value));
  EXPECT_TRUE(r.x.allFinite());
}
} // namespace

// ---- The original gradient-descent entry point -------------------------------------------------

TEST(GradientDescent, ConvergesOnAConvexQuadratic)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  GradientDescentOptions options;
  options.maximumIterations = 5000;
  options.gradientTolerance = 1e-7;
  const OptimizerResult r = minimizeByGradientDescent(f, Eigen::VectorXd::Zero(10), options);
  EXPECT_EQ(r.stopReason, StopReason::GradientTolerance);
  EXPECT_LT((r.x - minimizer).norm(), 1e-6);
  EXPECT_LE(r.finalGradientNorm, 1e-7 * r.initialGradientNorm);
  ASSERT_EQ(static_cast<int>(r.valueHistory.size()), r.iterations + 1);
  expectNonIncreasing(r.valueHistory); // monotone (Armijo)
  expectConsistentResult(f, r);
}

TEST(GradientDescent, DescendsOnRosenbrock)
{
  GradientDescentOptions options;
  options.maximumIterations = 20000;
  options.gradientTolerance = 1e-8;
  const Eigen::VectorXd x0 = Eigen::Vector2d(-1.2, 1.0);
  const OptimizerResult r = minimizeByGradientDescent(rosenbrock, x0, options);
  EXPECT_LT(r.value, 1e-6);
  EXPECT_LT((r.x - Eigen::Vector2d(1.0, 1.0)).norm(), 2e-3);
  expectNonIncreasing(r.valueHistory);
}

TEST(GradientDescent, ZeroIterationsEvaluatesOnly)
{
  Eigen::VectorXd minimizer;
  GradientDescentOptions options;
  options.maximumIterations = 0;
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(10, 0.5);
  const OptimizerResult r = minimizeByGradientDescent(convexQuadratic(minimizer), x0, options);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.evaluations, 1);
  EXPECT_EQ(r.x, x0);
}

TEST(GradientDescent, HonoursAbortAndKeepsTheBestPoint)
{
  Eigen::VectorXd minimizer;
  int polls = 0;
  Progress progress;
  progress.shouldAbort = [&polls]() { return ++polls > 3; };
  GradientDescentOptions options;
  options.maximumIterations = 1000;
  options.gradientTolerance = 0.0;
  const Objective f = convexQuadratic(minimizer);
  const OptimizerResult r =
    minimizeByGradientDescent(f, Eigen::VectorXd::Zero(10), options, progress);
  EXPECT_EQ(r.stopReason, StopReason::Aborted);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_DOUBLE_EQ(f(r.x, nullptr), r.value);
  EXPECT_LT(r.value, r.valueHistory.front());
}

TEST(GradientDescent, ReportsNonFiniteStart)
{
  const Objective f = [](const Eigen::VectorXd&, Eigen::VectorXd* g)
  {
    if (g)
    {
      g->setConstant(1, 1.0);
    }
    return std::nan("");
  };
  const OptimizerResult r =
    minimizeByGradientDescent(f, Eigen::VectorXd::Zero(1), GradientDescentOptions());
  EXPECT_EQ(r.stopReason, StopReason::NonFiniteStart);
}

TEST(GradientDescent, OldEntryPointEqualsMinimizeWithGradientDescent)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  GradientDescentOptions old;
  old.maximumIterations = 40;
  OptimizerOptions current = optionsFor(OptimizerType::GradientDescent);
  current.maximumIterations = 40;
  current.maximumTrials = old.maximumTrials;
  current.stagnationTolerance = 0.0;
  const OptimizerResult a = minimizeByGradientDescent(f, Eigen::VectorXd::Zero(10), old);
  const OptimizerResult b = minimize(f, Eigen::VectorXd::Zero(10), current);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.valueHistory, b.valueHistory);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(GradientDescent, BacktrackingFactorIsUsedAndChecked)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  GradientDescentOptions options;
  options.maximumIterations = 30;
  options.initialStepLength = 10.0; // far too long: every search backtracks
  const OptimizerResult halving = minimizeByGradientDescent(f, Eigen::VectorXd::Zero(10), options);
  options.backtrackingFactor = 0.1;
  const OptimizerResult tenth = minimizeByGradientDescent(f, Eigen::VectorXd::Zero(10), options);
  EXPECT_NE(halving.valueHistory, tenth.valueHistory);
  expectNonIncreasing(tenth.valueHistory);
  options.backtrackingFactor = 1.0;
  EXPECT_THROW(minimizeByGradientDescent(f, Eigen::VectorXd::Zero(10), options), InvalidInputError);
}

// ---- Names -------------------------------------------------------------------------------------

TEST(Optimizer, TypeNamesRoundTripWithSpecValues)
{
  EXPECT_EQ(static_cast<int>(OptimizerType::LBFGS), 0);
  EXPECT_EQ(static_cast<int>(OptimizerType::GradientDescent), 1);
  EXPECT_EQ(static_cast<int>(OptimizerType::FixedStep), 2);
  EXPECT_STREQ(optimizerTypeName(OptimizerType::LBFGS), "LBFGS");
  EXPECT_STREQ(optimizerTypeName(OptimizerType::GradientDescent), "GradientDescent");
  EXPECT_STREQ(optimizerTypeName(OptimizerType::FixedStep), "FixedStep");
  for (OptimizerType type : kAllTypes)
  {
    OptimizerType parsed = OptimizerType::FixedStep;
    EXPECT_TRUE(parseOptimizerType(optimizerTypeName(type), parsed));
    EXPECT_EQ(parsed, type);
  }
  OptimizerType untouched = OptimizerType::GradientDescent;
  EXPECT_FALSE(parseOptimizerType("lbfgs", untouched));
  EXPECT_FALSE(parseOptimizerType("", untouched));
  EXPECT_EQ(untouched, OptimizerType::GradientDescent);
  EXPECT_STREQ(optimizerTypeName(static_cast<OptimizerType>(7)), "Unknown");
}

TEST(Optimizer, StopReasonsHaveDistinctNames)
{
  const std::vector<StopReason> reasons = { StopReason::MaximumIterations,
    StopReason::GradientTolerance, StopReason::Stagnation, StopReason::LineSearchFailed,
    StopReason::Aborted, StopReason::NonFiniteStart, StopReason::Interrupted };
  for (size_t i = 0; i < reasons.size(); ++i)
  {
    EXPECT_STRNE(stopReasonName(reasons[i]), "unknown");
    for (size_t j = 0; j < i; ++j)
    {
      EXPECT_STRNE(stopReasonName(reasons[i]), stopReasonName(reasons[j]));
    }
  }
  EXPECT_STREQ(stopReasonName(StopReason::Interrupted), "interrupted");
  EXPECT_STREQ(stopReasonName(StopReason::Stagnation), "stagnation");
}

// ---- Convergence -------------------------------------------------------------------------------

TEST(Optimizer, EveryMethodSolvesAConvexQuadratic)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  for (OptimizerType type : kAllTypes)
  {
    SCOPED_TRACE(optimizerTypeName(type));
    OptimizerOptions options = optionsFor(type);
    options.maximumIterations = 5000;
    options.gradientTolerance = 1e-8;
    options.stepSize = 1e-3;
    if (type != OptimizerType::FixedStep)
    {
      options.stagnationTolerance = 0.0; // gradient descent slows down long before 1e-8
    }
    const OptimizerResult r = minimize(f, Eigen::VectorXd::Zero(10), options);
    expectConsistentResult(f, r);
    if (type == OptimizerType::FixedStep)
    {
      // Fixed steps of length 1e-3 end in an oscillation of that size around x*; the f increases
      // of the oscillation end the run by stagnation.
      EXPECT_EQ(r.stopReason, StopReason::Stagnation);
      EXPECT_LT((r.x - minimizer).lpNorm<Eigen::Infinity>(), 5e-3);
    }
    else
    {
      EXPECT_EQ(r.stopReason, StopReason::GradientTolerance);
      EXPECT_LE(r.finalGradientNorm, 1e-8 * r.initialGradientNorm);
      EXPECT_LT((r.x - minimizer).norm(), 1e-7);
      expectNonIncreasing(r.valueHistory);
      EXPECT_EQ(r.lineSearchFailures, 0);
    }
  }
}

TEST(LBFGS, NeedsFarFewerIterationsThanGradientDescentOnAnIllConditionedQuadratic)
{
  Eigen::VectorXd minimizer;
  const Objective f = illConditionedQuadratic(minimizer);
  OptimizerOptions options;
  options.maximumIterations = 100000;
  options.gradientTolerance = 1e-6;
  options.stagnationTolerance = 0.0;
  options.type = OptimizerType::LBFGS;
  const OptimizerResult lbfgs = minimize(f, Eigen::VectorXd::Zero(50), options);
  options.type = OptimizerType::GradientDescent;
  const OptimizerResult descent = minimize(f, Eigen::VectorXd::Zero(50), options);
  ASSERT_EQ(lbfgs.stopReason, StopReason::GradientTolerance);
  ASSERT_EQ(descent.stopReason, StopReason::GradientTolerance);
  // |x − x*| ≤ |g| / λ_min with λ_min = 1.
  EXPECT_LT((lbfgs.x - minimizer).norm(), 1e-6 * lbfgs.initialGradientNorm);
  EXPECT_LT((descent.x - minimizer).norm(), 1e-6 * descent.initialGradientNorm);
  EXPECT_LT(10 * lbfgs.iterations, descent.iterations);
  EXPECT_LT(10 * lbfgs.evaluations, descent.evaluations);
}

TEST(LBFGS, ReachesTheRosenbrockMinimumWithinAHundredIterations)
{
  OptimizerOptions options;
  options.maximumIterations = 100;
  options.gradientTolerance = 1e-10;
  const OptimizerResult r = minimize(rosenbrock, Eigen::Vector2d(-1.2, 1.0), options);
  EXPECT_EQ(r.stopReason, StopReason::GradientTolerance);
  EXPECT_LT(r.iterations, 100);
  EXPECT_LT(r.value, 1e-14);
  EXPECT_LT((r.x - Eigen::Vector2d(1.0, 1.0)).norm(), 1e-6);
  EXPECT_EQ(r.lineSearchFailures, 0);
  expectNonIncreasing(r.valueHistory);
  expectConsistentResult(rosenbrock, r);
}

TEST(LBFGS, UsesFarFewerEvaluationsThanGradientDescentOnRosenbrock)
{
  OptimizerOptions options;
  options.maximumIterations = 50000;
  options.gradientTolerance = 1e-8;
  options.stagnationTolerance = 0.0;
  const Eigen::VectorXd x0 = Eigen::Vector2d(-1.2, 1.0);
  const OptimizerResult lbfgs = minimize(rosenbrock, x0, options);
  options.type = OptimizerType::GradientDescent;
  const OptimizerResult descent = minimize(rosenbrock, x0, options);
  ::testing::Test::RecordProperty("LBFGSIterations", lbfgs.iterations);
  ::testing::Test::RecordProperty("LBFGSEvaluations", lbfgs.evaluations);
  ::testing::Test::RecordProperty("GradientDescentIterations", descent.iterations);
  ::testing::Test::RecordProperty("GradientDescentEvaluations", descent.evaluations);
  EXPECT_EQ(lbfgs.stopReason, StopReason::GradientTolerance);
  EXPECT_EQ(descent.stopReason, StopReason::GradientTolerance);
  EXPECT_LT(descent.value, 1e-9);
  EXPECT_LT((descent.x - Eigen::Vector2d(1.0, 1.0)).norm(), 1e-4);
  expectNonIncreasing(descent.valueHistory);
  EXPECT_LT(100 * lbfgs.evaluations, descent.evaluations);
}

TEST(LBFGS, DescendsMonotonicallyOnNonsmoothConvexFunctions)
{
  Eigen::VectorXd minimizer;
  const Objective lasso = lassoLike(minimizer);
  const Objective chebyshev = chebyshevFit();
  const std::vector<std::pair<Objective, Eigen::VectorXd>> problems = {
    { lasso, Eigen::VectorXd::Constant(8, 0.7) }, { chebyshev, Eigen::VectorXd::Zero(4) }
  };
  for (const auto& [f, x0] : problems)
  {
    OptimizerOptions options;
    options.maximumIterations = 500;
    options.gradientTolerance = 0.0;
    const OptimizerResult r = minimize(f, x0, options);
    EXPECT_NE(r.stopReason, StopReason::NonFiniteStart);
    EXPECT_GT(r.iterations, 5);
    expectNonIncreasing(r.valueHistory);
    expectConsistentResult(f, r);
    for (double value : r.valueHistory)
    {
      EXPECT_TRUE(std::isfinite(value));
    }
  }
  // Both have known minima. L-BFGS gets close to them despite the kinks, where gradient descent
  // stalls; a memory larger than the number of unknowns (a full BFGS model) gets closer still.
  OptimizerOptions options;
  options.maximumIterations = 500;
  options.gradientTolerance = 0.0;
  const double lassoMinimum = lasso(minimizer, nullptr);
  const Eigen::VectorXd lassoStart = Eigen::VectorXd::Constant(8, 0.7);
  const OptimizerResult r = minimize(lasso, lassoStart, options);
  // Where the search stalls at a kink depends on the trajectory: measured 1.4e-4 (5e-6 when
  // the first quasi-Newton trial after a steepest step was 2 t_steepest instead of 1).
  EXPECT_LT(r.value - lassoMinimum, 3e-4);
  EXPECT_LT((r.x - minimizer).lpNorm<Eigen::Infinity>(), 1e-2);
  // The minimax error of a cubic fit of exp on [−1, 1] is about 5.2e-3 (start: 1.7).
  const OptimizerResult fit = minimize(chebyshev, Eigen::VectorXd::Zero(4), options);
  EXPECT_LT(fit.value, 5.3e-3);
  options.memory = 50;
  const OptimizerResult fullMemory = minimize(lasso, lassoStart, options);
  EXPECT_LT(fullMemory.value - lassoMinimum, 1e-10);
  EXPECT_LT((fullMemory.x - minimizer).lpNorm<Eigen::Infinity>(), 1e-5);
  options.type = OptimizerType::GradientDescent;
  const OptimizerResult descent = minimize(lasso, lassoStart, options);
  const OptimizerResult descentFit = minimize(chebyshev, Eigen::VectorXd::Zero(4), options);
  EXPECT_LT(300.0 * (r.value - lassoMinimum), descent.value - lassoMinimum);
  EXPECT_LT(10.0 * fit.value, descentFit.value);
}

// ---- Line-search invariants --------------------------------------------------------------------

TEST(Optimizer, EveryAcceptedLineSearchStepSatisfiesArmijoAndLBFGSStepsWolfe)
{
  for (OptimizerType type : kLineSearchTypes)
  {
    SCOPED_TRACE(optimizerTypeName(type));
    OptimizerOptions options = optionsFor(type);
    options.maximumIterations = type == OptimizerType::LBFGS ? 100 : 3000;
    options.gradientTolerance = 1e-9;
    Eigen::VectorXd previous = Eigen::Vector2d(-1.2, 1.0);
    Eigen::VectorXd previousGradient;
    double previousValue = rosenbrock(previous, &previousGradient);
    int checkedSteps = 0;
    options.afterIteration = [&](const Eigen::VectorXd& x, double value, int iteration)
    {
      EXPECT_EQ(iteration, checkedSteps + 1);
      Eigen::VectorXd gradient;
      EXPECT_EQ(rosenbrock(x, &gradient), value);
      // s = t d, so c1 t gᵀd = c1 gᵀs and the curvature test is ∇f(x + s)ᵀs ≥ c2 gᵀs.
      const Eigen::VectorXd s = x - previous;
      const double slack = 1e-12 * (1.0 + std::abs(previousValue));
      EXPECT_LT(previousGradient.dot(s), 0.0);
      EXPECT_LE(value, previousValue + options.armijoConstant * previousGradient.dot(s) + slack);
      if (type == OptimizerType::LBFGS)
      {
        EXPECT_GE(gradient.dot(s), options.curvatureConstant * previousGradient.dot(s) - slack);
      }
      previous = x;
      previousGradient = gradient;
      previousValue = value;
      ++checkedSteps;
      return false;
    };
    const OptimizerResult r = minimize(rosenbrock, Eigen::Vector2d(-1.2, 1.0), options);
    EXPECT_EQ(r.lineSearchFailures, 0);
    EXPECT_EQ(checkedSteps, r.iterations);
    EXPECT_GT(checkedSteps, 10);
  }
}

TEST(Optimizer, CountsEveryObjectiveCall)
{
  for (OptimizerType type : kAllTypes)
  {
    SCOPED_TRACE(optimizerTypeName(type));
    int calls = 0;
    const Objective counted = [&calls](const Eigen::VectorXd& x, Eigen::VectorXd* g)
    {
      ++calls;
      return rosenbrock(x, g);
    };
    OptimizerOptions options = optionsFor(type);
    options.maximumIterations = 200;
    const OptimizerResult r = minimize(counted, Eigen::Vector2d(-1.2, 1.0), options);
    EXPECT_EQ(r.evaluations, calls);
    EXPECT_GE(r.evaluations, r.iterations + 1);
  }
}

TEST(Optimizer, FailedLineSearchWithoutDescentRollsBackToTheStart)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  const Objective lying = withNegatedGradient(f);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(10, 0.3);
  for (OptimizerType type : kLineSearchTypes)
  {
    SCOPED_TRACE(optimizerTypeName(type));
    OptimizerOptions options = optionsFor(type);
    options.maximumTrials = 12;
    const OptimizerResult r = minimize(lying, x0, options);
    EXPECT_EQ(r.stopReason, StopReason::LineSearchFailed);
    EXPECT_EQ(r.x, x0); // no trial point is kept
    EXPECT_EQ(r.value, f(x0, nullptr));
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.lineSearchFailures, 1);
    EXPECT_EQ(r.evaluations, 1 + options.maximumTrials);
    EXPECT_EQ(r.valueHistory.size(), 1u);
    EXPECT_TRUE(std::isfinite(r.value));
    EXPECT_TRUE(std::isfinite(r.finalGradientNorm));
  }
}

TEST(LBFGS, FailedSearchResetsTheMemoryRetriesSteepestDescentThenStopsAtTheLastIterate)
{
  // The gradient turns wrong (negated) after the third accepted step, when the memory holds pairs:
  // the quasi-Newton search fails, the memory is reset, steepest descent fails too, and the run
  // stops at the last accepted iterate.
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  bool lie = false;
  const Objective turning = [&f, &lie](const Eigen::VectorXd& x, Eigen::VectorXd* g)
  {
    const double value = f(x, g);
    if (g && lie)
    {
      *g = -*g;
    }
    return value;
  };
  Eigen::VectorXd lastIterate;
  double lastValue = 0.0;
  OptimizerOptions options;
  options.maximumTrials = 10;
  options.gradientTolerance = 0.0;
  options.afterIteration = [&](const Eigen::VectorXd& x, double value, int iteration)
  {
    lastIterate = x;
    lastValue = value;
    lie = lie || iteration == 3;
    return false;
  };
  const OptimizerResult r = minimize(turning, Eigen::VectorXd::Zero(10), options);
  EXPECT_EQ(r.stopReason, StopReason::LineSearchFailed);
  EXPECT_GE(r.iterations, 3);
  EXPECT_GE(r.lineSearchFailures, 2);
  EXPECT_EQ(r.x, lastIterate);
  EXPECT_EQ(r.value, lastValue);
  EXPECT_EQ(r.value, f(r.x, nullptr));
  expectNonIncreasing(r.valueHistory);
}

TEST(LBFGS, FailedSearchAcceptsTheBestArmijoTrial)
{
  // f(x) = cᵀx is unbounded below: every trial satisfies Armijo and none the curvature test, so
  // every search fails after its trials; each time the lowest (longest) trial is taken — its
  // point recomputed and evaluated once more (the searches keep only its step).
  const Eigen::VectorXd c = Eigen::Vector3d(1.0, -2.0, 0.5);
  int calls = 0;
  std::vector<double> trialValues;
  const Objective linear = [&](const Eigen::VectorXd& x, Eigen::VectorXd* g)
  {
    ++calls;
    if (g)
    {
      *g = c;
    }
    trialValues.push_back(c.dot(x));
    return c.dot(x);
  };
  OptimizerOptions options;
  options.maximumIterations = 3;
  options.maximumTrials = 8;
  const OptimizerResult r = minimize(linear, Eigen::VectorXd::Zero(3), options);
  EXPECT_EQ(r.stopReason, StopReason::MaximumIterations);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_EQ(r.lineSearchFailures, 3);
  const int perSearch = options.maximumTrials + 1; // the trials, then the best one again
  EXPECT_EQ(r.evaluations, 1 + 3 * perSearch);
  EXPECT_EQ(r.evaluations, calls);
  // Each accepted value is the lowest trial of its search, bit for bit.
  for (int k = 1; k <= 3; ++k)
  {
    const int first = 1 + (k - 1) * perSearch;
    double lowest = trialValues[first];
    for (int trial = 0; trial < options.maximumTrials; ++trial)
    {
      lowest = std::min(lowest, trialValues[first + trial]);
    }
    EXPECT_EQ(trialValues[first + options.maximumTrials], lowest);
    EXPECT_EQ(r.valueHistory[k], lowest);
    EXPECT_LT(r.valueHistory[k], r.valueHistory[k - 1]);
  }
  EXPECT_EQ(r.value, c.dot(r.x));
  // After a failure the steepest-descent search starts again at initialStepLength (the step does
  // not collapse or explode from one failure to the next): every search covers the same range.
  const double longestMove = options.initialStepLength * std::pow(2.0, options.maximumTrials - 1);
  EXPECT_NEAR(r.x.lpNorm<Eigen::Infinity>(), 3.0 * longestMove, 1e-9 * longestMove);
}

// OptimizerOptions::afterIteration: the last objective evaluation before each call is at the
// accepted iterate itself, with the gradient — for every optimizer, also after failed searches
// (the flow reuses the energy it computed there for its history).
TEST(Optimizer, AfterIterationFollowsAnEvaluationAtTheIterate)
{
  for (const OptimizerType type :
    { OptimizerType::LBFGS, OptimizerType::GradientDescent, OptimizerType::FixedStep })
  {
    SCOPED_TRACE(static_cast<int>(type));
    Eigen::VectorXd lastPoint;
    bool lastWithGradient = false;
    const Objective rosenbrock = [&](const Eigen::VectorXd& x, Eigen::VectorXd* g)
    {
      lastPoint = x;
      lastWithGradient = g != nullptr;
      const double a = 1.0 - x[0];
      const double b = x[1] - x[0] * x[0];
      if (g)
      {
        *g = Eigen::Vector2d(-2.0 * a - 400.0 * x[0] * b, 200.0 * b);
      }
      return a * a + 100.0 * b * b;
    };
    OptimizerOptions options;
    options.type = type;
    options.maximumIterations = 60;
    options.maximumTrials = 2; // small: some L-BFGS searches fail and take their best trial
    options.gradientTolerance = 0.0;
    int calls = 0;
    options.afterIteration = [&](const Eigen::VectorXd& x, double, int)
    {
      ++calls;
      EXPECT_TRUE(lastWithGradient);
      EXPECT_EQ(x, lastPoint);
      return false;
    };
    const OptimizerResult r = minimize(rosenbrock, Eigen::Vector2d(-1.2, 1.0), options);
    EXPECT_EQ(calls, r.iterations);
    EXPECT_GT(r.iterations, 0);
    if (type == OptimizerType::LBFGS)
    {
      EXPECT_GT(r.lineSearchFailures, 0); // the failure path was exercised
    }
  }
}

TEST(LBFGS, InitialScalingMakesTheMethodScaleFree)
{
  // f = ½ λ |x − x*|²: with H₀ = (sᵀy / yᵀy) I the quasi-Newton step is exact whatever λ is.
  const Eigen::VectorXd center = Eigen::VectorXd::LinSpaced(20, -1.0, 2.0);
  for (double lambda : { 1e-3, 1.0, 1e3 })
  {
    SCOPED_TRACE(lambda);
    const Objective f = [&center, lambda](const Eigen::VectorXd& x, Eigen::VectorXd* g)
    {
      if (g)
      {
        *g = lambda * (x - center);
      }
      return 0.5 * lambda * (x - center).squaredNorm();
    };
    OptimizerOptions options;
    options.gradientTolerance = 1e-10;
    options.maximumIterations = 1000;
    const OptimizerResult r = minimize(f, Eigen::VectorXd::Zero(20), options);
    EXPECT_EQ(r.stopReason, StopReason::GradientTolerance);
    EXPECT_LE(r.iterations, 15);
  }
}

// ---- Fixed step --------------------------------------------------------------------------------

TEST(FixedStep, MovesTheLargestUnknownByStepSizeEvenUphill)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  OptimizerOptions options = optionsFor(OptimizerType::FixedStep);
  options.stepSize = 0.05;
  options.maximumIterations = 400;
  options.gradientTolerance = 0.0;
  options.stagnationTolerance = 0.0;
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(10);
  options.afterIteration = [&](const Eigen::VectorXd& x, double, int)
  {
    EXPECT_NEAR((x - previous).lpNorm<Eigen::Infinity>(), options.stepSize, 1e-14);
    previous = x;
    return false;
  };
  const OptimizerResult r = minimize(f, Eigen::VectorXd::Zero(10), options);
  EXPECT_EQ(r.stopReason, StopReason::MaximumIterations);
  EXPECT_EQ(r.iterations, 400);
  EXPECT_EQ(r.evaluations, 401);
  expectConsistentResult(f, r);
  int increases = 0;
  for (size_t k = 1; k < r.valueHistory.size(); ++k)
  {
    increases += r.valueHistory[k] > r.valueHistory[k - 1] ? 1 : 0;
  }
  EXPECT_GT(increases, 0); // the oscillation around x* is recorded, not hidden
  EXPECT_LT((r.x - minimizer).lpNorm<Eigen::Infinity>(), 0.2);
}

TEST(FixedStep, UndoesAStepToANonFiniteValue)
{
  // f = x² + ... but undefined (NaN) beyond x₀ > 1: fixed steps from x₀ = 0.9 towards the
  // minimizer x₀ = 2 walk into the hole.
  const Objective f = [](const Eigen::VectorXd& x, Eigen::VectorXd* g)
  {
    if (g)
    {
      *g = 2.0 * (x - Eigen::Vector2d(2.0, 0.0));
    }
    return x[0] > 1.0 ? std::nan("") : (x - Eigen::Vector2d(2.0, 0.0)).squaredNorm();
  };
  OptimizerOptions options = optionsFor(OptimizerType::FixedStep);
  options.stepSize = 0.04;
  const OptimizerResult r = minimize(f, Eigen::Vector2d(0.9, 0.0), options);
  EXPECT_EQ(r.stopReason, StopReason::LineSearchFailed);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_NEAR(r.x[0], 0.98, 1e-12);
  EXPECT_EQ(r.value, f(r.x, nullptr));
}

// ---- Stopping rules ----------------------------------------------------------------------------

TEST(Optimizer, AfterIterationInterruptsAtTheCurrentPoint)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  for (OptimizerType type : kAllTypes)
  {
    SCOPED_TRACE(optimizerTypeName(type));
    OptimizerOptions options = optionsFor(type);
    options.maximumIterations = 1000;
    options.gradientTolerance = 0.0;
    Eigen::VectorXd seen;
    double seenValue = 0.0;
    options.afterIteration = [&](const Eigen::VectorXd& x, double value, int iteration)
    {
      seen = x;
      seenValue = value;
      return iteration == 5;
    };
    const OptimizerResult r = minimize(f, Eigen::VectorXd::Zero(10), options);
    EXPECT_EQ(r.stopReason, StopReason::Interrupted);
    EXPECT_EQ(r.iterations, 5);
    EXPECT_EQ(r.x, seen);
    EXPECT_EQ(r.value, seenValue);
    expectConsistentResult(f, r);
  }
}

TEST(Optimizer, ReportsTheLastSteepestDescentMoveForARestart)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  for (OptimizerType type : kAllTypes)
  {
    SCOPED_TRACE(optimizerTypeName(type));
    OptimizerOptions options = optionsFor(type);
    options.gradientTolerance = 0.0;
    std::vector<Eigen::VectorXd> iterates = { Eigen::VectorXd::Zero(10) };
    options.afterIteration = [&](const Eigen::VectorXd& x, double, int)
    {
      iterates.push_back(x);
      return false;
    };
    // One step: LBFGS and GradientDescent start along −g, FixedStep has no line search.
    options.maximumIterations = 1;
    const OptimizerResult first = minimize(f, iterates[0], options);
    ASSERT_EQ(first.iterations, 1);
    const double move = (iterates[1] - iterates[0]).lpNorm<Eigen::Infinity>();
    if (type == OptimizerType::FixedStep)
    {
      EXPECT_EQ(first.steepestStepLength, 0.0);
      continue;
    }
    EXPECT_NEAR(first.steepestStepLength, move, 1e-15 * move);
    // Several steps: GradientDescent reports its last move; LBFGS still its only steepest one.
    iterates.resize(1);
    options.maximumIterations = 4;
    const OptimizerResult four = minimize(f, iterates[0], options);
    ASSERT_EQ(four.iterations, 4);
    const double expected = type == OptimizerType::GradientDescent
      ? (iterates[4] - iterates[3]).lpNorm<Eigen::Infinity>()
      : move;
    EXPECT_NEAR(four.steepestStepLength, expected, 1e-15 * expected);
    // Restarted with it as initialStepLength, the first line search needs one trial: the initial
    // evaluation plus one.
    if (type == OptimizerType::LBFGS)
    {
      options.maximumIterations = 1;
      options.initialStepLength = first.steepestStepLength;
      options.afterIteration = nullptr;
      const OptimizerResult restarted = minimize(f, iterates[0], options);
      EXPECT_EQ(restarted.evaluations, 2);
      EXPECT_TRUE(restarted.x.isApprox(first.x, 1e-14));
    }
  }
}

TEST(Optimizer, AbsoluteGradientThresholdReplacesTheRelativeTolerance)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  for (OptimizerType type : kLineSearchTypes)
  {
    SCOPED_TRACE(optimizerTypeName(type));
    OptimizerOptions options = optionsFor(type);
    options.maximumIterations = 5000;
    options.stagnationTolerance = 0.0;
    options.gradientTolerance = 0.5; // would stop almost at once; ignored below
    const OptimizerResult relative = minimize(f, Eigen::VectorXd::Zero(10), options);
    options.gradientThreshold = 1e-6;
    const OptimizerResult absolute = minimize(f, Eigen::VectorXd::Zero(10), options);
    EXPECT_EQ(relative.stopReason, StopReason::GradientTolerance);
    EXPECT_EQ(absolute.stopReason, StopReason::GradientTolerance);
    EXPECT_GT(relative.finalGradientNorm, 1e-3);
    EXPECT_LE(absolute.finalGradientNorm, 1e-6);
    EXPECT_GT(absolute.iterations, relative.iterations);
    // A threshold above the start's gradient norm stops before any step.
    options.gradientThreshold = 2.0 * relative.initialGradientNorm;
    EXPECT_EQ(minimize(f, Eigen::VectorXd::Zero(10), options).iterations, 0);
  }
}

TEST(Optimizer, StopsOnStagnationOverTheWindow)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  OptimizerOptions options = optionsFor(OptimizerType::GradientDescent);
  options.maximumIterations = 100000;
  options.gradientTolerance = 0.0;
  options.stagnationTolerance = 1e-6;
  options.stagnationWindow = 10;
  const OptimizerResult r = minimize(f, Eigen::VectorXd::Zero(10), options);
  ASSERT_EQ(r.stopReason, StopReason::Stagnation);
  const std::vector<double>& h = r.valueHistory;
  const int w = options.stagnationWindow;
  const auto stagnant = [&](int k) { return h[k - w] - h[k] <= 1e-6 * std::abs(h[k - w]); };
  ASSERT_GE(r.iterations, w);
  EXPECT_TRUE(stagnant(r.iterations));
  for (int k = w; k < r.iterations; ++k)
  {
    EXPECT_FALSE(stagnant(k)) << "stagnant already at step " << k;
  }
  // A zero tolerance disables the test.
  options.stagnationTolerance = 0.0;
  options.maximumIterations = 300;
  EXPECT_EQ(
    minimize(f, Eigen::VectorXd::Zero(10), options).stopReason, StopReason::MaximumIterations);
}

TEST(Optimizer, AbortThroughProgressKeepsAnEvaluatedPoint)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  for (OptimizerType type : kAllTypes)
  {
    SCOPED_TRACE(optimizerTypeName(type));
    int polls = 0;
    std::vector<double> fractions;
    Progress progress;
    progress.shouldAbort = [&polls]() { return ++polls > 4; };
    progress.report = [&fractions](double fraction) { fractions.push_back(fraction); };
    OptimizerOptions options = optionsFor(type);
    options.maximumIterations = 1000;
    options.gradientTolerance = 0.0;
    const OptimizerResult r = minimize(f, Eigen::VectorXd::Zero(10), options, progress);
    EXPECT_EQ(r.stopReason, StopReason::Aborted);
    EXPECT_EQ(r.iterations, 4);
    EXPECT_EQ(polls, 5); // once per iteration
    expectConsistentResult(f, r);
    EXPECT_LT(r.value, r.valueHistory.front());
    ASSERT_EQ(fractions.size(), 6u);
    EXPECT_DOUBLE_EQ(fractions[4], 4.0 / 1000.0);
    EXPECT_EQ(fractions.back(), 1.0);
  }
}

TEST(Optimizer, ZeroIterationsEvaluatesOnly)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(10, 0.5);
  for (OptimizerType type : kAllTypes)
  {
    SCOPED_TRACE(optimizerTypeName(type));
    OptimizerOptions options = optionsFor(type);
    options.maximumIterations = 0;
    const OptimizerResult r = minimize(f, x0, options);
    EXPECT_EQ(r.stopReason, StopReason::MaximumIterations);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.evaluations, 1);
    EXPECT_EQ(r.x, x0);
    EXPECT_EQ(r.valueHistory, std::vector<double>{ f(x0, nullptr) });
    EXPECT_EQ(r.initialGradientNorm, r.finalGradientNorm);
  }
}

TEST(Optimizer, StationaryStartStopsOnTheGradientTest)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  for (OptimizerType type : kAllTypes)
  {
    OptimizerOptions options = optionsFor(type);
    options.gradientTolerance = 0.0;
    const OptimizerResult r = minimize(f, minimizer, options);
    EXPECT_EQ(r.stopReason, StopReason::GradientTolerance);
    EXPECT_EQ(r.evaluations, 1);
  }
}

TEST(Optimizer, ReportsNonFiniteStart)
{
  const Objective infiniteGradient = [](const Eigen::VectorXd&, Eigen::VectorXd* g)
  {
    if (g)
    {
      g->setConstant(2, std::numeric_limits<double>::infinity());
    }
    return 1.0;
  };
  for (OptimizerType type : kAllTypes)
  {
    const OptimizerResult r =
      minimize(infiniteGradient, Eigen::VectorXd::Zero(2), optionsFor(type));
    EXPECT_EQ(r.stopReason, StopReason::NonFiniteStart);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.x, Eigen::VectorXd::Zero(2));
  }
}

TEST(Optimizer, RejectsOptionsOutsideTheirRange)
{
  Eigen::VectorXd minimizer;
  const Objective f = convexQuadratic(minimizer);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(10);
  EXPECT_THROW(minimize(Objective(), x0, OptimizerOptions()), InvalidInputError);
  OptimizerOptions options;
  options.memory = 0;
  EXPECT_THROW(minimize(f, x0, options), InvalidInputError);
  options = OptimizerOptions();
  options.curvatureConstant = options.armijoConstant;
  EXPECT_THROW(minimize(f, x0, options), InvalidInputError);
  options = optionsFor(OptimizerType::GradientDescent);
  options.maximumTrials = 0;
  EXPECT_THROW(minimize(f, x0, options), InvalidInputError);
  options = optionsFor(OptimizerType::GradientDescent);
  options.initialStepLength = 0.0;
  EXPECT_THROW(minimize(f, x0, options), InvalidInputError);
  options = optionsFor(OptimizerType::FixedStep);
  options.stepSize = -1.0;
  EXPECT_THROW(minimize(f, x0, options), InvalidInputError);
  options = optionsFor(static_cast<OptimizerType>(9));
  EXPECT_THROW(minimize(f, x0, options), InvalidInputError);
  // Options of the other methods are not checked: FixedStep ignores the line-search constants.
  options = optionsFor(OptimizerType::FixedStep);
  options.memory = 0;
  options.maximumTrials = 0;
  EXPECT_NO_THROW(minimize(f, x0, options));
}

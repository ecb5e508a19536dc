#include "developability/Optimizer.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace developability;

namespace
{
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
} // namespace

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
  for (size_t k = 1; k < r.valueHistory.size(); ++k)
  {
    EXPECT_LE(r.valueHistory[k], r.valueHistory[k - 1]); // monotone (Armijo)
  }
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

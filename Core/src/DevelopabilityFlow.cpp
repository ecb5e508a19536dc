#include "developability/DevelopabilityFlow.h"

#include "developability/CovarianceEnergy.h"
#include "developability/Errors.h"
#include "developability/HalfedgeMesh.h"
#include "developability/MeshGeometry.h"

namespace developability
{
namespace
{

/// Centre and scale of the map x ↦ (x − centre) / scale to a unit bounding-box diagonal.
struct Normalization
{
  Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
  double scale = 1.0;
};

Normalization unitDiagonalNormalization(const Eigen::MatrixX3d& vertices)
{
  Normalization n;
  if (vertices.rows() == 0)
  {
    return n;
  }
  const Eigen::RowVector3d lo = vertices.colwise().minCoeff();
  const Eigen::RowVector3d hi = vertices.colwise().maxCoeff();
  n.centre = 0.5 * (lo + hi);
  const double diagonal = (hi - lo).norm();
  n.scale = diagonal > 0.0 ? diagonal : 1.0;
  return n;
}

} // namespace

DevelopabilityFlowResult runDevelopabilityFlow(
  const TriangleMesh& input, const DevelopabilityFlowOptions& options, const Progress& progress)
{
  if (!isEnergyTypeImplemented(options.energyType))
  {
    throw InvalidInputError(
      "unknown energy type " + std::to_string(static_cast<int>(options.energyType)));
  }
  DevelopabilityFlowResult result;
  result.mesh = input;
  if (input.empty())
  {
    result.vertexEnergy = Eigen::VectorXd::Zero(input.numberOfVertices());
    result.gaussianCurvature = Eigen::VectorXd::Zero(input.numberOfVertices());
    result.rulingDirection = Eigen::MatrixX3d::Zero(input.numberOfVertices(), 3);
    return result;
  }
  requireValidTriangleMesh(input);

  // Connectivity is fixed during this flow (remeshing comes with a later issue).
  const HalfedgeMesh connectivity(input.faces, input.numberOfVertices());
  const VertexStars stars = buildVertexStars(connectivity);
  const std::unique_ptr<DevelopabilityEnergy> energy =
    createEnergy(options.energyType, input.faces, stars);

  if (options.maximumIterations > 0)
  {
    // Optimize on normalized coordinates x = (f − c)/s, stored row-major as one vector.
    const Normalization normalization = unitDiagonalNormalization(input.vertices);
    const Index nV = input.numberOfVertices();
    Eigen::MatrixX3d positions =
      (input.vertices.rowwise() - normalization.centre) / normalization.scale;
    Eigen::MatrixX3d gradientMatrix(nV, 3);
    const Objective objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd* gradient)
    {
      positions = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
        x.data(), nV, 3);
      const double value =
        energy->evaluate(positions, gradient ? &gradientMatrix : nullptr, nullptr);
      if (gradient)
      {
        gradient->resize(3 * nV);
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
          gradient->data(), nV, 3) = gradientMatrix;
      }
      return value;
    };
    Eigen::VectorXd x0(3 * nV);
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(x0.data(), nV, 3) =
      positions;

    GradientDescentOptions descent;
    descent.maximumIterations = options.maximumIterations;
    descent.gradientTolerance = options.gradientTolerance;
    const OptimizerResult optimum = minimizeByGradientDescent(objective, x0, descent, progress);

    const Eigen::MatrixX3d best =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
        optimum.x.data(), nV, 3);
    result.mesh.vertices = (best * normalization.scale).rowwise() + normalization.centre;
    result.energyHistory = optimum.valueHistory;
    result.iterations = optimum.iterations;
    result.evaluations = optimum.evaluations;
    result.stopReason = optimum.stopReason;
    result.converged = optimum.stopReason == StopReason::GradientTolerance;
    result.aborted = optimum.stopReason == StopReason::Aborted;
  }

  // Outputs on the final mesh in the input's coordinates (the energies are scale invariant).
  result.totalEnergy = energy->evaluate(result.mesh.vertices, nullptr, &result.vertexEnergy);
  ++result.evaluations;
  if (options.maximumIterations <= 0)
  {
    result.energyHistory = { result.totalEnergy };
    result.converged = false;
  }
  else if (!result.energyHistory.empty())
  {
    // Report the history in the same (scale-free) energy; replace the last value by the exact
    // value on the mapped-back mesh so history and TotalEnergy agree to the last digit.
    result.energyHistory.back() = result.totalEnergy;
  }
  result.gaussianCurvature =
    computeAngleDefects(computeFaceGeometry(result.mesh.vertices, result.mesh.faces), stars);
  result.rulingDirection =
    computeNormalCovariance(result.mesh.vertices, result.mesh.faces, stars).rulingDirection;
  progress.reportFraction(1.0);
  return result;
}

} // namespace developability

#pragma once
/// @file LimitedMemory.h
/// The L-BFGS memory of minimize() (private to Core): the last m pairs s = x_{k+1} − x_k,
/// y = ∇f_{k+1} − ∇f_k and the two-loop recursion over them (Nocedal & Wright, Alg. 7.4).

#include <Eigen/Core>

namespace developability
{

/// The last m pairs (s, y) in a ring buffer of preallocated n × m matrices, and the two-loop
/// recursion d = −H g over them.
class LimitedMemory
{
public:
  /// Room for @p m pairs of vectors of size @p n.
  LimitedMemory(Eigen::Index n, int m)
    : steps(n, m)
    , gradientChanges(n, m)
    , inverseCurvatures(m)
    , coefficients(m)
  {
  }

  /// No pair is stored.
  bool empty() const { return count == 0; }
  /// Forgets every pair.
  void reset() { count = 0; }

  /// Stores the pair of the step @p xOld → @p xNew; skips it (returns false) when sᵀy is not
  /// positive and finite, so that the implied inverse Hessian stays positive definite.
  bool add(const Eigen::VectorXd& xNew, const Eigen::VectorXd& xOld, const Eigen::VectorXd& gNew,
    const Eigen::VectorXd& gOld);

  /// d = −H g by the two-loop recursion. Precondition: !empty().
  void computeDirection(const Eigen::VectorXd& gradient, Eigen::VectorXd& direction);

private:
  Eigen::MatrixXd steps;             ///< s pairs, one column each
  Eigen::MatrixXd gradientChanges;   ///< y pairs, one column each
  Eigen::VectorXd inverseCurvatures; ///< ρ = 1 / sᵀy
  Eigen::VectorXd coefficients;      ///< α of the first loop
  int count = 0;
  int newest = 0;
  double scaling = 1.0;
};

} // namespace developability

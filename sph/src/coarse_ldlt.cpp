// The coarse LDL^T solve (see coarse_ldlt.hpp).

#include "runout/sph/coarse_ldlt.hpp"

#include <cassert>
#include <vector>

namespace runout::sph {

void CoarseLdlt::compute(const Eigen::SparseMatrix<double>& matrix) {
  factor_.compute(matrix);
  if (factor_.info() == Eigen::Success) inverse_diagonal_ = factor_.vectorD().cwiseInverse();
}

void CoarseLdlt::solve_column(const double* b, double* work, double* x) const {
  assert(factor_.info() == Eigen::Success && "CoarseLdlt: solve after a failed factorisation");
  const Eigen::SparseMatrix<double>& lower = factor_.matrixL().nestedExpression();
  const long n = lower.rows();
  const int* column_start = lower.outerIndexPtr();
  const int* row = lower.innerIndexPtr();
  const double* value = lower.valuePtr();
  const int* permutation = factor_.permutationP().indices().data();
  for (long i = 0; i < n; ++i) work[permutation[i]] = b[i];
  // L y = P b, by columns: y_j is final once the columns before it are done. A zero y_j is
  // skipped, as Eigen skips it (subtracting 0 x L could turn a -0 into +0).
  for (long j = 0; j < n; ++j) {
    const double y = work[j];
    if (y == 0.0) continue;
    for (int k = column_start[j]; k < column_start[j + 1]; ++k) work[row[k]] -= value[k] * y;
  }
  for (long j = 0; j < n; ++j) work[j] *= inverse_diagonal_[j];
  // L^T z = D^-1 y, by rows of L^T (the columns of L), last first.
  for (long j = n - 1; j >= 0; --j) {
    double z = work[j];
    for (int k = column_start[j]; k < column_start[j + 1]; ++k) z -= value[k] * work[row[k]];
    work[j] = z;
  }
  for (long i = 0; i < n; ++i) x[i] = work[permutation[i]];
}

void CoarseLdlt::solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const {
  x.resize(b.rows(), b.cols());
  std::vector<double> work(static_cast<std::size_t>(b.rows()));
  for (long c = 0; c < b.cols(); ++c) solve_column(b.col(c).data(), work.data(), x.col(c).data());
}

void CoarseLdlt::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  x.resize(b.rows());
  std::vector<double> work(static_cast<std::size_t>(b.rows()));
  solve_column(b.data(), work.data(), x.data());
}

}  // namespace runout::sph

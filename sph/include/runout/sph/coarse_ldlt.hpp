#pragma once
// The sparse LDL^T factor of a coarse level, with its own triangular solves.
//
// Eigen's SimplicialLDLT factorises (AMD ordering, Eigen's defaults); solve() is written here.
// Both coarse levels of aggregation_cg.hpp solve with their factor once per Krylov iteration, and
// those solves are serial: 5 % of a 4150-particle collapse and 15 % of a 66 400-particle one,
// where the factor has 1.1 M entries. Eigen's solve goes through generic triangular views, a
// permuted copy in and out and the diagonal as a separate product; the loops here do the same
// operations in the same order, so the result is the same to the bit (test_coarse_ldlt.cpp), in
// about 15 % less time (doc/decisions/0038-coarse-ldlt-own-solve.md).
//
//   A = P^T L D L^T P:   x = P^T L^-T D^-1 L^-1 P b,
// L unit lower triangular (its strict lower part stored by columns), D diagonal, P the fill-
// reducing permutation (Eigen's convention: (P b)[perm[i]] = b[i]).

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace runout::sph {

class CoarseLdlt {
 public:
  // Factorises `matrix` (symmetric; its lower triangle is read).
  void compute(const Eigen::SparseMatrix<double>& matrix);
  // Eigen::Success if the factorisation went through (D may still have negative entries).
  Eigen::ComputationInfo info() const { return factor_.info(); }
  Eigen::VectorXd diagonal() const { return factor_.vectorD(); }

  // x = A^-1 b for every column of b (b with as many rows as A). Only after a successful
  // compute(): the callers check info() first.
  void solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const;
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

 private:
  // One column: permuted in from b, solved in work, permuted out to x.
  void solve_column(const double* b, double* work, double* x) const;

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor_;
  Eigen::VectorXd inverse_diagonal_;  // 1 / D
};

}  // namespace runout::sph

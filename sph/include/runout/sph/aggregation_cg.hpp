#pragma once
// Conjugate gradients with a two-level preconditioner built from plain aggregation, for the SPD
// sparse systems of the ISPH step (the PPE of eq. 18 and the implicit viscous step of
// doc/numerics.md §1.11 option c): additive for the PPE, multiplicative by default for the
// viscous step (coarse_correction.hpp).
//
// CG: Hestenes & Stiefel 1952 (J. Res. NBS 49); preconditioned form of Saad 2003, "Iterative
// Methods for Sparse Linear Systems", 2nd ed., Algorithm 9.1. Several right-hand sides (the two
// velocity components of the viscous step share one matrix) run as independent CG recurrences
// that share each sparse product, so the matrix is read once per iteration for all of them.
//
// Preconditioner (Saad 2003 §14.3; coarse space of Nicolaides 1987, SIAM J. Numer. Anal. 24;
// aggregates as in phase 1–2 of Vaněk, Mandel & Brezina 1996, Computing 56, unsmoothed):
//   M^-1 = D^-1 + P A_c^-1 P^T,   A_c = P^T A P,
// D = diag(A); P (n x n_c) is 0/1, one column per aggregate; an aggregate is a node with all of
// its graph neighbours (pass 1), the leftovers join a neighbouring aggregate (pass 2). A_c is SPD
// when A is and is factorised by a sparse LDL^T. Jacobi alone needs O(L/dx) iterations on these
// graph Laplacians (L the extent of the stiff region); the coarse space removes the smooth error
// modes that make it slow (measured: doc/numerics.md §1.5).
//
// Stopping rule as Eigen's ConjugateGradient: ||b - A x||_2 <= rtol ||b||_2 per right-hand side.

#include <Eigen/SparseCore>
#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "runout/sph/coarse_correction.hpp"

namespace runout::sph {

using RowMajorSparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;

enum class CgPreconditioner { jacobi, two_level_aggregation };

struct CgReport {
  long iterations = 0;  // summed over the right-hand sides
  double error = 0.0;   // largest relative residual reached
  bool success = true;
  long coarse_size = 0;       // aggregates (0 for Jacobi)
  bool fallback = false;      // solve_block: CG met non-positive curvature and BiCGSTAB finished
  bool coarse_built = false;  // solve_block: the coupled coarse level was built for this system
};

// Solves A X = B for the columns of B; X holds the initial guess on entry. A must be symmetric
// positive definite with both triangles stored (it is read as given).
CgReport solve_spd(const RowMajorSparse& matrix, const Eigen::MatrixXd& rhs,
                   Eigen::MatrixXd& solution, double rtol, long max_iterations,
                   CgPreconditioner preconditioner = CgPreconditioner::two_level_aggregation);

// Solves A x = b for a general (non-symmetric) A with a positive diagonal (the axisymmetric PPE
// and viscous step, whose axis-ghost couplings break the symmetry: axisymmetric.hpp) by
// BiCGSTAB (van der Vorst 1992) with the same two-level preconditioner, the coarse A_c factorised
// by sparse LU; x holds the initial guess on entry. Stopping rule as solve_spd; `iterations`
// counts BiCGSTAB iterations (two products each).
CgReport solve_general(const RowMajorSparse& matrix, const Eigen::VectorXd& rhs,
                       Eigen::VectorXd& solution, double rtol, long max_iterations);

// The coupled two-component system of the viscous step with the full deviatoric stress
// (transpose_stress.hpp):  [A_x X_0, A_z X_1] + C(X) = B  for X = [X_0 | X_1] (n x 2, the x or r
// and the y or z components), A_x and A_z sparse (matrix_x nullptr: A_z for both), C a linear
// operator that couples the components (`coupling` adds C(X) to its second argument).
// Symmetric systems (`symmetric`, the planar step) use CG with the inner product summed over both
// columns, and fall back to BiCGSTAB from the current iterate if a search direction meets
// non-positive curvature (C is symmetric but only the sum is positive definite, in the
// continuum); the others use BiCGSTAB. Stopping rule: ||B - A X||_F <= rtol ||B||_F.
//
// Preconditioner without `coarse_space`: the two-level M of each diagonal block, one per column;
// it does not see C. With it (the viscous step), the coupled two-level preconditioner, in the
// additive form
//   M2^-1 = D2^-1 + P2 (P2^T K P2)^-1 P2^T,   K = blockdiag(A_x, A_z) + C,
// or, by default, that coarse correction between two Jacobi sweeps (coarse_correction.hpp),
// D2 = blockdiag(diag A_x, diag A_z) (C's self-coupling of a particle is zero, planar: (T v)_x
// depends on v_y alone and the 2 x 2 diagonal block of T at a particle cancels pair by pair),
// and P2 the CoarseBasis below: on the aggregates of A_z, the constants of both components and the
// rotation and dilatation of each aggregate. Those two are the linear fields with D' = 0, the
// near-null space of div(2 eta D') where eta is large (a static zone moves rigidly), which the
// piecewise constants of each component cannot represent: the coarse space of smoothed
// aggregation for elasticity, whose near-null space is the rigid-body modes (Vaněk, Mandel &
// Brezina 1996, Computing 56; Saad 2003 §14.3 for the two-level additive form), here
// unsmoothed. The coarse image of C is `coarse_space->coupling` (TransposeStress::coarse_image);
// P2^T K P2 is factorised by LDL^T (symmetric; used only if positive definite, otherwise the
// per-column preconditioner) or LU. Measured on Group A a = 0.6 (doc/numerics.md §1.11): 91 -> 34
// block iterations a step at dx = 1 mm, 50 -> 31 at 2 mm; constants alone in P2 (with C) give 49,
// constants with the rotation or the dilatation alone 51: both are needed.
using BlockOperator = std::function<void(const Eigen::MatrixXd&, Eigen::MatrixXd&)>;
// The coarse space P2 of the coupled preconditioner (above): every node in one aggregate J, whose
// basis functions are columns first[J] .. first[J + 1] of P2 (2n x N: rows [0, n) the x or r,
// [n, 2n) the y or z component): the constants (1, 0) and (0, 1) and, for an aggregate of at
// least two distinct positions, the rotation (-y', x') and the dilatation (x', y') about its
// centroid, scaled by its rms radius. `value[i]` holds the (x, y) values at node i of its
// aggregate's basis functions, in that order. The members of aggregate J are
// member[member_first[J] .. member_first[J + 1]), in ascending order.
struct CoarseBasis {
  std::vector<int> aggregate;
  std::vector<long> first;
  std::vector<std::array<double, 8>> value;
  std::vector<std::size_t> member_first, member;
  int aggregates() const { return static_cast<int>(first.size()) - 1; }
  long columns() const { return first.back(); }
  int modes(int j) const { return static_cast<int>(first[j + 1] - first[j]); }
  Eigen::SparseMatrix<double> prolongation() const;  // P2
};
// That basis on the aggregates of `matrix` (solve_spd's aggregation); without positions (n x 2),
// the constants only.
CoarseBasis coupled_coarse_basis(const RowMajorSparse& matrix, const Eigen::MatrixXd* positions);
// A coarse matrix P2^T K P2 by aggregate blocks: rows[I] lists the blocks (J, value) with the entry
// (first[I] + m, first[J] + m') at value[4 m + m'].
struct CoarseBlock {
  int aggregate = 0;
  std::array<double, 16> value{};
};
using CoarseBlocks = std::vector<std::vector<CoarseBlock>>;
// The block (i, j), appended (zero) if absent.
std::array<double, 16>& coarse_block(CoarseBlocks& blocks, int i, int j);
Eigen::SparseMatrix<double> coarse_matrix(const CoarseBasis& basis, const CoarseBlocks& blocks);
// Adds the coarse image P2^T C P2 of the coupling C to the blocks.
using CoarseCoupling = std::function<void(const CoarseBasis&, CoarseBlocks&)>;
// A coarse level of the coupled preconditioner (P2 and the factorised P2^T K P2), built by
// solve_block for one system and usable for the next ones of the same size: a preconditioner
// need not be built from the matrix it preconditions, only be SPD (or, for BiCGSTAB, invertible),
// and the rows of D2^-1 are always the current matrix's. The viscous step keeps one over a few
// steps (doc/decisions/0036-viscous-coarse-level-kept-over-steps.md).
class CoupledCoarseLevel;
struct CoupledCoarseSpace {
  const Eigen::MatrixXd* positions = nullptr;  // n x 2
  CoarseCoupling coupling;
  // Additive or multiplicative use of the level (coarse_correction.hpp).
  CoarseCorrection correction = CoarseCorrection::multiplicative;
  // With `kept`: solve_block uses *kept when it holds a level for this number of rows and this
  // symmetry, and otherwise builds one from the current system and stores it there (or nullptr,
  // if it is not usable: the per-component preconditioner is then built every time).
  std::shared_ptr<const CoupledCoarseLevel>* kept = nullptr;
};
CgReport solve_block(const RowMajorSparse* matrix_x, const RowMajorSparse& matrix_z,
                     const BlockOperator& coupling, bool symmetric, const Eigen::MatrixXd& rhs,
                     Eigen::MatrixXd& solution, double rtol, long max_iterations,
                     const CoupledCoarseSpace* coarse_space = nullptr);

// z = M2^-1 r, the preconditioner solve_block builds for this system (a test of its symmetry and
// definiteness; not used by the solvers). Like solve_block, it uses the level kept in
// `coarse_space` if one fits, and otherwise builds one and stores it there.
void apply_block_preconditioner(const RowMajorSparse* matrix_x, const RowMajorSparse& matrix_z,
                                const BlockOperator& coupling, bool symmetric,
                                const CoupledCoarseSpace& coarse_space, const Eigen::MatrixXd& r,
                                Eigen::MatrixXd& z);

// P2^T C P2 by probing: C applied to every basis function (N products of C; a reference for
// tests, too slow for a step).
CoarseCoupling probed_coarse_coupling(const BlockOperator& coupling, long rows);

}  // namespace runout::sph

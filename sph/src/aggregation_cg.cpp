// Two-level aggregation CG (see aggregation_cg.hpp).

#include "runout/sph/aggregation_cg.hpp"

#include <omp.h>

#include <Eigen/SparseLU>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <vector>

#include "runout/sph/coarse_ldlt.hpp"

namespace runout::sph {

namespace {

// Aggregate index of every node (Vaněk, Mandel & Brezina 1996, phases 1–2, all couplings strong).
std::vector<int> aggregate_nodes(const RowMajorSparse& matrix, int& count) {
  const int n = static_cast<int>(matrix.rows());
  std::vector<int> aggregate(static_cast<std::size_t>(n), -1);
  count = 0;
  // Pass 1: a node whose neighbours are all free seeds an aggregate with them.
  for (int i = 0; i < n; ++i) {
    if (aggregate[static_cast<std::size_t>(i)] >= 0) continue;
    bool free = true;
    for (RowMajorSparse::InnerIterator it(matrix, i); it; ++it)
      if (aggregate[static_cast<std::size_t>(it.col())] >= 0) {
        free = false;
        break;
      }
    if (!free) continue;
    for (RowMajorSparse::InnerIterator it(matrix, i); it; ++it)
      aggregate[static_cast<std::size_t>(it.col())] = count;
    aggregate[static_cast<std::size_t>(i)] = count++;
  }
  // Pass 2: leftovers join the aggregate of their strongest aggregated neighbour (pass-1 labels).
  std::vector<int> joined(aggregate);
  for (int i = 0; i < n; ++i) {
    if (aggregate[static_cast<std::size_t>(i)] >= 0) continue;
    double strongest = -1.0;
    for (RowMajorSparse::InnerIterator it(matrix, i); it; ++it) {
      const int j = static_cast<int>(it.col());
      if (j == i || aggregate[static_cast<std::size_t>(j)] < 0) continue;
      if (std::abs(it.value()) > strongest) {
        strongest = std::abs(it.value());
        joined[static_cast<std::size_t>(i)] = aggregate[static_cast<std::size_t>(j)];
      }
    }
    if (joined[static_cast<std::size_t>(i)] < 0)
      joined[static_cast<std::size_t>(i)] = count++;  // isolated
  }
  return joined;
}

// y = A x for one column of n values.
void multiply_column(const RowMajorSparse& matrix, const double* x, double* y) {
  const long n = matrix.rows();
  const int* outer = matrix.outerIndexPtr();
  const int* inner = matrix.innerIndexPtr();
  const double* value = matrix.valuePtr();
#pragma omp parallel for schedule(static) if (n > 2000)
  for (long i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) s += value[k] * x[inner[k]];
    y[i] = s;
  }
}

// product = A X for all columns at once: each row of A is read once (Eigen's sparse * dense
// product loops over the columns outside the rows). Rows in parallel; each row sums in a fixed
// order, so the result does not depend on the number of threads.
void multiply(const RowMajorSparse& matrix, const Eigen::MatrixXd& x, Eigen::MatrixXd& product) {
  const long n = matrix.rows();
  const long columns = x.cols();
  const int* outer = matrix.outerIndexPtr();
  const int* inner = matrix.innerIndexPtr();
  const double* value = matrix.valuePtr();
  const double* x0 = x.data();
  double* y0 = product.data();
  if (columns == 2) {
    const double* x1 = x0 + n;
    double* y1 = y0 + n;
#pragma omp parallel for schedule(static) if (n > 2000)
    for (long i = 0; i < n; ++i) {
      double s0 = 0.0, s1 = 0.0;
      for (int k = outer[i]; k < outer[i + 1]; ++k) {
        s0 += value[k] * x0[inner[k]];
        s1 += value[k] * x1[inner[k]];
      }
      y0[i] = s0;
      y1[i] = s1;
    }
    return;
  }
  for (long c = 0; c < columns; ++c) multiply_column(matrix, x0 + c * n, y0 + c * n);
}

// The members of every aggregate J of `aggregate` (count aggregates), member[first[J] ..
// first[J + 1]) in ascending order: a counting sort.
void list_members(const std::vector<int>& aggregate, int count, std::vector<std::size_t>& first,
                  std::vector<std::size_t>& member) {
  const std::size_t n = aggregate.size(), nc = static_cast<std::size_t>(count);
  first.assign(nc + 1, 0);
  member.resize(n);
  for (std::size_t i = 0; i < n; ++i) ++first[static_cast<std::size_t>(aggregate[i]) + 1];
  for (std::size_t j = 0; j < nc; ++j) first[j + 1] += first[j];
  std::vector<std::size_t> fill(first.begin(), first.end() - 1);
  for (std::size_t i = 0; i < n; ++i) member[fill[static_cast<std::size_t>(aggregate[i])]++] = i;
}

// Adds the entries of A_c = P^T A P to `entries`:
// (A_c)_IJ = sum over i in I, j in J of a_ij, summed row by row of A_c (members of I listed by a
// counting sort) into a dense accumulator.
// The rows of A_c in parallel: each thread sums a contiguous range of rows into its own list,
// and the lists are appended in row order, so `entries` is the serial list, entry for entry.
void galerkin_entries(const RowMajorSparse& matrix, const std::vector<int>& aggregate, int count,
                      std::vector<Eigen::Triplet<double>>& entries) {
  const std::size_t nc = static_cast<std::size_t>(count);
  std::vector<std::size_t> first, member;
  list_members(aggregate, count, first, member);
  std::vector<std::vector<Eigen::Triplet<double>>> thread_entries;
#pragma omp parallel if (matrix.rows() > 2000)
  {
#pragma omp single
    thread_entries.resize(static_cast<std::size_t>(omp_get_num_threads()));
    std::vector<Eigen::Triplet<double>>& own =
        thread_entries[static_cast<std::size_t>(omp_get_thread_num())];
    std::vector<double> accumulator(nc, 0.0);
    std::vector<int> touched;
    std::vector<char> seen(nc, 0);
#pragma omp for schedule(static)
    for (long row = 0; row < static_cast<long>(nc); ++row) {
      const std::size_t c = static_cast<std::size_t>(row);
      for (std::size_t k = first[c]; k < first[c + 1]; ++k)
        for (RowMajorSparse::InnerIterator it(matrix, static_cast<long>(member[k])); it; ++it) {
          const int col = aggregate[static_cast<std::size_t>(it.col())];
          if (!seen[static_cast<std::size_t>(col)]) {
            seen[static_cast<std::size_t>(col)] = 1;
            touched.push_back(col);
          }
          accumulator[static_cast<std::size_t>(col)] += it.value();
        }
      for (int col : touched) {
        own.emplace_back(static_cast<int>(c), col, accumulator[static_cast<std::size_t>(col)]);
        accumulator[static_cast<std::size_t>(col)] = 0.0;
        seen[static_cast<std::size_t>(col)] = 0;
      }
      touched.clear();
    }
  }
  for (const auto& own : thread_entries) entries.insert(entries.end(), own.begin(), own.end());
}

// x = A_c^-1 b with either factor of a coarse level.
void solve_coarse(const CoarseLdlt& factor, const Eigen::MatrixXd& b, Eigen::MatrixXd& x) {
  factor.solve(b, x);
}
void solve_coarse(const Eigen::SparseLU<Eigen::SparseMatrix<double>>& factor,
                  const Eigen::MatrixXd& b, Eigen::MatrixXd& x) {
  x = factor.solve(b);
}

// CoarseFactor: LDL^T (coarse_ldlt.hpp) for the SPD systems, SparseLU for the general ones
// (A_c = P^T A P is then as non-symmetric as A).
template <class CoarseFactor>
class TwoLevel {
 public:
  TwoLevel(const RowMajorSparse& matrix, bool coarse)
      : inverse_diagonal_(matrix.diagonal().cwiseInverse()) {
    if (!coarse) return;
    aggregate_ = aggregate_nodes(matrix, coarse_size_);
    std::vector<Eigen::Triplet<double>> entries;
    galerkin_entries(matrix, aggregate_, coarse_size_, entries);
    Eigen::SparseMatrix<double> coarse_matrix(coarse_size_, coarse_size_);
    coarse_matrix.setFromTriplets(entries.begin(), entries.end());
    factor_.compute(coarse_matrix);
    usable_ = factor_.info() == Eigen::Success;
  }

  long coarse_size() const { return usable_ ? coarse_size_ : 0; }

  // z = M^-1 r for every column.
  void apply(const Eigen::MatrixXd& r, Eigen::MatrixXd& z) const {
    z = inverse_diagonal_.asDiagonal() * r;
    if (!usable_) return;
    Eigen::MatrixXd restricted = Eigen::MatrixXd::Zero(coarse_size_, r.cols());
    for (long i = 0; i < r.rows(); ++i)
      restricted.row(aggregate_[static_cast<std::size_t>(i)]) += r.row(i);
    Eigen::MatrixXd correction;
    solve_coarse(factor_, restricted, correction);
    for (long i = 0; i < r.rows(); ++i)
      z.row(i) += correction.row(aggregate_[static_cast<std::size_t>(i)]);
  }

 private:
  Eigen::VectorXd inverse_diagonal_;
  std::vector<int> aggregate_;
  int coarse_size_ = 0;
  CoarseFactor factor_;
  bool usable_ = false;
};

using SymmetricTwoLevel = TwoLevel<CoarseLdlt>;
using GeneralTwoLevel = TwoLevel<Eigen::SparseLU<Eigen::SparseMatrix<double>>>;

}  // namespace

CgReport solve_spd(const RowMajorSparse& matrix, const Eigen::MatrixXd& rhs,
                   Eigen::MatrixXd& solution, double rtol, long max_iterations,
                   CgPreconditioner preconditioner) {
  CgReport report;
  const long columns = rhs.cols();
  const SymmetricTwoLevel m(matrix, preconditioner == CgPreconditioner::two_level_aggregation);
  report.coarse_size = m.coarse_size();

  Eigen::MatrixXd residual(rhs.rows(), columns);
  multiply(matrix, solution, residual);
  residual = rhs - residual;
  std::vector<double> threshold(static_cast<std::size_t>(columns)),
      rz(static_cast<std::size_t>(columns));
  std::vector<char> active(static_cast<std::size_t>(columns), 1);
  long remaining = 0;
  for (long c = 0; c < columns; ++c) {
    const double rhs_norm2 = rhs.col(c).squaredNorm();
    const double residual_norm2 = residual.col(c).squaredNorm();
    threshold[static_cast<std::size_t>(c)] = rtol * rtol * rhs_norm2;
    if (rhs_norm2 == 0.0) {  // as Eigen: the solution of A x = 0 is 0
      solution.col(c).setZero();
      active[static_cast<std::size_t>(c)] = 0;
    } else if (residual_norm2 <= threshold[static_cast<std::size_t>(c)]) {
      active[static_cast<std::size_t>(c)] = 0;
      report.error = std::max(report.error, std::sqrt(residual_norm2 / rhs_norm2));
    } else {
      ++remaining;
    }
  }
  Eigen::MatrixXd z(rhs.rows(), columns), direction(rhs.rows(), columns),
      product(rhs.rows(), columns);
  m.apply(residual, z);
  direction = z;
  for (long c = 0; c < columns; ++c)
    rz[static_cast<std::size_t>(c)] = residual.col(c).dot(z.col(c));

  for (long iteration = 0; remaining > 0 && iteration < max_iterations; ++iteration) {
    multiply(matrix, direction, product);
    for (long c = 0; c < columns; ++c) {
      if (!active[static_cast<std::size_t>(c)]) continue;
      const double alpha = rz[static_cast<std::size_t>(c)] / direction.col(c).dot(product.col(c));
      solution.col(c) += alpha * direction.col(c);
      residual.col(c) -= alpha * product.col(c);
      ++report.iterations;
      const double residual_norm2 = residual.col(c).squaredNorm();
      if (residual_norm2 <= threshold[static_cast<std::size_t>(c)]) {
        active[static_cast<std::size_t>(c)] = 0;
        --remaining;
        report.error = std::max(report.error, std::sqrt(residual_norm2 / rhs.col(c).squaredNorm()));
      }
    }
    if (remaining == 0) break;
    m.apply(residual, z);
    for (long c = 0; c < columns; ++c) {
      if (!active[static_cast<std::size_t>(c)]) continue;
      const double rz_new = residual.col(c).dot(z.col(c));
      const double beta = rz_new / rz[static_cast<std::size_t>(c)];
      rz[static_cast<std::size_t>(c)] = rz_new;
      direction.col(c) = z.col(c) + beta * direction.col(c);
    }
  }
  if (remaining > 0) {
    report.success = false;
    for (long c = 0; c < columns; ++c)
      if (active[static_cast<std::size_t>(c)])
        report.error = std::max(
            report.error, std::sqrt(residual.col(c).squaredNorm() / rhs.col(c).squaredNorm()));
  }
  return report;
}

CgReport solve_general(const RowMajorSparse& matrix, const Eigen::VectorXd& rhs,
                       Eigen::VectorXd& solution, double rtol, long max_iterations) {
  // Right-preconditioned BiCGSTAB (van der Vorst 1992, SIAM J. Sci. Stat. Comput. 13; Saad 2003
  // Algorithm 7.7 with M^-1 applied to the search directions), one iteration = two products.
  CgReport report;
  const long n = rhs.rows();
  const GeneralTwoLevel m(matrix, true);
  report.coarse_size = m.coarse_size();
  const double rhs_norm2 = rhs.squaredNorm();
  if (rhs_norm2 == 0.0) {
    solution.setZero();
    return report;
  }
  const double threshold = rtol * rtol * rhs_norm2;
  Eigen::MatrixXd x = solution, r(n, 1), product(n, 1);
  multiply(matrix, x, product);
  r = rhs - product;
  Eigen::MatrixXd shadow = r, p = Eigen::MatrixXd::Zero(n, 1), v = Eigen::MatrixXd::Zero(n, 1);
  Eigen::MatrixXd y(n, 1), s(n, 1), z(n, 1), t(n, 1);
  double rho = 1.0, alpha = 1.0, omega = 1.0;
  double residual_norm2 = r.squaredNorm();
  for (long iteration = 0; residual_norm2 > threshold && iteration < max_iterations; ++iteration) {
    ++report.iterations;
    double rho_new = shadow.col(0).dot(r.col(0));
    if (std::abs(rho_new) < 1e-30 * rhs_norm2) {  // breakdown: restart with the current residual
      shadow = r;
      p.setZero();
      v.setZero();
      rho = alpha = omega = 1.0;
      rho_new = r.squaredNorm();
    }
    const double beta = (rho_new / rho) * (alpha / omega);
    rho = rho_new;
    p = r + beta * (p - omega * v);
    m.apply(p, y);
    multiply(matrix, y, v);
    alpha = rho / shadow.col(0).dot(v.col(0));
    s = r - alpha * v;
    if (s.squaredNorm() <= threshold) {
      x += alpha * y;
      r = s;
      residual_norm2 = r.squaredNorm();
      break;
    }
    m.apply(s, z);
    multiply(matrix, z, t);
    const double tt = t.squaredNorm();
    omega = tt > 0.0 ? t.col(0).dot(s.col(0)) / tt : 0.0;
    x += alpha * y + omega * z;
    r = s - omega * t;
    residual_norm2 = r.squaredNorm();
    if (!std::isfinite(residual_norm2) || omega == 0.0) break;
  }
  solution = x.col(0);
  report.error = std::sqrt(residual_norm2 / rhs_norm2);
  report.success = std::isfinite(residual_norm2) && residual_norm2 <= threshold;
  return report;
}

Eigen::SparseMatrix<double> CoarseBasis::prolongation() const {
  const long n = static_cast<long>(aggregate.size());
  std::vector<Eigen::Triplet<double>> entries;
  for (long i = 0; i < n; ++i) {
    const int j = aggregate[static_cast<std::size_t>(i)];
    for (int m = 0; m < modes(j); ++m) {
      const auto& v = value[static_cast<std::size_t>(i)];
      if (v[2 * m] != 0.0) entries.emplace_back(i, first[j] + m, v[2 * m]);
      if (v[2 * m + 1] != 0.0) entries.emplace_back(n + i, first[j] + m, v[2 * m + 1]);
    }
  }
  Eigen::SparseMatrix<double> p(2 * n, columns());
  p.setFromTriplets(entries.begin(), entries.end());
  return p;
}

std::array<double, 16>& coarse_block(CoarseBlocks& blocks, int i, int j) {
  std::vector<CoarseBlock>& row = blocks[static_cast<std::size_t>(i)];
  for (CoarseBlock& block : row)
    if (block.aggregate == j) return block.value;
  row.push_back(CoarseBlock{j, {}});
  return row.back().value;
}

Eigen::SparseMatrix<double> coarse_matrix(const CoarseBasis& basis, const CoarseBlocks& blocks) {
  // Row by row in ascending column order (blocks sorted by aggregate), then column-major.
  const long columns = basis.columns();
  Eigen::SparseMatrix<double, Eigen::RowMajor> rows(columns, columns);
  std::size_t nonzeros = 0;
  for (int i = 0; i < basis.aggregates(); ++i)
    for (const CoarseBlock& block : blocks[static_cast<std::size_t>(i)])
      nonzeros += static_cast<std::size_t>(basis.modes(i) * basis.modes(block.aggregate));
  rows.reserve(static_cast<long>(nonzeros));
  std::vector<const CoarseBlock*> sorted;
  for (int i = 0; i < basis.aggregates(); ++i) {
    sorted.clear();
    for (const CoarseBlock& block : blocks[static_cast<std::size_t>(i)]) sorted.push_back(&block);
    std::sort(sorted.begin(), sorted.end(), [](const CoarseBlock* x, const CoarseBlock* y) {
      return x->aggregate < y->aggregate;
    });
    for (int m = 0; m < basis.modes(i); ++m) {
      const long row = basis.first[static_cast<std::size_t>(i)] + m;
      rows.startVec(row);
      for (const CoarseBlock* block : sorted)
        for (int mp = 0; mp < basis.modes(block->aggregate); ++mp)
          rows.insertBack(row, basis.first[static_cast<std::size_t>(block->aggregate)] + mp) =
              block->value[static_cast<std::size_t>(4 * m + mp)];
    }
  }
  rows.finalize();
  return Eigen::SparseMatrix<double>(rows);
}

CoarseCoupling probed_coarse_coupling(const BlockOperator& coupling, long rows) {
  return [coupling, rows](const CoarseBasis& basis, CoarseBlocks& blocks) {
    const Eigen::SparseMatrix<double> prolongation = basis.prolongation();
    const Eigen::SparseMatrix<double> restriction = prolongation.transpose();
    // Aggregate and mode of every coarse column.
    std::vector<int> owner(static_cast<std::size_t>(basis.columns())), mode(owner.size());
    for (int j = 0; j < basis.aggregates(); ++j)
      for (int m = 0; m < basis.modes(j); ++m) {
        owner[static_cast<std::size_t>(basis.first[static_cast<std::size_t>(j)] + m)] = j;
        mode[static_cast<std::size_t>(basis.first[static_cast<std::size_t>(j)] + m)] = m;
      }
    Eigen::MatrixXd fine(rows, 2), image(rows, 2);
    Eigen::VectorXd stacked(2 * rows);
    for (long column = 0; column < basis.columns(); ++column) {
      const Eigen::VectorXd p = prolongation.col(column);
      fine.col(0) = p.head(rows);
      fine.col(1) = p.tail(rows);
      image.setZero();
      coupling(fine, image);
      stacked << image.col(0), image.col(1);
      const Eigen::VectorXd coarse = restriction * stacked;
      for (long row = 0; row < basis.columns(); ++row) {
        if (coarse[row] == 0.0) continue;
        const auto r = static_cast<std::size_t>(row), c = static_cast<std::size_t>(column);
        coarse_block(blocks, owner[r], owner[c])[static_cast<std::size_t>(4 * mode[r] + mode[c])] +=
            coarse[row];
      }
    }
  };
}

CoarseBasis coupled_coarse_basis(const RowMajorSparse& matrix, const Eigen::MatrixXd* positions) {
  CoarseBasis basis;
  int count = 0;
  basis.aggregate = aggregate_nodes(matrix, count);
  list_members(basis.aggregate, count, basis.member_first, basis.member);
  const std::size_t n = basis.aggregate.size(), nc = static_cast<std::size_t>(count);
  std::vector<double> cx(nc, 0.0), cy(nc, 0.0), radius(nc, 0.0);
  std::vector<int> size(nc, 0);
  if (positions) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto j = static_cast<std::size_t>(basis.aggregate[i]);
      cx[j] += (*positions)(static_cast<long>(i), 0);
      cy[j] += (*positions)(static_cast<long>(i), 1);
      ++size[j];
    }
    for (std::size_t j = 0; j < nc; ++j) cx[j] /= size[j], cy[j] /= size[j];
    for (std::size_t i = 0; i < n; ++i) {
      const auto j = static_cast<std::size_t>(basis.aggregate[i]);
      const double dx = (*positions)(static_cast<long>(i), 0) - cx[j];
      const double dy = (*positions)(static_cast<long>(i), 1) - cy[j];
      radius[j] += dx * dx + dy * dy;
    }
    for (std::size_t j = 0; j < nc; ++j) radius[j] = std::sqrt(radius[j] / size[j]);
  }
  basis.first.assign(nc + 1, 0);
  for (std::size_t j = 0; j < nc; ++j)
    basis.first[j + 1] = basis.first[j] + (radius[j] > 0.0 ? 4 : 2);
  basis.value.assign(n, {1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < n; ++i) {
    const auto j = static_cast<std::size_t>(basis.aggregate[i]);
    if (radius[j] == 0.0) continue;
    const double dx = ((*positions)(static_cast<long>(i), 0) - cx[j]) / radius[j];
    const double dy = ((*positions)(static_cast<long>(i), 1) - cy[j]) / radius[j];
    auto& v = basis.value[i];
    v[4] = -dy, v[5] = dx;  // rotation
    v[6] = dx, v[7] = dy;   // dilatation
  }
  return basis;
}

namespace {

// P2^T blockdiag(A_x, A_z) P2 by blocks: per aggregate I and member a, each row of A_x and A_z
// summed against the basis functions per aggregate J of its columns, then against those of a.
CoarseBlocks diagonal_galerkin(const RowMajorSparse& matrix_x, const RowMajorSparse& matrix_z,
                               const CoarseBasis& basis) {
  struct RowSum {
    int aggregate;
    std::array<double, 8> value;  // sum_b a_ab phi_m'(b), x (A_x) and y (A_z) per mode m'
  };
  const std::vector<std::size_t>& first = basis.member_first;
  const std::vector<std::size_t>& member = basis.member;
  CoarseBlocks blocks(static_cast<std::size_t>(basis.aggregates()));
  const int nc = basis.aggregates();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nc; ++i) {
    std::vector<RowSum> sums;
    for (std::size_t k = first[static_cast<std::size_t>(i)];
         k < first[static_cast<std::size_t>(i) + 1]; ++k) {
      const auto a = static_cast<long>(member[k]);
      sums.clear();
      // Component 0 (x), 1 (y) or -1 (both, matrix_x = matrix_z).
      auto add = [&](const RowMajorSparse& matrix, int component) {
        for (RowMajorSparse::InnerIterator it(matrix, a); it; ++it) {
          const auto b = static_cast<std::size_t>(it.col());
          const int j = basis.aggregate[b];
          RowSum* sum = nullptr;
          for (RowSum& s : sums)
            if (s.aggregate == j) sum = &s;
          if (!sum) {
            sums.push_back(RowSum{j, {}});
            sum = &sums.back();
          }
          const auto& phi = basis.value[b];
          for (int mp = 0; mp < basis.modes(j); ++mp)
            for (int c = std::max(component, 0); c <= (component < 0 ? 1 : component); ++c)
              sum->value[static_cast<std::size_t>(2 * mp + c)] +=
                  it.value() * phi[static_cast<std::size_t>(2 * mp + c)];
        }
      };
      if (&matrix_x == &matrix_z) {
        add(matrix_z, -1);  // one matrix for both components
      } else {
        add(matrix_x, 0);
        add(matrix_z, 1);
      }
      const auto& phi = basis.value[static_cast<std::size_t>(a)];
      for (const RowSum& s : sums) {
        std::array<double, 16>& block = coarse_block(blocks, i, s.aggregate);
        for (int m = 0; m < basis.modes(i); ++m)
          for (int mp = 0; mp < basis.modes(s.aggregate); ++mp)
            block[static_cast<std::size_t>(4 * m + mp)] +=
                phi[static_cast<std::size_t>(2 * m)] * s.value[static_cast<std::size_t>(2 * mp)] +
                phi[static_cast<std::size_t>(2 * m + 1)] *
                    s.value[static_cast<std::size_t>(2 * mp + 1)];
      }
    }
  }
  return blocks;
}

}  // namespace

// The coarse level of the coupled preconditioner: A2_c = P2^T (blockdiag(A_x, A_z) + C) P2, the
// aggregates those of A_z (A_x has the same graph), factorised by LDL^T when the system is
// symmetric (usable only if the factor's D is positive: A2_c SPD) and by LU otherwise.
class CoupledCoarseLevel {
 public:
  CoupledCoarseLevel(const RowMajorSparse& matrix_x, const RowMajorSparse& matrix_z,
                     const CoupledCoarseSpace& space, bool symmetric)
      : symmetric_(symmetric) {
    basis_ = coupled_coarse_basis(matrix_z, space.positions);
    CoarseBlocks blocks = diagonal_galerkin(matrix_x, matrix_z, basis_);
    space.coupling(basis_, blocks);
    const Eigen::SparseMatrix<double> coarse = coarse_matrix(basis_, blocks);
    if (symmetric_) {
      ldlt_.compute(coarse);
      usable_ = ldlt_.info() == Eigen::Success && ldlt_.diagonal().minCoeff() > 0.0;
    } else {
      lu_.compute(coarse);
      usable_ = lu_.info() == Eigen::Success;
    }
  }

  bool usable() const { return usable_; }
  long rows() const { return static_cast<long>(basis_.aggregate.size()); }
  bool symmetric() const { return symmetric_; }

  // z += P2 A2_c^-1 P2^T r. The restriction gathers per aggregate over its members in ascending
  // order, as a serial loop over the nodes would sum, so the result does not depend on the
  // number of threads.
  void add_correction(const Eigen::MatrixXd& r, Eigen::MatrixXd& z) const {
    const long n = r.rows();
    const int aggregates = basis_.aggregates();
    Eigen::VectorXd restricted(basis_.columns());
#pragma omp parallel for schedule(static) if (n > 2000)
    for (int j = 0; j < aggregates; ++j) {
      const auto aggregate = static_cast<std::size_t>(j);
      const long column = basis_.first[aggregate];
      for (int m = 0; m < basis_.modes(j); ++m) restricted[column + m] = 0.0;
      for (std::size_t k = basis_.member_first[aggregate]; k < basis_.member_first[aggregate + 1];
           ++k) {
        const std::size_t node = basis_.member[k];
        const auto i = static_cast<long>(node);
        const auto& phi = basis_.value[node];
        for (int m = 0; m < basis_.modes(j); ++m)
          restricted[column + m] += phi[static_cast<std::size_t>(2 * m)] * r(i, 0) +
                                    phi[static_cast<std::size_t>(2 * m + 1)] * r(i, 1);
      }
    }
    Eigen::VectorXd correction;
    if (symmetric_) ldlt_.solve(restricted, correction);
    else correction = lu_.solve(restricted);
#pragma omp parallel for schedule(static) if (n > 2000)
    for (long i = 0; i < n; ++i) {
      const auto node = static_cast<std::size_t>(i);
      const int j = basis_.aggregate[node];
      const auto& phi = basis_.value[node];
      for (int m = 0; m < basis_.modes(j); ++m) {
        const double c = correction[basis_.first[static_cast<std::size_t>(j)] + m];
        z(i, 0) += phi[static_cast<std::size_t>(2 * m)] * c;
        z(i, 1) += phi[static_cast<std::size_t>(2 * m + 1)] * c;
      }
    }
  }

 private:
  bool symmetric_;
  CoarseBasis basis_;
  CoarseLdlt ldlt_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;
  bool usable_ = false;
};

namespace {

// The block-diagonal part and the preconditioner of solve_block.
class BlockSystem {
 public:
  BlockSystem(const RowMajorSparse* matrix_x, const RowMajorSparse& matrix_z,
              const BlockOperator& coupling, bool symmetric, const CoupledCoarseSpace* coarse_space)
      : matrix_x_(matrix_x ? *matrix_x : matrix_z),
        matrix_z_(matrix_z),
        coupling_(coupling),
        shared_(matrix_x == nullptr) {
    if (coarse_space) {
      std::shared_ptr<const CoupledCoarseLevel>* kept = coarse_space->kept;
      if (kept && *kept && (*kept)->rows() == matrix_z.rows() &&
          (*kept)->symmetric() == symmetric) {
        coupled_ = *kept;
      } else {
        coupled_ =
            std::make_shared<CoupledCoarseLevel>(matrix_x_, matrix_z_, *coarse_space, symmetric);
        coarse_built_ = true;
        if (kept) *kept = coupled_->usable() ? coupled_ : nullptr;
      }
      if (coupled_->usable()) {
        multiplicative_ = coarse_space->correction == CoarseCorrection::multiplicative;
        if (multiplicative_) smoothing_residual_.resize(matrix_z.rows(), 2);
        inverse_diagonal_.resize(matrix_z.rows(), 2);
        inverse_diagonal_.col(0) = matrix_x_.diagonal().cwiseInverse();
        inverse_diagonal_.col(1) = matrix_z_.diagonal().cwiseInverse();
        return;
      }
      coupled_.reset();  // not SPD: the per-component preconditioner below
    }
    if (symmetric) {
      symmetric_z_ = std::make_unique<SymmetricTwoLevel>(matrix_z, true);
      if (!shared_) symmetric_x_ = std::make_unique<SymmetricTwoLevel>(matrix_x_, true);
    } else {
      general_z_ = std::make_unique<GeneralTwoLevel>(matrix_z, true);
      if (!shared_) general_x_ = std::make_unique<GeneralTwoLevel>(matrix_x_, true);
    }
  }

  bool coarse_built() const { return coarse_built_; }

  // product = A_d x = [A_x x_0, A_z x_1].
  void multiply_diagonal_blocks(const Eigen::MatrixXd& x, Eigen::MatrixXd& product) const {
    if (shared_) {
      multiply(matrix_z_, x, product);
      return;
    }
    multiply_column(matrix_x_, x.col(0).data(), product.col(0).data());
    multiply_column(matrix_z_, x.col(1).data(), product.col(1).data());
  }

  // product = K x = A_d x + C(x).
  void multiply_block(const Eigen::MatrixXd& x, Eigen::MatrixXd& product) const {
    multiply_diagonal_blocks(x, product);
    coupling_(x, product);
  }

  // z = M2^-1 r (aggregation_cg.hpp); r and z are distinct matrices.
  void precondition(const Eigen::MatrixXd& r, Eigen::MatrixXd& z) const {
    assert(&r != &z);
    if (coupled_ && multiplicative_) {
      // z1 = D2^-1 r; z2 = z1 + Q (r - A_d z1); z = z2 + D2^-1 (r - A_d z2).
      Eigen::MatrixXd& residual = smoothing_residual_;
      z = inverse_diagonal_.cwiseProduct(r);
      multiply_diagonal_blocks(z, residual);
      residual = r - residual;
      coupled_->add_correction(residual, z);
      multiply_diagonal_blocks(z, residual);
      z += inverse_diagonal_.cwiseProduct(r - residual);
      return;
    }
    if (coupled_) {
      z = inverse_diagonal_.cwiseProduct(r);
      coupled_->add_correction(r, z);
      return;
    }
    if (shared_) {
      if (symmetric_z_) symmetric_z_->apply(r, z);
      else general_z_->apply(r, z);
      return;
    }
    Eigen::MatrixXd column(r.rows(), 1), result(r.rows(), 1);
    for (int c = 0; c < 2; ++c) {
      column = r.col(c);
      if (c == 0) {
        if (symmetric_x_) symmetric_x_->apply(column, result);
        else general_x_->apply(column, result);
      } else {
        if (symmetric_z_) symmetric_z_->apply(column, result);
        else general_z_->apply(column, result);
      }
      z.col(c) = result;
    }
  }

 private:
  const RowMajorSparse& matrix_x_;
  const RowMajorSparse& matrix_z_;
  const BlockOperator& coupling_;
  bool shared_;
  bool multiplicative_ = false;                 // with coupled_: CoarseCorrection::multiplicative
  mutable Eigen::MatrixXd smoothing_residual_;  // n x 2, scratch of the multiplicative cycle
  std::unique_ptr<SymmetricTwoLevel> symmetric_x_, symmetric_z_;
  std::unique_ptr<GeneralTwoLevel> general_x_, general_z_;
  std::shared_ptr<const CoupledCoarseLevel> coupled_;
  bool coarse_built_ = false;
  Eigen::MatrixXd inverse_diagonal_;  // n x 2, with coupled_
};

double frobenius_dot(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a.array() * b.array()).sum();
}

// Right-preconditioned BiCGSTAB on the block system (as solve_general); adds to report.
void block_bicgstab(const BlockSystem& system, const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x,
                    double threshold, double rhs_norm2, long max_iterations, CgReport& report) {
  const long n = rhs.rows();
  Eigen::MatrixXd r(n, 2), product(n, 2);
  system.multiply_block(x, product);
  r = rhs - product;
  Eigen::MatrixXd shadow = r, p = Eigen::MatrixXd::Zero(n, 2), v = Eigen::MatrixXd::Zero(n, 2);
  Eigen::MatrixXd y(n, 2), s(n, 2), z(n, 2), t(n, 2);
  double rho = 1.0, alpha = 1.0, omega = 1.0;
  double residual_norm2 = r.squaredNorm();
  for (long iteration = 0; residual_norm2 > threshold && iteration < max_iterations; ++iteration) {
    ++report.iterations;
    double rho_new = frobenius_dot(shadow, r);
    if (std::abs(rho_new) < 1e-30 * rhs_norm2) {
      shadow = r;
      p.setZero();
      v.setZero();
      rho = alpha = omega = 1.0;
      rho_new = r.squaredNorm();
    }
    const double beta = (rho_new / rho) * (alpha / omega);
    rho = rho_new;
    p = r + beta * (p - omega * v);
    system.precondition(p, y);
    system.multiply_block(y, v);
    alpha = rho / frobenius_dot(shadow, v);
    s = r - alpha * v;
    if (s.squaredNorm() <= threshold) {
      x += alpha * y;
      r = s;
      residual_norm2 = r.squaredNorm();
      break;
    }
    system.precondition(s, z);
    system.multiply_block(z, t);
    const double tt = t.squaredNorm();
    omega = tt > 0.0 ? frobenius_dot(t, s) / tt : 0.0;
    x += alpha * y + omega * z;
    r = s - omega * t;
    residual_norm2 = r.squaredNorm();
    if (!std::isfinite(residual_norm2) || omega == 0.0) break;
  }
  report.error = std::sqrt(residual_norm2 / rhs_norm2);
  report.success = std::isfinite(residual_norm2) && residual_norm2 <= threshold;
}

}  // namespace

void apply_block_preconditioner(const RowMajorSparse* matrix_x, const RowMajorSparse& matrix_z,
                                const BlockOperator& coupling, bool symmetric,
                                const CoupledCoarseSpace& coarse_space, const Eigen::MatrixXd& r,
                                Eigen::MatrixXd& z) {
  const BlockSystem system(matrix_x, matrix_z, coupling, symmetric, &coarse_space);
  z.resize(r.rows(), 2);
  system.precondition(r, z);
}

CgReport solve_block(const RowMajorSparse* matrix_x, const RowMajorSparse& matrix_z,
                     const BlockOperator& coupling, bool symmetric, const Eigen::MatrixXd& rhs,
                     Eigen::MatrixXd& solution, double rtol, long max_iterations,
                     const CoupledCoarseSpace* coarse_space) {
  CgReport report;
  const BlockSystem system(matrix_x, matrix_z, coupling, symmetric, coarse_space);
  report.coarse_built = system.coarse_built();
  const double rhs_norm2 = rhs.squaredNorm();
  if (rhs_norm2 == 0.0) {
    solution.setZero();
    return report;
  }
  const double threshold = rtol * rtol * rhs_norm2;
  if (!symmetric) {
    block_bicgstab(system, rhs, solution, threshold, rhs_norm2, max_iterations, report);
    return report;
  }
  const long n = rhs.rows();
  Eigen::MatrixXd residual(n, 2), z(n, 2), direction(n, 2), product(n, 2);
  system.multiply_block(solution, product);
  residual = rhs - product;
  double residual_norm2 = residual.squaredNorm();
  system.precondition(residual, z);
  direction = z;
  double rz = frobenius_dot(residual, z);
  for (long iteration = 0; residual_norm2 > threshold && iteration < max_iterations; ++iteration) {
    system.multiply_block(direction, product);
    const double curvature = frobenius_dot(direction, product);
    if (!(curvature > 0.0) || !(rz > 0.0)) {
      // Not positive definite along this direction: BiCGSTAB takes over from here.
      block_bicgstab(system, rhs, solution, threshold, rhs_norm2, max_iterations - iteration,
                     report);
      report.fallback = true;
      return report;
    }
    const double alpha = rz / curvature;
    solution += alpha * direction;
    residual -= alpha * product;
    ++report.iterations;
    residual_norm2 = residual.squaredNorm();
    if (residual_norm2 <= threshold) break;
    system.precondition(residual, z);
    const double rz_new = frobenius_dot(residual, z);
    direction = z + (rz_new / rz) * direction;
    rz = rz_new;
  }
  report.error = std::sqrt(residual_norm2 / rhs_norm2);
  report.success = std::isfinite(residual_norm2) && residual_norm2 <= threshold;
  return report;
}

}  // namespace runout::sph

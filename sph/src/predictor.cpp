// The shear-stress part of the momentum equation (see predictor.hpp).

#include "runout/sph/predictor.hpp"

#include <Eigen/SparseCore>
#include <algorithm>

#include "runout/sph/aggregation_cg.hpp"

namespace runout::sph {

std::vector<Vec2> stress_acceleration(const std::vector<Vec2>& points,
                                      const NeighbourList& neighbours, std::size_t fluid_count,
                                      std::size_t real_count, double mass,
                                      const std::vector<double>& density,
                                      const std::vector<Tensor2>& stress,
                                      const CubicSplineKernel& kernel,
                                      const std::vector<Tensor2>& correction) {
  std::vector<Vec2> acceleration(fluid_count);
  const bool corrected = !correction.empty();
  const long n = static_cast<long>(fluid_count);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    const Tensor2 ta = (1.0 / (density[a] * density[a])) * stress[a];
    Vec2 sum{};
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= real_count) continue;
      Vec2 g = kernel.gradient(points[a] - points[b]);
      if (corrected) {
        const Tensor2& lb = b < fluid_count ? correction[b] : correction[a];
        g = 0.5 * ((correction[a] + lb) * g);
      }
      Tensor2 t = ta;
      if (b < fluid_count) t = t + (1.0 / (density[b] * density[b])) * stress[b];
      sum += t * g;
    }
    acceleration[a] = mass * sum;
  }
  return acceleration;
}

LinearSolveReport implicit_viscous_step(const std::vector<Vec2>& points,
                                        const NeighbourList& neighbours, std::size_t fluid_count,
                                        std::size_t real_count, double mass,
                                        const std::vector<double>& density,
                                        const std::vector<double>& viscosity,
                                        const CubicSplineKernel& kernel, double epsilon2,
                                        double dt, double rtol, long max_iterations,
                                        std::vector<Vec2>& velocity) {
  using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  LinearSolveReport report;
  const std::size_t n = fluid_count;
  if (n == 0) return report;
  // Rows assembled per particle (gather), then concatenated in row order.
  std::vector<std::vector<Eigen::Triplet<double>>> rows(n);
  const long nl = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < nl; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    auto& row = rows[a];
    double diagonal = 1.0;
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= real_count) continue;
      const Vec2 x_ab = points[a] - points[b];
      const double r = norm(x_ab);
      if (r <= 0.0) continue;
      const double f = r * kernel.derivative(r);  // F_ab < 0
      const double eta_b = b < fluid_count ? viscosity[b] : viscosity[a];
      const double c = mass * (viscosity[a] + eta_b) / (density[a] * density[b]) * f /
                       (r * r + epsilon2);  // <= 0
      diagonal -= dt * c;
      if (b < fluid_count && c != 0.0)
        row.emplace_back(static_cast<int>(a), static_cast<int>(b), dt * c);
    }
    row.emplace_back(static_cast<int>(a), static_cast<int>(a), diagonal);
  }
  std::vector<Eigen::Triplet<double>> triplets;
  std::size_t total = 0;
  for (const auto& row : rows) total += row.size();
  triplets.reserve(total);
  for (const auto& row : rows) triplets.insert(triplets.end(), row.begin(), row.end());
  SpMat matrix(static_cast<long>(n), static_cast<long>(n));
  matrix.setFromTriplets(triplets.begin(), triplets.end());

  // Both components in one two-level aggregation CG (aggregation_cg.hpp): they share the matrix,
  // its preconditioner and every sparse product. Initial guess 0, not v^dagger: the residual of
  // v^dagger, -dt L_eta v^dagger, is large in the stiff (capped-eta) regions, and the zero guess
  // measured fewer iterations (design/numerics.md §1.5).
  Eigen::MatrixXd rhs(static_cast<long>(n), 2);
  for (std::size_t a = 0; a < n; ++a) {
    rhs(static_cast<long>(a), 0) = velocity[a].x;
    rhs(static_cast<long>(a), 1) = velocity[a].y;
  }
  Eigen::MatrixXd solution = Eigen::MatrixXd::Zero(static_cast<long>(n), 2);
  const CgReport cg = solve_spd(matrix, rhs, solution, rtol, max_iterations);
  report.iterations = cg.iterations;
  report.error = cg.error;
  report.success = cg.success;
  for (std::size_t a = 0; a < n; ++a)
    velocity[a] = {solution(static_cast<long>(a), 0), solution(static_cast<long>(a), 1)};
  return report;
}

}  // namespace runout::sph

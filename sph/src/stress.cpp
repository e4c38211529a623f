// The rheology adapter of the ISPH model (see stress.hpp): the only place where |gamma_dot| and
// P per particle are handed to the shared rheology module.

#include "runout/sph/stress.hpp"

#include <algorithm>
#include <cmath>

#include "runout/common/rheology/mu_i.hpp"

#include "runout/sph/pair_kernel.hpp"

namespace runout::sph {

namespace rh = common::rheology;

RheologyAdapter::RheologyAdapter(const rh::Material& material, rh::RheologyKind kind,
                                 double viscosity_cap)
    : kind_(kind),
      parameters_(material.parameters_for(kind)),
      regularisation_(material.regularisation),
      newtonian_viscosity_(material.newtonian_viscosity),
      viscosity_cap_(viscosity_cap),
      rate_dependent_(kind == rh::RheologyKind::mu_i && rh::is_rate_dependent(parameters_)) {}

double RheologyAdapter::viscosity(double shear_rate, double pressure) const {
  if (kind_ == rh::RheologyKind::newtonian) return newtonian_viscosity_;
  // Contract of mu_i.hpp: the caller passes P_+ = max(P, 0); |gamma_dot| = sqrt(2 D:D).
  const double eta =
      rh::effective_viscosity(parameters_, shear_rate, std::max(pressure, 0.0), regularisation_);
  return std::min(eta, viscosity_cap_);
}

std::vector<Tensor2> bonet_lok_correction(const std::vector<Vec2>& points,
                                          const NeighbourList& neighbours, std::size_t fluid_count,
                                          std::size_t real_count, const std::vector<double>& volume,
                                          const CubicSplineKernel& kernel,
                                          CorrectionNeighbours selection,
                                          double minimum_determinant) {
  std::vector<Tensor2> correction(fluid_count, identity_tensor());
  const long n = static_cast<long>(fluid_count);
  const PairKernel pair(neighbours, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    Tensor2 m{};
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      const bool is_dummy = b >= fluid_count && b < real_count;
      const bool is_mirror = b >= real_count;
      if (selection == CorrectionNeighbours::real_particles ? is_mirror : is_dummy) continue;
      const Vec2 x_ba = points[b] - points[a];
      const Vec2 g = volume[b] * pair.gradient(k, a, b);
      m.xx += x_ba.x * g.x;
      m.xy += x_ba.x * g.y;
      m.yx += x_ba.y * g.x;
      m.yy += x_ba.y * g.y;
    }
    const double det = m.xx * m.yy - m.xy * m.yx;
    if (std::abs(det) < minimum_determinant) continue;  // keep the plain gradient
    correction[a] = {m.yy / det, -m.xy / det, -m.yx / det, m.xx / det};
  }
  return correction;
}

std::vector<Tensor2> kernel_correction(const std::vector<Vec2>& points,
                                       const NeighbourList& neighbours, std::size_t fluid_count,
                                       std::size_t real_count, const std::vector<double>& volume,
                                       const CubicSplineKernel& kernel) {
  return bonet_lok_correction(points, neighbours, fluid_count, real_count, volume, kernel,
                              CorrectionNeighbours::real_particles, 1e-3);
}

std::vector<Tensor2> strain_rate(const std::vector<Vec2>& points, const std::vector<Vec2>& velocity,
                                 const NeighbourList& neighbours, std::size_t fluid_count,
                                 std::size_t real_count, const std::vector<double>& volume,
                                 const CubicSplineKernel& kernel,
                                 const std::vector<Tensor2>& correction) {
  std::vector<Tensor2> rate(fluid_count);
  const bool corrected = !correction.empty();
  const long n = static_cast<long>(fluid_count);
  const PairKernel pair(neighbours, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    Tensor2 grad{};  // (grad v)_ij = d v_i / d x_j
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= real_count) continue;
      Vec2 g = pair.gradient(k, a, b);
      if (corrected) g = correction[a] * g;
      const Vec2 dv = velocity[b] - velocity[a];
      const double v = volume[b];
      grad.xx += v * dv.x * g.x;
      grad.xy += v * dv.x * g.y;
      grad.yx += v * dv.y * g.x;
      grad.yy += v * dv.y * g.y;
    }
    // D = (grad v + grad v^T)/2 = gamma_dot'/2, eq. (21)–(22).
    const double off = 0.5 * (grad.xy + grad.yx);
    rate[a] = {grad.xx, off, off, grad.yy};
  }
  return rate;
}

double shear_rate_norm(const Tensor2& d) {
  return std::sqrt(2.0 * (d.xx * d.xx + d.xy * d.xy + d.yx * d.yx + d.yy * d.yy));
}

double shear_rate_norm(const Tensor2& d, double hoop_rate) {
  return std::sqrt(2.0 *
                   (d.xx * d.xx + d.xy * d.xy + d.yx * d.yx + d.yy * d.yy + hoop_rate * hoop_rate));
}

std::vector<double> effective_viscosities(const std::vector<Tensor2>& strain_rate_tensor,
                                          const std::vector<double>& pressure,
                                          const RheologyAdapter& adapter, long* evaluations,
                                          const std::vector<double>* hoop_rate) {
  const std::size_t count = strain_rate_tensor.size();
  std::vector<double> eta(count);
  const long n = static_cast<long>(count);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    const double rate = hoop_rate ? shear_rate_norm(strain_rate_tensor[a], (*hoop_rate)[a])
                                  : shear_rate_norm(strain_rate_tensor[a]);
    eta[a] = adapter.viscosity(rate, pressure[a]);
  }
  if (evaluations && adapter.rate_dependent()) *evaluations += n;
  return eta;
}

}  // namespace runout::sph

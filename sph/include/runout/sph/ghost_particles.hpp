#pragma once
// Ghost particles: copies of fluid particles that stand in for the fluid beyond a boundary which
// is not a wall, in every explicit sum (density, shear rate, free surface, the symmetric pressure
// gradient with its Adami dummies) and, coupled into their parent's column, in the viscous solve.
// Two kinds:
//   - axis ghosts of an axisymmetric run (axisymmetric.hpp; numerics.md §2.1 "Axis"): the fluid
//     within the kernel support of r = 0 mirrored to (-r, z), v_r -> -v_r, ring mass -m;
//   - periodic images (Scene::periodic_length L > 0, the Bagnold layer of design/validation.md
//     §4.7): the fluid within the support of x = 0 or x = L copied to x + L or x - L, same
//     velocity and mass.
// A ghost carries its parent's density, pressure and viscosity. In the pressure equation the PPE
// mirrors play the ghosts' part (pressure_projection.hpp): the axis is a mirror plane, and the
// periodic images are mirrors carrying p_parent without the hydrostatic offset.
//
// The viscous step with ghosts (the Morris operator of predictor.hpp, numerics.md §1.11 option c),
// per component,
//   (L_eta v)_a = sum_b mu_b w_ab (eta_a + eta_b)/(rho_a rho_b) F_ab/(r_ab^2 + eps^2) (v_a - v_b),
// with w_ab = 1 and mu_b = m planar; axisymmetric: w_ab = (r_a + r_b)/(2 r_a), mu_b = m_b / r_b
// and the hoop term -eta v_r/(rho r^2) of the r component (axisymmetric.hpp). A ghost b couples
// into the column of its parent with the sign of the copy (-1 for v_r of an axis ghost).

#include <cstddef>
#include <vector>

#include "runout/sph/kernel.hpp"
#include "runout/sph/neighbour_search.hpp"
#include "runout/sph/predictor.hpp"
#include "runout/sph/vec2.hpp"

namespace runout::sph {

struct GhostSet {
  std::vector<Vec2> position;        // [m]
  std::vector<std::size_t> parent;   // fluid index
  bool reflected = false;            // true: mirrored across x = 0 (v_x -> -v_x)
};

// Axis ghosts of the fluid particles with x < radius.
GhostSet make_axis_ghosts(const std::vector<Vec2>& fluid, double radius);
// Periodic images of the fluid particles within `radius` of x = 0 or x = length.
GhostSet make_periodic_images(const std::vector<Vec2>& fluid, double length, double radius);

// The points of a step: [fluid | ghosts | wall dummies], as the operators index them.
struct GhostLayout {
  std::size_t fluid_count = 0;
  std::size_t ghost_count = 0;
  const std::vector<std::size_t>* ghost_parent = nullptr;  // fluid index of ghost fluid_count + k
  bool reflected = false;       // ghosts mirror v_x
  bool axisymmetric = false;    // r-weighted operator and hoop term
};

// The semi-implicit viscous step with ghosts, in place on velocity[0, fluid_count):
// (I - dt L_eta [+ dt H]) v = v^dagger. planar_mass and density per real point (ghosts: the
// parent's; dummies: rho_0 dx^2 and rho_0), viscosity per fluid particle. Two-level BiCGSTAB per
// component (aggregation_cg.hpp; axis ghosts make the matrix non-symmetric); the iterations of
// both are summed.
LinearSolveReport ghosted_viscous_step(const std::vector<Vec2>& points,
                                       const NeighbourList& neighbours, const GhostLayout& layout,
                                       std::size_t real_count,
                                       const std::vector<double>& planar_mass,
                                       const std::vector<double>& density,
                                       const std::vector<double>& viscosity,
                                       const CubicSplineKernel& kernel, double epsilon2,
                                       double dt, double rtol, long max_iterations,
                                       std::vector<Vec2>& velocity);

}  // namespace runout::sph

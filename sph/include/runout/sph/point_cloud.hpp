#pragma once
// The points of one ISPH step in one named layout (doc/decisions/0028-isph-point-cloud-and-phases.md):
//
//   [ particles | ghosts | wall dummies | mirrors ]
//
// particles: the fluid (granular) particles of the state; ghosts: the axis ghosts of an
// axisymmetric run or the periodic images (ghost_particles.hpp), each a copy of a parent
// particle; wall dummies: the fixed layers of Scene::wall (v = 0); mirrors: the virtual particles
// of the PPE's Neumann condition across the wall planes (pressure_projection.hpp), present at x*
// only. The explicit sums (density, shear rate, free surface, the symmetric pressure gradient,
// the viscous step) run over the `summed` points, particles to dummies; the PPE and the mirrored
// pressure gradient see the mirrors as well. build_point_cloud() sets a cloud up, the same way at
// x^n and at x* (isph_solver.cpp); the cloud keeps its buffers from one step to the next.
//
// Axisymmetry is a metric set once (after Basilisk's axi.h, whose metric factors are the
// radius): Metric::axisymmetric and the ring masses per radian of the particles and dummies
// (axisymmetric.hpp); every operator then takes its masses from the cloud, not from a pointer
// that may be null.

#include <cstddef>
#include <vector>

#include "runout/sph/ghost_particles.hpp"
#include "runout/sph/kernel.hpp"
#include "runout/sph/neighbour_search.hpp"
#include "runout/sph/predictor.hpp"
#include "runout/sph/scene.hpp"
#include "runout/sph/vec2.hpp"

namespace runout::sph {

// Point indices [begin, end).
struct IndexRange {
  std::size_t begin = 0, end = 0;
  std::size_t size() const { return end - begin; }
  bool contains(std::size_t i) const { return i >= begin && i < end; }
};

// The metric of a run, fixed at the start (axisymmetric.hpp): planar, every point has the
// lattice mass m = rho dx^2 [kg/m]; axisymmetric, a particle or dummy has the ring mass
// m_a = rho dx^2 r_a(0) [kg/rad] (signed for the dummies past the axis), a ghost -m of its
// parent, and the planar operators take the planar mass mu_b = m_b / r_b.
struct Metric {
  bool axisymmetric = false;
  double mass = 0.0;                       // rho dx^2 of the lattice [kg/m]
  std::vector<double> particle_ring_mass;  // per particle [kg/rad] (axisymmetric only)
  std::vector<double> wall_ring_mass;      // per dummy [kg/rad] (axisymmetric only)

  // Planar: nothing beyond `mass`; axisymmetric: the ring masses of `particles` and `wall`.
  static Metric of(bool axisymmetric, double mass, const std::vector<Vec2>& particles,
                   const std::vector<Vec2>& wall);
};

struct PointCloud {
  std::vector<Vec2> position;  // [m], in the layout above
  // Particles, ghosts (the parent's, v_x reflected across the axis), dummies 0; mirrors none.
  // Set by set_velocity().
  std::vector<Vec2> velocity;
  std::vector<std::size_t> ghost_parent;   // particle index of ghost k
  bool reflected = false;                  // the ghosts mirror v_x (axis ghosts)
  std::vector<std::size_t> mirror_parent;  // particle index of mirror k
  std::vector<double> mirror_shift;        // MirrorSet::shift: periodic images; empty: none
  // Per summed point: the ring mass (axisymmetric; planar: empty) and the planar mass mu = m / r
  // (planar: m).
  std::vector<double> ring_mass, planar_mass;
  NeighbourList neighbours;       // targets: the particles, over every point; with its kernel table
  NeighbourList wall_neighbours;  // targets: the dummies (the Adami wall pressure), if asked for
  std::size_t particle_count = 0, ghost_count = 0, wall_count = 0, mirror_count = 0;

  IndexRange particles() const { return {0, particle_count}; }
  IndexRange ghosts() const { return {particle_count, particle_count + ghost_count}; }
  IndexRange walls() const { return {ghosts().end, ghosts().end + wall_count}; }
  IndexRange mirrors() const { return {walls().end, walls().end + mirror_count}; }
  // Particles, ghosts and dummies: the points of the kernel sums.
  std::size_t summed_count() const { return walls().end; }
  Vec2 mirror_shift_of(std::size_t k) const {
    return {mirror_shift.empty() ? 0.0 : mirror_shift[k], 0.0};
  }
  // The layout as the ghosted viscous step reads it (predictor.hpp).
  GhostLayout ghost_layout(bool axisymmetric) const;

  // `values` per particle continued over the ghosts (the parent's value) and the dummies
  // (`wall_value`), into `out` (summed_count() entries).
  void continue_field(const std::vector<double>& values, double wall_value,
                      std::vector<double>& out) const;
  // velocity <- `particle_velocity` continued over the ghosts and the dummies (see above).
  void set_velocity(const std::vector<Vec2>& particle_velocity);
  // The summed points with the particles moved to `particles` and the ghosts with their parents
  // (an axis ghost reflected, a periodic image at the offset it has in this cloud), and their
  // velocities from `particle_velocity` likewise: the points of the shifting step (shifting.hpp).
  void carried_to(const std::vector<Vec2>& particles, const std::vector<Vec2>& particle_velocity,
                  std::vector<Vec2>& points, std::vector<Vec2>& point_velocity) const;
};

// What build_point_cloud() sets up beyond the particles, ghosts, dummies and the particles'
// neighbours.
struct CloudOptions {
  bool mirrors = false;          // the PPE mirrors (at x*)
  bool wall_neighbours = false;  // the dummies' neighbours (the Adami wall pressure)
};

// The cloud of `particles` in `scene`: ghosts (axis ghosts when axisymmetric, periodic images
// with Scene::periodic_length > 0), dummies, optionally mirrors, the masses of `metric`, the
// neighbour lists within the kernel's support, and the kernel of every pair of the particles'
// list (pair_kernel.hpp). The one set-up of the step's points, at x^n and at x*.
void build_point_cloud(PointCloud& cloud, const std::vector<Vec2>& particles, const Scene& scene,
                       const Metric& metric, const CubicSplineKernel& kernel, CloudOptions options,
                       NeighbourSearch& search);

}  // namespace runout::sph

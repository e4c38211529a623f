// The points of one ISPH step (see point_cloud.hpp).

#include "runout/sph/point_cloud.hpp"

#include "runout/sph/pair_kernel.hpp"
#include "runout/sph/pressure_projection.hpp"

namespace runout::sph {

Metric Metric::of(bool axisymmetric, double mass, const std::vector<Vec2>& particles,
                  const std::vector<Vec2>& wall) {
  Metric metric;
  metric.axisymmetric = axisymmetric;
  metric.mass = mass;
  if (!axisymmetric) return metric;
  // Ring masses per radian m = rho dx^2 r of the lattice (axisymmetric.hpp), signed for the
  // dummies past the axis.
  metric.particle_ring_mass.resize(particles.size());
  for (std::size_t a = 0; a < particles.size(); ++a)
    metric.particle_ring_mass[a] = mass * particles[a].x;
  metric.wall_ring_mass.resize(wall.size());
  for (std::size_t w = 0; w < wall.size(); ++w) metric.wall_ring_mass[w] = mass * wall[w].x;
  return metric;
}

GhostLayout PointCloud::ghost_layout(bool axisymmetric) const {
  GhostLayout layout;
  layout.fluid_count = particle_count;
  layout.ghost_count = ghost_count;
  layout.ghost_parent = &ghost_parent;
  layout.reflected = reflected;
  layout.axisymmetric = axisymmetric;
  return layout;
}

void PointCloud::continue_field(const std::vector<double>& values, double wall_value,
                                std::vector<double>& out) const {
  out.assign(values.begin(), values.begin() + static_cast<long>(particle_count));
  for (std::size_t parent : ghost_parent) out.push_back(values[parent]);
  out.resize(summed_count(), wall_value);
}

void PointCloud::set_velocity(const std::vector<Vec2>& particle_velocity) {
  velocity.assign(particle_velocity.begin(), particle_velocity.end());
  for (std::size_t parent : ghost_parent)  // axis ghosts: v_r -> -v_r
    velocity.push_back({reflected ? -particle_velocity[parent].x : particle_velocity[parent].x,
                        particle_velocity[parent].y});
  velocity.resize(summed_count(), Vec2{});
}

void PointCloud::carried_to(const std::vector<Vec2>& particles,
                            const std::vector<Vec2>& particle_velocity, std::vector<Vec2>& points,
                            std::vector<Vec2>& point_velocity) const {
  points.assign(particles.begin(), particles.end());
  for (std::size_t g = 0; g < ghost_count; ++g) {
    const std::size_t parent = ghost_parent[g];
    const Vec2 offset = position[particle_count + g] - position[parent];
    points.push_back(reflected ? Vec2{-particles[parent].x, particles[parent].y}
                               : particles[parent] + offset);
  }
  const IndexRange wall = walls();
  points.insert(points.end(), position.begin() + static_cast<long>(wall.begin),
                position.begin() + static_cast<long>(wall.end));
  point_velocity.assign(particle_velocity.begin(), particle_velocity.end());
  for (std::size_t parent : ghost_parent) {
    const Vec2 v = particle_velocity[parent];
    point_velocity.push_back(reflected ? Vec2{-v.x, v.y} : v);
  }
  point_velocity.resize(summed_count(), Vec2{});
}

namespace {

// Ghosts of the particles: axis ghosts or periodic images (ghost_particles.hpp); none otherwise.
GhostSet ghosts_of(const std::vector<Vec2>& particles, const Scene& scene, double radius) {
  if (scene.axisymmetric) return make_axis_ghosts(particles, radius);
  if (scene.periodic_length > 0.0)
    return make_periodic_images(particles, scene.periodic_length, radius);
  return GhostSet{};
}

// Ring and planar masses per summed point (point_cloud.hpp, Metric).
void set_masses(PointCloud& cloud, const Metric& metric) {
  if (!metric.axisymmetric) {
    cloud.ring_mass.clear();
    cloud.planar_mass.assign(cloud.summed_count(), metric.mass);
    return;
  }
  // Ghosts: -m of the parent (axisymmetric.hpp).
  cloud.ring_mass.assign(metric.particle_ring_mass.begin(), metric.particle_ring_mass.end());
  for (std::size_t parent : cloud.ghost_parent)
    cloud.ring_mass.push_back(-metric.particle_ring_mass[parent]);
  cloud.ring_mass.insert(cloud.ring_mass.end(), metric.wall_ring_mass.begin(),
                         metric.wall_ring_mass.end());
  cloud.planar_mass.resize(cloud.summed_count());
  for (std::size_t b = 0; b < cloud.summed_count(); ++b)
    cloud.planar_mass[b] = cloud.ring_mass[b] / cloud.position[b].x;
}

}  // namespace

void build_point_cloud(PointCloud& cloud, const std::vector<Vec2>& particles, const Scene& scene,
                       const Metric& metric, const CubicSplineKernel& kernel, CloudOptions options,
                       NeighbourSearch& search) {
  const double radius = kernel.support_radius();
  const GhostSet ghosts = ghosts_of(particles, scene, radius);
  cloud.particle_count = particles.size();
  cloud.ghost_count = ghosts.parent.size();
  cloud.wall_count = scene.wall.size();
  cloud.reflected = ghosts.reflected;
  cloud.ghost_parent.assign(ghosts.parent.begin(), ghosts.parent.end());
  cloud.position.assign(particles.begin(), particles.end());
  cloud.position.insert(cloud.position.end(), ghosts.position.begin(), ghosts.position.end());
  cloud.position.insert(cloud.position.end(), scene.wall.begin(), scene.wall.end());
  cloud.mirror_parent.clear();
  cloud.mirror_shift.clear();
  if (options.mirrors) {
    // The axis of an axisymmetric run is a mirror plane (WallPlanes::has_left at r = 0).
    MirrorSet mirrors = make_mirrors(particles, scene.planes, radius);
    if (scene.periodic_length > 0.0)
      add_periodic_mirrors(mirrors, particles, scene.planes, scene.periodic_length, radius);
    cloud.position.insert(cloud.position.end(), mirrors.position.begin(), mirrors.position.end());
    cloud.mirror_parent.assign(mirrors.parent.begin(), mirrors.parent.end());
    cloud.mirror_shift.assign(mirrors.shift.begin(), mirrors.shift.end());
  }
  cloud.mirror_count = cloud.mirror_parent.size();
  set_masses(cloud, metric);
  search.find(cloud.position, 0, cloud.particle_count, radius, cloud.neighbours);
  evaluate_pair_kernel(cloud.position, kernel, cloud.neighbours);
  if (options.wall_neighbours)
    search.find(cloud.position, cloud.walls().begin, cloud.wall_count, radius,
                cloud.wall_neighbours);
  else cloud.wall_neighbours = NeighbourList{};
}

}  // namespace runout::sph

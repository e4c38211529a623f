// Ghost particles (see ghost_particles.hpp).

#include "runout/sph/ghost_particles.hpp"

#include <algorithm>

namespace runout::sph {

GhostSet make_axis_ghosts(const std::vector<Vec2>& fluid, double radius) {
  GhostSet ghosts;
  ghosts.reflected = true;
  for (std::size_t a = 0; a < fluid.size(); ++a) {
    if (fluid[a].x >= radius) continue;
    ghosts.position.push_back({-fluid[a].x, fluid[a].y});
    ghosts.parent.push_back(a);
  }
  return ghosts;
}

GhostSet make_periodic_images(const std::vector<Vec2>& fluid, double length, double radius) {
  GhostSet images;
  for (std::size_t a = 0; a < fluid.size(); ++a) {
    if (fluid[a].x < radius) {
      images.position.push_back({fluid[a].x + length, fluid[a].y});
      images.parent.push_back(a);
    }
    if (fluid[a].x > length - radius) {
      images.position.push_back({fluid[a].x - length, fluid[a].y});
      images.parent.push_back(a);
    }
  }
  return images;
}

}  // namespace runout::sph

// Memory estimates at load (memory_estimate.hpp).
#include "memory_estimate.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "runout/sph/scene.hpp"

namespace runout::app {

namespace {

// Measured (doc/decisions/0027-memory-estimate-at-load.md): VmHWM of `runout run` at two sizes.
constexpr double sph_fixed_bytes = 16e6;
constexpr double sph_bytes_per_particle = 9.5e3;  // with the coupled viscous step and pair table
constexpr double sph_bytes_per_sample = 32.0;     // 4 doubles (station_profiles.hpp)
constexpr double sh_fixed_bytes = 18e6;
constexpr double sh_bytes_per_cell = 460.0;

double read_number(const std::string& path) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text == "max") return std::numeric_limits<double>::infinity();
  try {
    return std::stod(text);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
}

}  // namespace

MemoryEstimate sph_memory_estimate(const common::CaseSpec& spec, const sph::SphOptions& options) {
  const double dx = options.spacing;
  // The (r, z) or (s, n) plane of the column: its area over dx^2 lattice points.
  const double area = spec.geometry == common::Geometry::axisymmetric
                          ? spec.column.width * spec.column.height
                          : spec.initial_volume();
  const double fluid = area / (dx * dx);
  const double length = sph::channel_length_for(spec, options);
  const double top = spec.column.height + spec.column.width * std::tan(spec.slope_rad());
  const double wall = options.walls.layers * ((length + 2.0 * options.walls.layers * dx) / dx +
                                              (2.0 * top + 4.0 * options.h_over_dx * dx) / dx);
  const double samples =
      options.profiles.interval > 0.0 ? spec.run.end_time / options.profiles.interval + 2.0 : 0.0;
  MemoryEstimate estimate;
  estimate.items = fluid + wall;
  estimate.bytes = sph_fixed_bytes + estimate.items * sph_bytes_per_particle +
                   fluid * samples * sph_bytes_per_sample;
  return estimate;
}

MemoryEstimate sh_memory_estimate(const sh::ShOptions& options) {
  MemoryEstimate estimate;
  estimate.items = static_cast<double>(options.cells);
  estimate.bytes = sh_fixed_bytes + estimate.items * sh_bytes_per_cell;
  return estimate;
}

double machine_memory_bytes(std::string* source) {
  double limit =
      static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  std::string which = "the physical memory";
  const auto lower = [&](double value, const char* name) {
    if (value > 0.0 && value < limit) {
      limit = value;
      which = name;
    }
  };
  lower(read_number("/sys/fs/cgroup/memory.max"), "the cgroup's memory.max");
  lower(read_number("/sys/fs/cgroup/memory/memory.limit_in_bytes"),
        "the cgroup's memory.limit_in_bytes");
  for (const auto& [resource, name] : {std::pair<int, const char*>{RLIMIT_AS, "ulimit -v"},
                                       std::pair<int, const char*>{RLIMIT_DATA, "ulimit -d"}}) {
    struct rlimit value {};
    if (getrlimit(resource, &value) == 0 && value.rlim_cur != RLIM_INFINITY)
      lower(static_cast<double>(value.rlim_cur), name);
  }
  if (source != nullptr) *source = which;
  return limit;
}

}  // namespace runout::app

// Station velocity profile and static/flowing interface (velocity_profile.hpp).

#include "runout/common/velocity_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace runout::common {

std::vector<ProfilePoint> station_profile(const std::vector<FlowSample>& samples, double station,
                                          double half_width) {
  if (!(half_width > 0.0)) {
    throw std::invalid_argument("station_profile: half width must be > 0, got " +
                                std::to_string(half_width));
  }
  std::vector<const FlowSample*> inside;
  for (const FlowSample& sample : samples) {
    if (std::abs(sample.along - station) <= half_width) inside.push_back(&sample);
  }
  std::sort(inside.begin(), inside.end(), [](const FlowSample* a, const FlowSample* b) {
    return a->normal != b->normal ? a->normal < b->normal : a->along < b->along;
  });
  std::vector<ProfilePoint> profile;
  profile.reserve(inside.size());
  for (const FlowSample* sample : inside) {
    profile.push_back({sample->normal, sample->velocity_along, sample->velocity_normal,
                       std::hypot(sample->velocity_along, sample->velocity_normal)});
  }
  return profile;
}

FlowInterface static_flowing_interface(const std::vector<ProfilePoint>& profile,
                                       double speed_threshold) {
  if (!(speed_threshold > 0.0)) {
    throw std::invalid_argument("static_flowing_interface: speed threshold must be > 0, got " +
                                std::to_string(speed_threshold));
  }
  FlowInterface result;
  result.samples = profile.size();
  if (profile.empty()) {
    result.interface_height = std::numeric_limits<double>::quiet_NaN();
    result.surface_height = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  for (std::size_t i = 1; i < profile.size(); ++i) {
    if (profile[i].normal < profile[i - 1].normal) {
      throw std::invalid_argument("static_flowing_interface: profile not sorted by n at point " +
                                  std::to_string(i));
    }
  }
  result.surface_height = profile.back().normal;
  std::size_t first_flowing = 0;
  while (first_flowing < profile.size() && profile[first_flowing].speed < speed_threshold)
    ++first_flowing;
  result.flowing = first_flowing < profile.size();
  if (first_flowing == profile.size()) {
    result.interface_height = result.surface_height;  // at rest over the whole depth
  } else if (first_flowing == 0) {
    result.interface_height = 0.0;  // flowing down to the bed: no static layer
  } else {
    const ProfilePoint& below = profile[first_flowing - 1];
    const ProfilePoint& above = profile[first_flowing];
    // below.speed < threshold <= above.speed, so the denominator is > 0.
    const double fraction = (speed_threshold - below.speed) / (above.speed - below.speed);
    result.interface_height = below.normal + fraction * (above.normal - below.normal);
  }
  return result;
}

std::vector<FlowingLayerPoint> flowing_layer(const std::vector<FlowSample>& samples,
                                             double bin_width, double speed_threshold) {
  if (!(bin_width > 0.0)) {
    throw std::invalid_argument("flowing_layer: bin width must be > 0, got " +
                                std::to_string(bin_width));
  }
  std::vector<std::vector<ProfilePoint>> columns;
  for (const FlowSample& sample : samples) {
    if (!(sample.along >= 0.0)) continue;
    const auto k = static_cast<std::size_t>(sample.along / bin_width);
    if (k >= columns.size()) columns.resize(k + 1);
    columns[k].push_back({sample.normal, sample.velocity_along, sample.velocity_normal,
                          std::hypot(sample.velocity_along, sample.velocity_normal)});
  }
  std::vector<FlowingLayerPoint> layer;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    std::vector<ProfilePoint>& column = columns[k];
    if (column.empty()) continue;
    std::sort(column.begin(), column.end(),
              [](const ProfilePoint& a, const ProfilePoint& b) { return a.normal < b.normal; });
    layer.push_back({(static_cast<double>(k) + 0.5) * bin_width,
                     static_flowing_interface(column, speed_threshold)});
  }
  return layer;
}

double default_static_speed_threshold(double gravity, double column_height) {
  return 0.01 * std::sqrt(gravity * column_height);
}

}  // namespace runout::common

#pragma once
// What the driver hands a solver besides the physics and numerics: where to write, whether to
// print progress. Both solvers take it; neither knows the other.

#include <stdexcept>
#include <string>

namespace runout::common {

class RunOutput;

struct RunControl {
  RunOutput* output = nullptr;  // nullptr: compute the record only, write nothing
  bool quiet = true;            // no progress on stderr
};

// A run that went unstable: the message names the particle or cell, the quantity and the time,
// e.g. "savage_hutter: cell 412 (s = 0.2063 m): depth = nan at t = 0.1234 s (step 812)".
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace runout::common

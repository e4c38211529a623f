#pragma once
// The ISPH benchmarks of runout_benchmark beyond the headline run (benchmarks/README.md).

#include <filesystem>
#include <string>

namespace runout::app {

// `sph --under-load`: the headline collapse as a default `runout run` takes it (the team sized
// to the free cores, no environment variable), alone, then beside a process that keeps one core
// busy at nice 19 and at nice 0; the wall times against the quiet one (issue #14: at most 2.2x).
// `fixed_team`: also the same beside the nice 19 process with the team fixed at `most` threads.
void benchmark_under_load(const std::string& headline, double spacing, int most, bool fixed_team);

// `sph --scaling`: the cost per particle-step and the memory per particle of the headline
// collapse at dx = 1, 0.5 and 0.25 mm over the same 0.01 s (about 4k, 17k and 66k particles;
// issue #14: within 20 %), then a 0.125 mm run (about 265k particles) over 0.0005 s.
void benchmark_size_scaling(const std::string& headline);

}  // namespace runout::app

#pragma once
// Two doubles in one register (the GCC and Clang vector extension: SSE2 on x86-64, NEON on
// arm64), for the sums over neighbours whose x and y components follow the same arithmetic.
// Each lane does exactly the operations of the scalar code, in the same order, so the results
// are the same to the bit (no FMA contraction on either lane: the baseline x86-64 target has
// no FMA instruction; doc/decisions/0033-inner-loops-same-values-fewer-cycles.md).

#include <cstring>

namespace runout::sph {

using DoublePair = double __attribute__((vector_size(16)));

inline DoublePair pair_of(double x, double y) { return DoublePair{x, y}; }
inline DoublePair broadcast(double s) { return DoublePair{s, s}; }
// The two doubles at p (no alignment needed).
inline DoublePair load_pair(const double* p) {
  DoublePair v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace runout::sph

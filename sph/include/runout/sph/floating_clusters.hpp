#pragma once
// The unknowns of a pressure system that no path joins to a p = 0 particle.
//
// The PPE couples interior particles to each other and to free-surface particles, whose
// pressure is fixed at 0 (a row coupled to one is "anchored"). A cluster of interior particles
// with no such coupling anywhere in it (a few particles squeezed against a wall, all flagged
// interior) leaves the Neumann problem singular; the PPE then gives those unknowns p = 0
// (pin_floating_clusters in sph/src/pressure_projection.cpp).
//
// The clusters are the connected components of the rows' coupling graph, each coupling (row i,
// column j) joining rows i and j (the pattern of the PPE is symmetric, a pair of particles
// coupling both ways; for a pattern that is not, a row counts as joined to the rows it couples
// to). A component is floating if none of its rows is anchored. Each thread finds the components inside its own block
// of rows by depth-first search and keeps the couplings that leave the block; one thread then
// joins the blocks' components along those couplings by union-find (Tarjan 1975, J. ACM 22; union
// under the smaller index, path halving); each thread labels its rows. A single depth-first search
// from the anchored rows finds the same set, but one thread then reads every row, and at two
// threads that pulled the half of the freshly assembled rows that the other core had written
// through this core's caches: 0.23 s of a 5.9 s dam break, and another 0.23 s in the compression
// after it, where the other core fetched its half back
// (doc/decisions/0039-floating-clusters-by-blocks.md).
// The set does not depend on the number of threads.

#include <vector>

#include "runout/sph/sparse_rows.hpp"

namespace runout::sph {

// floating[i] = 1 where row i of `rows` (square: its columns are row indices) lies in a
// component of the coupling graph without a row i' with anchored[i'] != 0.
std::vector<char> floating_rows(const SparseRows& rows, const std::vector<char>& anchored);

}  // namespace runout::sph

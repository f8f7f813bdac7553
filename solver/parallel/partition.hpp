#pragma once
// Domain decomposition of a mesh's cells into parts (one per MPI rank) with METIS's multilevel
// k-way partitioner (Karypis & Kumar, SIAM J. Sci. Comput. 20, 1998) on the cells' dual graph:
// a vertex per cell, an edge per interior face. METIS balances the cells and minimises the cut
// faces, the faces whose fluxes need a neighbour's cells.
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace ft::parallel {

// part[c] in [0, parts) for every cell; the same on every rank and every run (METIS's seed is
// fixed), so that ranks which each partition the same mesh agree without talking. parts == 1
// puts every cell in part 0 without calling METIS. Throws std::invalid_argument for parts < 1 or
// more parts than cells, std::runtime_error naming METIS's error otherwise.
std::vector<int> partition_cells(const mesh::TetMesh& m, int parts);

}  // namespace ft::parallel

#include "partition.hpp"

#include <metis.h>

#include <stdexcept>
#include <string>

namespace ft::parallel {

std::vector<int> partition_cells(const mesh::TetMesh& m, int parts) {
  const mesh::Index nc = m.n_cells();
  if (parts < 1 || parts > nc)
    throw std::invalid_argument(std::to_string(parts) + " parts for a mesh of " + std::to_string(nc) +
                                " cells: between 1 and the number of cells");
  std::vector<int> part(size_t(nc), 0);
  if (parts == 1) return part;
  // The dual graph in CSR form: each cell's face neighbours, in the order of its local faces.
  std::vector<idx_t> xadj(size_t(nc) + 1, 0), adjncy;
  adjncy.reserve(size_t(2 * m.n_interior_faces));
  for (mesh::Index c = 0; c < nc; ++c) {
    for (mesh::Index f : m.cell_faces[c]) {
      if (f >= m.n_interior_faces) continue;
      adjncy.push_back(m.face_owner[f] == c ? m.face_neighbour[f] : m.face_owner[f]);
    }
    xadj[size_t(c) + 1] = idx_t(adjncy.size());
  }
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;
  options[METIS_OPTION_CONTIG] = 1;  // each part one connected piece: fewer neighbours per part
  idx_t n = nc, ncon = 1, np = parts, cut = 0;
  std::vector<idx_t> result(size_t(nc), 0);
  const int status = METIS_PartGraphKway(&n, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, nullptr, &np, nullptr,
                                         nullptr, options, &cut, result.data());
  if (status != METIS_OK)
    throw std::runtime_error("METIS_PartGraphKway failed (status " + std::to_string(status) + ") for " +
                             std::to_string(parts) + " parts of " + std::to_string(nc) + " cells");
  for (mesh::Index c = 0; c < nc; ++c) part[size_t(c)] = int(result[size_t(c)]);
  return part;
}

}  // namespace ft::parallel

#include "sub_mesh.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ft::parallel {

std::vector<signed char> piece_roles(const mesh::TetMesh& m, const std::vector<int>& part, int part_id, bool complete) {
  std::vector<signed char> role(size_t(m.n_cells()), kOutside);
  std::vector<mesh::Index> owned, face_ghosts;
  for (mesh::Index c = 0; c < m.n_cells(); ++c)
    if (part[size_t(c)] == part_id) role[size_t(c)] = kOwned, owned.push_back(c);
  for (mesh::Index c : owned)
    for (mesh::Index f : m.cell_faces[size_t(c)]) {
      if (f >= m.n_interior_faces) continue;
      const mesh::Index n = m.face_owner[size_t(f)] == c ? m.face_neighbour[size_t(f)] : m.face_owner[size_t(f)];
      if (role[size_t(n)] == kOutside) role[size_t(n)] = kFaceGhost, face_ghosts.push_back(n);
    }
  auto add_node_neighbours = [&](const std::vector<mesh::Index>& cells) {
    for (mesh::Index c : cells)
      for (mesh::Index n : m.cell_nodes[size_t(c)])
        for (mesh::Index k = m.node_cell_offset[size_t(n)]; k < m.node_cell_offset[size_t(n) + 1]; ++k) {
          const mesh::Index d = m.node_cells[size_t(k)];
          if (role[size_t(d)] == kOutside) role[size_t(d)] = kNodeGhost;
        }
  };
  add_node_neighbours(owned);
  if (complete) add_node_neighbours(face_ghosts);
  return role;
}

SubMesh extract_sub_mesh(const mesh::TetMesh& whole, const std::vector<int>& part, int part_id, bool complete) {
  if (part.size() != size_t(whole.n_cells()))
    throw std::invalid_argument("a partition of " + std::to_string(part.size()) + " cells for a mesh of " +
                                std::to_string(whole.n_cells()));
  const std::vector<signed char> role = piece_roles(whole, part, part_id, complete);
  SubMesh s;
  s.part = part_id;
  std::vector<mesh::Index> local_cell(size_t(whole.n_cells()), -1), local_node(size_t(whole.n_nodes()), -1);
  for (const signed char r : {kOwned, kFaceGhost, kNodeGhost})
    for (mesh::Index c = 0; c < whole.n_cells(); ++c) {
      if (role[size_t(c)] != r) continue;
      local_cell[size_t(c)] = mesh::Index(s.global_cell.size());
      s.global_cell.push_back(c);
      s.owner.push_back(part[size_t(c)]);
      if (r == kOwned) ++s.n_owned;
      // (1: a node of an owned cell or a face ghost, whose nodal average is computed; 0: another)
      for (mesh::Index n : whole.cell_nodes[size_t(c)])
        local_node[size_t(n)] = std::max(local_node[size_t(n)], r == kNodeGhost ? 0 : 1);
    }
  if (s.n_owned == 0) throw std::invalid_argument("part " + std::to_string(part_id) + " owns no cell");
  s.n_computed = s.n_owned;
  for (signed char r : role) s.n_computed += r == kFaceGhost;
  mesh::RawMesh raw;
  std::vector<mesh::Index> others;
  for (mesh::Index n = 0; n < whole.n_nodes(); ++n) {
    if (local_node[size_t(n)] < 0) continue;
    if (local_node[size_t(n)] == 0) {
      others.push_back(n);
      continue;
    }
    local_node[size_t(n)] = mesh::Index(raw.nodes.size());
    raw.nodes.push_back(whole.x[size_t(n)]);
    s.global_node.push_back(n);
  }
  s.n_computed_nodes = mesh::Index(raw.nodes.size());
  auto node_owner = [&](mesh::Index n) {
    return part[size_t(whole.node_cells[size_t(whole.node_cell_offset[size_t(n)])])];
  };
  for (mesh::Index n : others) {
    local_node[size_t(n)] = mesh::Index(raw.nodes.size());
    raw.nodes.push_back(whole.x[size_t(n)]);
    s.global_node.push_back(n);
  }
  for (mesh::Index n : s.global_node) s.node_owner.push_back(node_owner(n));
  for (mesh::Index c : s.global_cell) {
    std::array<mesh::Index, 4> t{};
    for (int k = 0; k < 4; ++k) t[size_t(k)] = local_node[size_t(whole.cell_nodes[size_t(c)][size_t(k)])];
    raw.tets.push_back(t);
  }
  auto local_face = [&](mesh::Index f) {
    std::array<mesh::Index, 3> v{};
    for (int k = 0; k < 3; ++k) v[size_t(k)] = local_node[size_t(whole.face_nodes[size_t(f)][size_t(k)])];
    return v;
  };
  // The mesh's own boundary faces of the piece's cells, with their tags; and the faces the piece
  // cuts (one cell in it, one not), closed as far field.
  for (mesh::Index f = 0; f < whole.n_faces(); ++f) {
    const bool in_owner = local_cell[size_t(whole.face_owner[size_t(f)])] >= 0;
    if (f >= whole.n_interior_faces) {
      if (!in_owner) continue;
      raw.boundary_faces.push_back(local_face(f));
      raw.boundary_tags.push_back(whole.boundary_tag[size_t(f - whole.n_interior_faces)]);
    } else if (in_owner != (local_cell[size_t(whole.face_neighbour[size_t(f)])] >= 0)) {
      raw.boundary_faces.push_back(local_face(f));
      raw.boundary_tags.push_back(mesh::kFarField);
    }
  }
  s.mesh = mesh::TetMesh::build(std::move(raw), "part " + std::to_string(part_id), false);
  return s;
}

}  // namespace ft::parallel

#pragma once
// One part's piece of a partitioned mesh: the cells it owns and the ghost cells round them, as a
// TetMesh of its own on which the serial residual runs unchanged.
//
// Which ghosts. The residual of an owned cell c (flow/residual.hpp) sums the fluxes on its faces;
// each takes the reconstructed states of c and of its face neighbour n (eqs. 8-9). c's needs the
// nodal values at c's nodes (Frink's average over every cell round a node) and the limiter's
// bounds from c's face neighbours; n's the same of n. So the piece holds the face ghosts (the
// face neighbours of owned cells) and every cell that shares a node with an owned cell or a face
// ghost: then every value an owned cell's residual reads is computed from cells that are all
// present. Cells are numbered owned first, then the face ghosts, then the other ghosts (each
// group in the whole mesh's order), and the nodes of owned cells and face ghosts first, so that
// a residual restricted to them (flow::Residual::set_computed_cells) computes the nodal averages
// of those nodes, the limiter of those cells and the fluxes of the owned cells' faces only: the
// ghosts cost little but memory. The order of each
// cell's sum is the whole mesh's; a nodal average's sum may run in another order (the owned
// residuals then agree to rounding, not bit for bit). The ghosts' own residuals are not computed
// (zero); each stage takes their states from their owners (parallel/halo.hpp).
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace ft::parallel {

// What a cell of the whole mesh is to a part's piece.
enum PieceRole : signed char { kOutside = -1, kOwned = 0, kFaceGhost = 1, kNodeGhost = 2 };

struct SubMesh {
  mesh::TetMesh mesh;                    // owned cells, face ghosts, node ghosts
  std::vector<mesh::Index> global_cell;  // per local cell: its index in the whole mesh
  std::vector<mesh::Index> global_node;  // per local node
  std::vector<int> owner;                // per local cell: the part that owns it
  // Per local node: the part that owns it, the owner of its lowest-numbered cell in the whole
  // mesh. That part's piece holds every cell round the node (it is a node of an owned cell), so
  // a node-wise iteration (the spring analogy's Jacobi sweeps) is exact there.
  std::vector<int> node_owner;
  int part = 0;
  mesh::Index n_owned = 0;
  mesh::Index n_computed = 0;        // owned and face ghosts: the cells whose limited face values are computed
  mesh::Index n_computed_nodes = 0;  // their nodes, numbered first: the nodal averages computed
  mesh::Index n_ghosts() const { return mesh.n_cells() - n_owned; }
  bool owned(mesh::Index c) const { return c < n_owned; }
};

// Per cell of the whole mesh, its role in part_id's piece. complete = false leaves out the cells
// that only share a node with a face ghost (the tests' negative control: the face ghosts'
// reconstruction then lacks cells).
std::vector<signed char> piece_roles(const mesh::TetMesh& whole, const std::vector<int>& part, int part_id,
                                     bool complete = true);

// The piece of `part_id` under the partition `part` (partition.hpp). Throws
// std::invalid_argument if part_id owns no cell.
SubMesh extract_sub_mesh(const mesh::TetMesh& whole, const std::vector<int>& part, int part_id, bool complete = true);

}  // namespace ft::parallel

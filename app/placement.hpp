#pragma once
// Where a run's cells are computed: in one process the whole mesh; under mpirun each rank's piece
// of it (METIS's partition, parallel/sub_mesh.hpp) with the MPI exchange between the pieces. The
// commands solve on mesh() with distribution() and write their outputs through here: text and
// summaries from rank 0, fields as one .vtu or as a .pvtu over every rank's piece, binary states
// (checkpoints, steady starts) as one file per rank.
#include <memory>
#include <string>
#include <vector>

#include "flow/gas.hpp"
#include "io/vtu_fields.hpp"
#include "mesh/tet_mesh.hpp"
#include "parallel/distribution.hpp"
#include "parallel/sub_mesh.hpp"
#include "ranks.hpp"

namespace ft::app {

class Placement {
 public:
  // Partitions `whole` when this is one of several ranks (collective then). Keeps a reference.
  explicit Placement(const mesh::TetMesh& whole);
  const mesh::TetMesh& whole() const { return whole_; }
  // The cells computed here: the whole mesh, or the piece (owned cells first, then ghosts).
  const mesh::TetMesh& mesh() const { return d_ ? piece_.mesh : whole_; }
  parallel::Distribution* distribution() const { return d_.get(); }
  const parallel::SubMesh& piece() const { return piece_; }  // (distributed: this rank's)
  bool root() const { return ranks().root(); }
  // What this process writes of a field: all cells, or the piece's owned ones.
  mesh::Index owned_cells() const { return d_ ? piece_.n_owned : whole_.n_cells(); }
  // Per cell of mesh(): the whole mesh's values on rank 0 (elsewhere empty); v itself in one process.
  template <class T>
  std::vector<T> on_root(const std::vector<T>& v) const {
    return d_ ? d_->gather_owned(v) : v;
  }
  template <class T>
  std::vector<T> nodes_on_root(const std::vector<T>& v) const {
    return d_ ? d_->gather_owned_nodes(v) : v;
  }
  // Volume fields or the body surface at `path` (a .vtu): in one process that file; distributed,
  // every rank's piece (piece_path) and, from rank 0, the .pvtu over them beside `path`, once
  // all are written. Returns the file written (path, or its .pvtu). m, q and the optional arrays
  // are per cell of mesh() (m moved with it). Collective; a write that fails on one rank throws
  // on all.
  std::string write_fields(const std::string& path, const mesh::TetMesh& m, const std::vector<flow::State>& q,
                           const flow::FreeStream& fs, const std::vector<int32_t>* fallback_steps = nullptr,
                           const std::vector<double>* density_residual = nullptr) const;
  std::string write_surface(const std::string& path, const mesh::TetMesh& m,
                            const std::vector<double>& boundary_pressure, const flow::FreeStream& fs) const;
  // f(mesh, q) on rank 0 with the whole mesh as `moved` has moved it and the whole state q (both
  // per cell of mesh()): for what needs the whole field (where the worst cell is, the shock).
  // Collective.
  template <class F>
  void with_whole(const mesh::TetMesh& moved, const std::vector<flow::State>& q, const F& f) const {
    if (!d_) {
      f(moved, q);
      return;
    }
    std::vector<mesh::Vec3> x = nodes_on_root(moved.x);
    const std::vector<flow::State> whole_q = on_root(q);
    if (!root()) return;
    mesh::TetMesh m = whole_;
    m.x = std::move(x);
    m.update_geometry();
    f(m, whole_q);
  }

 private:
  // Runs `write` (this rank's file), then, once every rank has written, the .pvtu.
  template <class Write>
  std::string write_pieces(const std::string& path, const Write& write) const;
  const mesh::TetMesh& whole_;
  parallel::SubMesh piece_;
  std::unique_ptr<parallel::Distribution> d_;
};

// A file's name for this rank (a binary state: a checkpoint, a steady start; a field's piece):
// `path` in one process, else <folder>/pieces/<stem>_<rank>_of_<ranks><ext>.
std::string piece_path(const std::string& path);
// A path's .vtu name with .pvtu in its place (the name of a distributed run's field file).
std::string pvtu_name(const std::string& vtu_path);

}  // namespace ft::app

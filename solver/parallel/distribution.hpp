#pragma once
// What a solver needs to know of the other ranks of a distributed run: which of its cells it owns
// (the rest are ghosts, sub_mesh.hpp), how to take the ghosts' values from their owners, and sums
// over the ranks. A run in one process has no Distribution (a null pointer wherever one is
// taken); parallel/halo.hpp is the MPI implementation.
#include <string>
#include <type_traits>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace ft::parallel {

class Distribution {
 public:
  virtual ~Distribution() = default;
  // v[c] of every ghost cell c from the rank that owns it; owned values are sent, not changed.
  template <class T>
  void exchange(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    exchange_bytes(v.data(), sizeof(T));
  }
  // v[n] of every node n this rank does not own (SubMesh::node_owner) from the rank that does.
  // (Eigen's fixed-size vectors are plain arrays of doubles, copied as bytes, though Eigen
  // declares their copy operations.)
  template <class T>
  void exchange_nodes(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T> || std::is_same_v<T, mesh::Vec3>);
    exchange_node_bytes(v.data(), sizeof(T));
  }
  // Sums and maxima over the ranks, in place (every rank gets the result).
  virtual void sum(double* x, int n) const = 0;
  virtual void max(double* x, int n) const = 0;
  double sum(double x) const {
    sum(&x, 1);
    return x;
  }
  double max(double x) const {
    max(&x, 1);
    return x;
  }
  // Whether any rank says yes (every rank gets the answer): for decisions that one rank makes
  // and all must act on together (a failed write, a stop signal). Collective.
  bool any(bool yes) const { return max(yes ? 1.0 : 0.0) > 0; }
  // The text of the lowest rank whose `mine` is not empty (what went wrong there), on every rank;
  // empty if no rank has one. Collective: a failure one rank finds stops all with its message.
  virtual std::string first_text(const std::string& mine) const = 0;
  // The owned cells' values v[c], c < owned_cells(), placed in the whole mesh's order on rank 0
  // (empty elsewhere): for outputs that need the whole field. Collective.
  template <class T>
  std::vector<T> gather_owned(const std::vector<T>& v) const {
    static_assert(std::is_trivially_copyable_v<T> || std::is_same_v<T, mesh::Vec3>);
    std::vector<T> whole(rank() == 0 ? size_t(global_cells_) : 0);
    gather_bytes(false, v.data(), sizeof(T), whole.data());
    return whole;
  }
  // The same for the nodes this rank owns (SubMesh::node_owner), on rank 0 per node of the whole mesh.
  template <class T>
  std::vector<T> gather_owned_nodes(const std::vector<T>& v) const {
    static_assert(std::is_trivially_copyable_v<T> || std::is_same_v<T, mesh::Vec3>);
    std::vector<T> whole(rank() == 0 ? size_t(global_nodes_) : 0);
    gather_bytes(true, v.data(), sizeof(T), whole.data());
    return whole;
  }
  // The piece's cells are numbered owned first, then the face ghosts (sub_mesh.hpp).
  bool owned(mesh::Index c) const { return c < owned_cells_; }
  // Keeps the owned cells of a list that a local decision made (cells an update cut back: a
  // ghost's is its owner's to decide), and returns their number over all ranks, so that every
  // rank acts on it together. Collective.
  long keep_owned(std::vector<mesh::Index>& cells) const {
    std::erase_if(cells, [this](mesh::Index c) { return !owned(c); });
    return long(sum(double(cells.size())));
  }
  mesh::Index owned_cells() const { return owned_cells_; }
  mesh::Index computed_cells() const { return computed_cells_; }  // owned and face ghosts
  mesh::Index computed_nodes() const { return computed_nodes_; }  // their nodes, numbered first
  long global_cells() const { return global_cells_; }
  long global_nodes() const { return global_nodes_; }
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  // Wall seconds spent in the exchanges and reductions so far: the messages and the waiting for
  // the slower ranks (imbalance shows here).
  virtual double communication_seconds() const = 0;

 protected:
  virtual void exchange_bytes(void* data, size_t element_bytes) = 0;
  virtual void exchange_node_bytes(void* data, size_t element_bytes) = 0;
  // Of cells (nodes = false) or nodes: the owned items' elements into `whole` on rank 0.
  virtual void gather_bytes(bool nodes, const void* local, size_t element_bytes, void* whole) const = 0;
  mesh::Index owned_cells_ = 0, computed_cells_ = 0, computed_nodes_ = 0;
  long global_cells_ = 0, global_nodes_ = 0;
};

}  // namespace ft::parallel

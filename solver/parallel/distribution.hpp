#pragma once
// What a solver needs to know of the other ranks of a distributed run: which of its cells it owns
// (the rest are ghosts, sub_mesh.hpp), how to take the ghosts' values from their owners, and sums
// over the ranks. A run in one process has no Distribution (a null pointer wherever one is
// taken); parallel/halo.hpp is the MPI implementation.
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
  virtual int rank() const = 0;
  virtual int ranks() const = 0;

 protected:
  virtual void exchange_bytes(void* data, size_t element_bytes) = 0;
  virtual void exchange_node_bytes(void* data, size_t element_bytes) = 0;
  mesh::Index owned_cells_ = 0, computed_cells_ = 0, computed_nodes_ = 0;
  long global_cells_ = 0;
};

}  // namespace ft::parallel

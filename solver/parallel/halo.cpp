#include "halo.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>

namespace ft::parallel {

Halo::Halo(MPI_Comm comm, const SubMesh& piece) : comm_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &ranks_);
  owned_cells_ = piece.n_owned, computed_cells_ = piece.n_computed, computed_nodes_ = piece.n_computed_nodes;
  long owned = piece.n_owned;
  MPI_Allreduce(&owned, &global_cells_, 1, MPI_LONG, MPI_SUM, comm_);
  if (piece.part != rank_)
    throw std::invalid_argument("rank " + std::to_string(rank_) + " was given the piece of part " +
                                std::to_string(piece.part));
  // What this rank receives: its ghosts, by owner, in local (= global) order.
  std::map<int, std::vector<mesh::Index>> recv;
  for (mesh::Index c = 0; c < piece.mesh.n_cells(); ++c)
    if (!piece.owned(c)) recv[piece.owner[size_t(c)]].push_back(c);
  // Tell each owner which of its cells this rank needs (as global ids).
  std::vector<int> want(size_t(ranks_), 0), asked(size_t(ranks_), 0);
  for (const auto& [r, cells] : recv) want[size_t(r)] = int(cells.size());
  MPI_Alltoall(want.data(), 1, MPI_INT, asked.data(), 1, MPI_INT, comm_);
  std::vector<int> want_off(size_t(ranks_) + 1, 0), asked_off(size_t(ranks_) + 1, 0);
  for (int r = 0; r < ranks_; ++r)
    want_off[size_t(r) + 1] = want_off[size_t(r)] + want[size_t(r)],
                         asked_off[size_t(r) + 1] = asked_off[size_t(r)] + asked[size_t(r)];
  std::vector<mesh::Index> want_ids(size_t(want_off.back())), asked_ids(size_t(asked_off.back()));
  for (const auto& [r, cells] : recv)
    for (size_t i = 0; i < cells.size(); ++i)
      want_ids[size_t(want_off[size_t(r)]) + i] = piece.global_cell[size_t(cells[i])];
  static_assert(sizeof(mesh::Index) == sizeof(int));
  MPI_Alltoallv(want_ids.data(), want.data(), want_off.data(), MPI_INT, asked_ids.data(), asked.data(),
                asked_off.data(), MPI_INT, comm_);
  for (int r = 0; r < ranks_; ++r) {
    if (want[size_t(r)] == 0 && asked[size_t(r)] == 0) continue;
    Link l;
    l.rank = r;
    if (auto it = recv.find(r); it != recv.end()) l.recv = it->second;
    for (int i = asked_off[size_t(r)]; i < asked_off[size_t(r) + 1]; ++i) {
      const mesh::Index g = asked_ids[size_t(i)];
      const auto owned_end = piece.global_cell.begin() + piece.n_owned;  // (in the whole mesh's order)
      const auto at = std::lower_bound(piece.global_cell.begin(), owned_end, g);
      if (at == owned_end || *at != g)
        throw std::runtime_error("rank " + std::to_string(r) + " asks rank " + std::to_string(rank_) + " for cell " +
                                 std::to_string(g) + ", which it does not own");
      l.send.push_back(mesh::Index(at - piece.global_cell.begin()));
    }
    l.send_offset = send_count_, l.recv_offset = recv_count_;
    send_count_ += l.send.size(), recv_count_ += l.recv.size();
    links_.push_back(std::move(l));
  }
  requests_.resize(2 * links_.size());
}

void Halo::exchange_bytes(void* bytes, size_t element_bytes) {
  auto* data = static_cast<unsigned char*>(bytes);
  if (send_buffer_.size() < send_count_ * element_bytes) send_buffer_.resize(send_count_ * element_bytes);
  if (recv_buffer_.size() < recv_count_ * element_bytes) recv_buffer_.resize(recv_count_ * element_bytes);
  const int tag = 7;
  for (size_t i = 0; i < links_.size(); ++i) {
    const Link& l = links_[i];
    MPI_Irecv(recv_buffer_.data() + l.recv_offset * element_bytes, int(l.recv.size() * element_bytes), MPI_BYTE, l.rank,
              tag, comm_, &requests_[2 * i]);
  }
  for (size_t i = 0; i < links_.size(); ++i) {
    const Link& l = links_[i];
    unsigned char* out = send_buffer_.data() + l.send_offset * element_bytes;
    for (size_t k = 0; k < l.send.size(); ++k)
      std::memcpy(out + k * element_bytes, data + size_t(l.send[k]) * element_bytes, element_bytes);
    MPI_Isend(out, int(l.send.size() * element_bytes), MPI_BYTE, l.rank, tag, comm_, &requests_[2 * i + 1]);
  }
  MPI_Waitall(int(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  for (const Link& l : links_) {
    const unsigned char* in = recv_buffer_.data() + l.recv_offset * element_bytes;
    for (size_t k = 0; k < l.recv.size(); ++k)
      std::memcpy(data + size_t(l.recv[k]) * element_bytes, in + k * element_bytes, element_bytes);
  }
}

void Halo::sum(double* x, int n) const { MPI_Allreduce(MPI_IN_PLACE, x, n, MPI_DOUBLE, MPI_SUM, comm_); }
void Halo::max(double* x, int n) const { MPI_Allreduce(MPI_IN_PLACE, x, n, MPI_DOUBLE, MPI_MAX, comm_); }

}  // namespace ft::parallel

#include "halo.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace ft::parallel {

Halo::Halo(MPI_Comm comm, const SubMesh& piece) : comm_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &ranks_);
  if (piece.part != rank_)
    throw std::invalid_argument("rank " + std::to_string(rank_) + " was given the piece of part " +
                                std::to_string(piece.part));
  owned_cells_ = piece.n_owned, computed_cells_ = piece.n_computed, computed_nodes_ = piece.n_computed_nodes;
  long owned = piece.n_owned;
  MPI_Allreduce(&owned, &global_cells_, 1, MPI_LONG, MPI_SUM, comm_);
  cells_ = make_plan(piece.global_cell, piece.owner);
  nodes_ = make_plan(piece.global_node, piece.node_owner);
  requests_.resize(2 * std::max(cells_.links.size(), nodes_.links.size()));
}

Halo::Plan Halo::make_plan(const std::vector<mesh::Index>& global, const std::vector<int>& owner) const {
  // What this rank receives: the items others own, by owner, in local order; and the items it
  // owns, by global id, to answer the others.
  std::map<int, std::vector<mesh::Index>> recv;
  std::vector<std::pair<mesh::Index, mesh::Index>> mine;  // (global, local)
  for (mesh::Index i = 0; i < mesh::Index(global.size()); ++i) {
    if (owner[size_t(i)] == rank_)
      mine.emplace_back(global[size_t(i)], i);
    else
      recv[owner[size_t(i)]].push_back(i);
  }
  std::sort(mine.begin(), mine.end());
  // Tell each owner which of its items this rank needs (as global ids).
  std::vector<int> want(size_t(ranks_), 0), asked(size_t(ranks_), 0);
  for (const auto& [r, items] : recv) want[size_t(r)] = int(items.size());
  MPI_Alltoall(want.data(), 1, MPI_INT, asked.data(), 1, MPI_INT, comm_);
  std::vector<int> want_off(size_t(ranks_) + 1, 0), asked_off(size_t(ranks_) + 1, 0);
  for (int r = 0; r < ranks_; ++r) {
    want_off[size_t(r) + 1] = want_off[size_t(r)] + want[size_t(r)];
    asked_off[size_t(r) + 1] = asked_off[size_t(r)] + asked[size_t(r)];
  }
  std::vector<mesh::Index> want_ids(size_t(want_off.back())), asked_ids(size_t(asked_off.back()));
  for (const auto& [r, items] : recv)
    for (size_t i = 0; i < items.size(); ++i) want_ids[size_t(want_off[size_t(r)]) + i] = global[size_t(items[i])];
  static_assert(sizeof(mesh::Index) == sizeof(int));
  MPI_Alltoallv(want_ids.data(), want.data(), want_off.data(), MPI_INT, asked_ids.data(), asked.data(),
                asked_off.data(), MPI_INT, comm_);
  Plan plan;
  for (int r = 0; r < ranks_; ++r) {
    if (want[size_t(r)] == 0 && asked[size_t(r)] == 0) continue;
    Link l;
    l.rank = r;
    if (auto it = recv.find(r); it != recv.end()) l.recv = it->second;
    for (int i = asked_off[size_t(r)]; i < asked_off[size_t(r) + 1]; ++i) {
      const mesh::Index g = asked_ids[size_t(i)];
      const auto at = std::lower_bound(mine.begin(), mine.end(), std::make_pair(g, mesh::Index(-1)));
      if (at == mine.end() || at->first != g)
        throw std::runtime_error("rank " + std::to_string(r) + " asks rank " + std::to_string(rank_) + " for item " +
                                 std::to_string(g) + ", which it does not own");
      l.send.push_back(at->second);
    }
    l.send_offset = plan.send_count, l.recv_offset = plan.recv_count;
    plan.send_count += l.send.size(), plan.recv_count += l.recv.size();
    plan.links.push_back(std::move(l));
  }
  return plan;
}

void Halo::run(Plan& plan, unsigned char* data, size_t element_bytes) {
  const double t0 = MPI_Wtime();
  if (send_buffer_.size() < plan.send_count * element_bytes) send_buffer_.resize(plan.send_count * element_bytes);
  if (recv_buffer_.size() < plan.recv_count * element_bytes) recv_buffer_.resize(plan.recv_count * element_bytes);
  const int tag = 7;
  const size_t n = plan.links.size();
  for (size_t i = 0; i < n; ++i) {
    const Link& l = plan.links[i];
    MPI_Irecv(recv_buffer_.data() + l.recv_offset * element_bytes, int(l.recv.size() * element_bytes), MPI_BYTE, l.rank,
              tag, comm_, &requests_[2 * i]);
  }
  for (size_t i = 0; i < n; ++i) {
    const Link& l = plan.links[i];
    unsigned char* out = send_buffer_.data() + l.send_offset * element_bytes;
    for (size_t k = 0; k < l.send.size(); ++k)
      std::memcpy(out + k * element_bytes, data + size_t(l.send[k]) * element_bytes, element_bytes);
    MPI_Isend(out, int(l.send.size() * element_bytes), MPI_BYTE, l.rank, tag, comm_, &requests_[2 * i + 1]);
  }
  MPI_Waitall(int(2 * n), requests_.data(), MPI_STATUSES_IGNORE);
  for (const Link& l : plan.links) {
    const unsigned char* in = recv_buffer_.data() + l.recv_offset * element_bytes;
    for (size_t k = 0; k < l.recv.size(); ++k)
      std::memcpy(data + size_t(l.recv[k]) * element_bytes, in + k * element_bytes, element_bytes);
  }
  seconds_ += MPI_Wtime() - t0;
}

void Halo::exchange_bytes(void* data, size_t element_bytes) {
  run(cells_, static_cast<unsigned char*>(data), element_bytes);
}
void Halo::exchange_node_bytes(void* data, size_t element_bytes) {
  run(nodes_, static_cast<unsigned char*>(data), element_bytes);
}

void Halo::sum(double* x, int n) const {
  const double t0 = MPI_Wtime();
  MPI_Allreduce(MPI_IN_PLACE, x, n, MPI_DOUBLE, MPI_SUM, comm_);
  seconds_ += MPI_Wtime() - t0;
}
void Halo::max(double* x, int n) const {
  const double t0 = MPI_Wtime();
  MPI_Allreduce(MPI_IN_PLACE, x, n, MPI_DOUBLE, MPI_MAX, comm_);
  seconds_ += MPI_Wtime() - t0;
}

}  // namespace ft::parallel

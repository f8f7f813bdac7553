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
  gather_cells_ = make_gather(piece.global_cell, piece.owner);
  gather_nodes_ = make_gather(piece.global_node, piece.node_owner);
  long nodes = long(gather_nodes_.local.size());
  MPI_Allreduce(&nodes, &global_nodes_, 1, MPI_LONG, MPI_SUM, comm_);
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

Halo::Gather Halo::make_gather(const std::vector<mesh::Index>& global, const std::vector<int>& owner) const {
  Gather g;
  std::vector<mesh::Index> ids;
  for (mesh::Index i = 0; i < mesh::Index(global.size()); ++i)
    if (owner[size_t(i)] == rank_) g.local.push_back(i), ids.push_back(global[size_t(i)]);
  int n = int(ids.size());
  if (rank_ == 0) g.counts.resize(size_t(ranks_));
  MPI_Gather(&n, 1, MPI_INT, g.counts.data(), 1, MPI_INT, 0, comm_);
  std::vector<int> offsets;
  if (rank_ == 0) {
    offsets.resize(size_t(ranks_), 0);
    for (int r = 1; r < ranks_; ++r) offsets[size_t(r)] = offsets[size_t(r) - 1] + g.counts[size_t(r) - 1];
    g.global.resize(size_t(offsets.back() + g.counts.back()));
  }
  MPI_Gatherv(ids.data(), n, MPI_INT, g.global.data(), g.counts.data(), offsets.data(), MPI_INT, 0, comm_);
  return g;
}

void Halo::gather_bytes(bool nodes, const void* local, size_t element_bytes, void* whole) const {
  const double t0 = MPI_Wtime();
  const Gather& g = nodes ? gather_nodes_ : gather_cells_;
  // A one-off for outputs: its buffers are its own, not the time loop's.
  std::vector<unsigned char> packed(g.local.size() * element_bytes), all;
  for (size_t k = 0; k < g.local.size(); ++k)
    std::memcpy(packed.data() + k * element_bytes,
                static_cast<const unsigned char*>(local) + size_t(g.local[k]) * element_bytes, element_bytes);
  std::vector<int> counts, offsets;
  if (rank_ == 0) {
    all.resize(g.global.size() * element_bytes);
    counts.resize(size_t(ranks_)), offsets.resize(size_t(ranks_), 0);
    for (int r = 0; r < ranks_; ++r) {
      counts[size_t(r)] = int(size_t(g.counts[size_t(r)]) * element_bytes);
      if (r > 0) offsets[size_t(r)] = offsets[size_t(r) - 1] + counts[size_t(r) - 1];
    }
  }
  MPI_Gatherv(packed.data(), int(packed.size()), MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, 0,
              comm_);
  if (rank_ == 0)
    for (size_t k = 0; k < g.global.size(); ++k)
      std::memcpy(static_cast<unsigned char*>(whole) + size_t(g.global[k]) * element_bytes,
                  all.data() + k * element_bytes, element_bytes);
  seconds_ += MPI_Wtime() - t0;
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
std::string Halo::first_text(const std::string& mine) const {
  const double t0 = MPI_Wtime();
  int from = mine.empty() ? ranks_ : rank_, first = ranks_;
  MPI_Allreduce(&from, &first, 1, MPI_INT, MPI_MIN, comm_);
  std::string text;
  if (first < ranks_) {
    long n = long(mine.size());
    MPI_Bcast(&n, 1, MPI_LONG, first, comm_);
    text = rank_ == first ? mine : std::string(size_t(n), ' ');
    MPI_Bcast(text.data(), int(n), MPI_CHAR, first, comm_);
  }
  seconds_ += MPI_Wtime() - t0;
  return text;
}

void Halo::max(double* x, int n) const {
  const double t0 = MPI_Wtime();
  MPI_Allreduce(MPI_IN_PLACE, x, n, MPI_DOUBLE, MPI_MAX, comm_);
  seconds_ += MPI_Wtime() - t0;
}

}  // namespace ft::parallel

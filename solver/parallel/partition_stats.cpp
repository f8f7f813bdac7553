#include "partition_stats.hpp"

#include <algorithm>
#include <set>

namespace ft::parallel {

PartitionStats partition_stats(const mesh::TetMesh& m, const std::vector<int>& part, int parts) {
  PartitionStats s;
  s.parts = parts;
  s.cells = m.n_cells();
  s.per_part.assign(size_t(parts), {});
  for (mesh::Index c = 0; c < m.n_cells(); ++c) ++s.per_part[size_t(part[size_t(c)])].owned;
  for (mesh::Index f = 0; f < m.n_interior_faces; ++f) {
    const int a = part[size_t(m.face_owner[size_t(f)])], b = part[size_t(m.face_neighbour[size_t(f)])];
    if (a != b) ++s.per_part[size_t(a)].cut_faces, ++s.per_part[size_t(b)].cut_faces;
  }
  for (int p = 0; p < parts; ++p) {
    const std::vector<signed char> role = piece_roles(m, part, p);
    std::set<int> from;
    PartStats& ps = s.per_part[size_t(p)];
    for (mesh::Index c = 0; c < m.n_cells(); ++c) {
      if (role[size_t(c)] <= kOwned) continue;
      ++ps.ghosts;
      if (role[size_t(c)] == kFaceGhost) ++ps.face_ghosts;
      from.insert(part[size_t(c)]);
      ++s.per_part[size_t(part[size_t(c)])].sent;
    }
    ps.neighbours = int(from.size());
  }
  return s;
}

namespace {
// The largest, or the mean over the parts, of what f gives of each part.
template <class F>
double largest(const std::vector<PartStats>& parts, F f) {
  double v = 0;
  for (const PartStats& p : parts) v = std::max(v, double(f(p)));
  return v;
}
template <class F>
double mean(const std::vector<PartStats>& parts, F f) {
  double v = 0;
  for (const PartStats& p : parts) v += double(f(p));
  return v / double(parts.size());
}
}  // namespace

double PartitionStats::mean_owned() const { return double(cells) / parts; }
long PartitionStats::max_owned() const {
  return long(largest(per_part, [](const PartStats& p) { return p.owned; }));
}
double PartitionStats::mean_ghost_ratio() const {
  return mean(per_part, [](const PartStats& p) { return double(p.ghosts) / double(p.owned); });
}
double PartitionStats::work_imbalance() const {
  return largest(per_part, [](const PartStats& p) { return p.owned + p.face_ghosts; }) / mean_owned();
}
double PartitionStats::mean_neighbours() const {
  return mean(per_part, [](const PartStats& p) { return p.neighbours; });
}
int PartitionStats::max_neighbours() const {
  return int(largest(per_part, [](const PartStats& p) { return p.neighbours; }));
}
double PartitionStats::mean_sent() const {
  return mean(per_part, [](const PartStats& p) { return p.sent; });
}
long PartitionStats::max_received() const {
  return long(largest(per_part, [](const PartStats& p) { return p.ghosts; }));
}

}  // namespace ft::parallel

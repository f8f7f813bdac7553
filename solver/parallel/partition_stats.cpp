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

double PartitionStats::mean_owned() const { return double(cells) / parts; }
long PartitionStats::max_owned() const {
  long v = 0;
  for (const PartStats& p : per_part) v = std::max(v, p.owned);
  return v;
}
double PartitionStats::mean_ghost_ratio() const {
  double v = 0;
  for (const PartStats& p : per_part) v += double(p.ghosts) / double(p.owned);
  return v / parts;
}
double PartitionStats::work_imbalance() const {
  long v = 0;
  for (const PartStats& p : per_part) v = std::max(v, p.owned + p.face_ghosts);
  return double(v) / mean_owned();
}
double PartitionStats::mean_neighbours() const {
  double v = 0;
  for (const PartStats& p : per_part) v += p.neighbours;
  return v / parts;
}
int PartitionStats::max_neighbours() const {
  int v = 0;
  for (const PartStats& p : per_part) v = std::max(v, p.neighbours);
  return v;
}
double PartitionStats::mean_sent() const {
  double v = 0;
  for (const PartStats& p : per_part) v += double(p.sent);
  return v / parts;
}
long PartitionStats::max_received() const {
  long v = 0;
  for (const PartStats& p : per_part) v = std::max(v, p.ghosts);
  return v;
}

}  // namespace ft::parallel

#include "tet_mesh.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <numeric>
#include <sstream>

#include "renumber.hpp"

namespace ft::mesh {

const char* boundary_tag_name(int32_t tag) {
  switch (tag) {
    case kBody:
      return "body";
    case kFarField:
      return "farfield";
    default:
      return "unknown";
  }
}

double tet_signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

namespace {

std::string fmt_point(const Vec3& p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

std::string fmt_nodes(const std::array<Index, 3>& n) {
  return std::to_string(n[0]) + " " + std::to_string(n[1]) + " " + std::to_string(n[2]);
}

std::array<Index, 3> sorted3(std::array<Index, 3> a) {
  std::sort(a.begin(), a.end());
  return a;
}

void validate_and_orient(RawMesh& raw, const std::string& src, Index& reoriented) {
  if (raw.tets.empty()) throw MeshError(src + ": the mesh has no tetrahedra");
  if (raw.boundary_tags.size() != raw.boundary_faces.size())
    throw MeshError(src + ": " + std::to_string(raw.boundary_faces.size()) + " boundary faces but " +
                    std::to_string(raw.boundary_tags.size()) + " tags");
  // Ids are 32-bit in the solver: a larger mesh is refused, not wrapped round.
  if (raw.nodes.size() > size_t(INT32_MAX) || raw.tets.size() > size_t(INT32_MAX) / 4)
    throw MeshError(src + ": " + std::to_string(raw.nodes.size()) + " nodes and " + std::to_string(raw.tets.size()) +
                    " cells; the solver takes at most 2^31 - 1 nodes and 2^29 cells");
  const Index nn = Index(raw.nodes.size());
  for (Index i = 0; i < nn; ++i)
    if (!raw.nodes[i].allFinite())
      throw MeshError(src + ": node " + std::to_string(i) + " has a non-finite coordinate");
  for (size_t c = 0; c < raw.tets.size(); ++c) {
    auto& t = raw.tets[c];
    for (int k = 0; k < 4; ++k) {
      if (t[k] < 0 || t[k] >= nn)
        throw MeshError(src + ": cell " + std::to_string(c) + " refers to node " + std::to_string(t[k]) +
                        ", outside 0.." + std::to_string(nn - 1));
      for (int l = 0; l < k; ++l)
        if (t[k] == t[l])
          throw MeshError(src + ": cell " + std::to_string(c) + " repeats node " + std::to_string(t[k]));
    }
    const Vec3 &a = raw.nodes[t[0]], &b = raw.nodes[t[1]], &cc = raw.nodes[t[2]], &d = raw.nodes[t[3]];
    const double v = tet_signed_volume(a, b, cc, d);
    const double h =
        std::max({(b - a).norm(), (cc - a).norm(), (d - a).norm(), (cc - b).norm(), (d - b).norm(), (d - cc).norm()});
    if (!(std::abs(v) > 1e-12 * h * h * h))
      throw MeshError(src + ": cell " + std::to_string(c) + " at " + fmt_point(0.25 * (a + b + cc + d)) +
                      " is degenerate (volume " + std::to_string(v) + ")");
    if (v < 0) {
      std::swap(t[2], t[3]);
      ++reoriented;
    }
  }
  // A tag indexes the solver's table of boundary conditions: only the two it has.
  for (size_t f = 0; f < raw.boundary_tags.size(); ++f)
    if (raw.boundary_tags[f] != kBody && raw.boundary_tags[f] != kFarField)
      throw MeshError(src + ": boundary face " + std::to_string(f) + " has tag " +
                      std::to_string(raw.boundary_tags[f]) + "; tags are 1 (body) and 2 (farfield)");
  for (size_t f = 0; f < raw.boundary_faces.size(); ++f)
    for (Index n : raw.boundary_faces[f])
      if (n < 0 || n >= nn)
        throw MeshError(src + ": boundary face " + std::to_string(f) + " refers to node " + std::to_string(n) +
                        ", outside 0.." + std::to_string(nn - 1));
}

// Renumber cells and nodes along a Morton curve; drops nodes that no cell uses.
void renumber_raw(RawMesh& raw, bool by_morton) {
  const Index nc = Index(raw.tets.size());
  std::vector<Index> cell_order(nc);
  std::iota(cell_order.begin(), cell_order.end(), 0);
  if (by_morton) {
    std::vector<Vec3> centroid(nc);
    for (Index c = 0; c < nc; ++c) {
      const auto& t = raw.tets[c];
      centroid[c] = 0.25 * (raw.nodes[t[0]] + raw.nodes[t[1]] + raw.nodes[t[2]] + raw.nodes[t[3]]);
    }
    cell_order = morton_order(centroid);
  }
  std::vector<char> used(raw.nodes.size(), 0);
  for (const auto& t : raw.tets)
    for (Index n : t) used[n] = 1;
  std::vector<Index> kept;
  for (Index n = 0; n < Index(raw.nodes.size()); ++n)
    if (used[n]) kept.push_back(n);
  std::vector<Index> node_order(kept.size());
  std::iota(node_order.begin(), node_order.end(), 0);
  if (by_morton) {
    std::vector<Vec3> pos(kept.size());
    for (size_t i = 0; i < kept.size(); ++i) pos[i] = raw.nodes[kept[i]];
    node_order = morton_order(pos);
  }
  std::vector<Index> new_id(raw.nodes.size(), -1);
  std::vector<Vec3> nodes(kept.size());
  for (size_t i = 0; i < node_order.size(); ++i) {
    const Index old = kept[node_order[i]];
    new_id[old] = Index(i);
    nodes[i] = raw.nodes[old];
  }
  std::vector<std::array<Index, 4>> tets(nc);
  for (Index c = 0; c < nc; ++c)
    for (int k = 0; k < 4; ++k) tets[c][k] = new_id[raw.tets[cell_order[c]][k]];
  for (size_t f = 0; f < raw.boundary_faces.size(); ++f)
    for (auto& n : raw.boundary_faces[f]) {
      if (new_id[n] < 0)
        throw MeshError("boundary face " + std::to_string(f) + " uses node " + std::to_string(n) +
                        ", which belongs to no cell");
      n = new_id[n];
    }
  raw.nodes = std::move(nodes);
  raw.tets = std::move(tets);
}

struct FaceKey {
  std::array<Index, 3> sorted;
  Index cell;
  int8_t local;
  bool operator<(const FaceKey& o) const { return sorted != o.sorted ? sorted < o.sorted : cell < o.cell; }
};

}  // namespace

Index TetMesh::count_boundary_faces(int32_t tag) const {
  return Index(std::count(boundary_tag.begin(), boundary_tag.end(), tag));
}

TetMesh TetMesh::build(RawMesh raw, const std::string& src, bool renumber) {
  TetMesh m;
  validate_and_orient(raw, src, m.reoriented_cells);
  try {
    renumber_raw(raw, renumber);
  } catch (const MeshError& e) {
    throw MeshError(src + ": " + e.what());
  }
  m.x = std::move(raw.nodes);
  m.cell_nodes = std::move(raw.tets);
  const Index nc = m.n_cells();

  // Unique faces: sort the 4 nc local faces by their node sets.
  std::vector<FaceKey> keys;
  keys.reserve(size_t(nc) * 4);
  for (Index c = 0; c < nc; ++c)
    for (int k = 0; k < 4; ++k) {
      const auto& t = m.cell_nodes[c];
      const auto& l = kTetFaceNodes[k];
      keys.push_back({sorted3({t[l[0]], t[l[1]], t[l[2]]}), c, int8_t(k)});
    }
  std::sort(keys.begin(), keys.end());

  // Tags of the given boundary faces, looked up by node set.
  std::vector<std::pair<std::array<Index, 3>, int32_t>> tagged(raw.boundary_faces.size());
  for (size_t f = 0; f < tagged.size(); ++f) tagged[f] = {sorted3(raw.boundary_faces[f]), raw.boundary_tags[f]};
  std::sort(tagged.begin(), tagged.end());
  for (size_t f = 1; f < tagged.size(); ++f)
    if (tagged[f].first == tagged[f - 1].first)
      throw MeshError(src + ": boundary face (nodes " + fmt_nodes(tagged[f].first) + ") is listed twice");
  std::vector<char> tag_used(tagged.size(), 0);

  struct Interior {
    Index owner, neighbour;
    int8_t local;
  };
  struct Boundary {
    int32_t tag;
    Index owner;
    int8_t local;
  };
  std::vector<Interior> interior;
  std::vector<Boundary> boundary;
  interior.reserve(size_t(nc) * 2);
  size_t untagged = 0;
  std::string first_untagged;
  for (size_t i = 0; i < keys.size();) {
    size_t j = i + 1;
    while (j < keys.size() && keys[j].sorted == keys[i].sorted) ++j;
    const size_t count = j - i;
    if (count > 2)
      throw MeshError(src + ": face (nodes " + fmt_nodes(keys[i].sorted) + ") is shared by " + std::to_string(count) +
                      " cells (" + std::to_string(keys[i].cell) + ", " + std::to_string(keys[i + 1].cell) +
                      ", ...): the mesh is not manifold");
    if (count == 2) {
      interior.push_back({keys[i].cell, keys[i + 1].cell, keys[i].local});
    } else {
      auto it = std::lower_bound(tagged.begin(), tagged.end(), std::make_pair(keys[i].sorted, INT32_MIN));
      if (it == tagged.end() || it->first != keys[i].sorted) {
        if (untagged++ == 0)
          first_untagged = "nodes " + fmt_nodes(keys[i].sorted) + " of cell " + std::to_string(keys[i].cell);
        boundary.push_back({0, keys[i].cell, keys[i].local});
      } else {
        tag_used[it - tagged.begin()] = 1;
        boundary.push_back({it->second, keys[i].cell, keys[i].local});
      }
    }
    i = j;
  }
  if (untagged)
    throw MeshError(src + ": " + std::to_string(untagged) + " boundary faces carry no boundary tag (first: " +
                    first_untagged + "); every boundary face must be tagged body or farfield");
  for (size_t f = 0; f < tagged.size(); ++f)
    if (!tag_used[f])
      throw MeshError(src + ": tagged boundary face (nodes " + fmt_nodes(tagged[f].first) + ", tag " +
                      std::to_string(tagged[f].second) + ") is not on the boundary of the tetrahedra");

  std::sort(interior.begin(), interior.end(), [](const Interior& a, const Interior& b) {
    return a.owner != b.owner ? a.owner < b.owner : a.neighbour < b.neighbour;
  });
  std::sort(boundary.begin(), boundary.end(), [](const Boundary& a, const Boundary& b) {
    if (a.tag != b.tag) return a.tag < b.tag;
    return a.owner != b.owner ? a.owner < b.owner : a.local < b.local;
  });
  m.n_interior_faces = Index(interior.size());
  const size_t nf = interior.size() + boundary.size();
  m.face_nodes.resize(nf);
  m.face_owner.resize(nf);
  m.face_neighbour.resize(nf);
  m.cell_faces.assign(nc, {-1, -1, -1, -1});
  auto local_nodes = [&](Index c, int k) {
    const auto& t = m.cell_nodes[c];
    const auto& l = kTetFaceNodes[k];
    return std::array<Index, 3>{t[l[0]], t[l[1]], t[l[2]]};
  };
  for (size_t f = 0; f < interior.size(); ++f) {
    const auto& F = interior[f];
    m.face_nodes[f] = local_nodes(F.owner, F.local);
    m.face_owner[f] = F.owner;
    m.face_neighbour[f] = F.neighbour;
    m.cell_faces[F.owner][F.local] = Index(f);
    // The neighbour's local face with the same node set. Both cells have positive volume, so
    // their outward orders of the face must be opposite: the same order means both lie on the
    // same side of it (the cells overlap; a mesh whose nodes moved too far).
    const auto key = sorted3(m.face_nodes[f]);
    for (int k = 0; k < 4; ++k) {
      const std::array<Index, 3> other = local_nodes(F.neighbour, k);
      if (sorted3(other) != key) continue;
      m.cell_faces[F.neighbour][k] = Index(f);
      const auto& a = m.face_nodes[f];
      const bool same_order = (other[0] == a[0] && other[1] == a[1]) || (other[0] == a[1] && other[1] == a[2]) ||
                              (other[0] == a[2] && other[1] == a[0]);
      if (same_order)
        throw MeshError(src + ": cells " + std::to_string(F.owner) + " and " + std::to_string(F.neighbour) +
                        " lie on the same side of their shared face (nodes " + fmt_nodes(key) +
                        "): the mesh is tangled");
    }
  }
  m.boundary_tag.resize(boundary.size());
  for (size_t b = 0; b < boundary.size(); ++b) {
    const size_t f = interior.size() + b;
    m.face_nodes[f] = local_nodes(boundary[b].owner, boundary[b].local);
    m.face_owner[f] = boundary[b].owner;
    m.face_neighbour[f] = -1;
    m.boundary_tag[b] = boundary[b].tag;
    m.cell_faces[boundary[b].owner][boundary[b].local] = Index(f);
  }

  // Node -> cell adjacency (CSR).
  m.node_cell_offset.assign(m.x.size() + 1, 0);
  for (const auto& t : m.cell_nodes)
    for (Index n : t) ++m.node_cell_offset[n + 1];
  std::partial_sum(m.node_cell_offset.begin(), m.node_cell_offset.end(), m.node_cell_offset.begin());
  m.node_cells.resize(m.node_cell_offset.back());
  {
    std::vector<Index> fill(m.node_cell_offset.begin(), m.node_cell_offset.end() - 1);
    for (Index c = 0; c < nc; ++c)
      for (Index n : m.cell_nodes[c]) m.node_cells[fill[n]++] = c;
  }
  // Unique edges.
  m.edges.reserve(size_t(nc) * 6);
  for (const auto& t : m.cell_nodes)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) m.edges.push_back({std::min(t[a], t[b]), std::max(t[a], t[b])});
  std::sort(m.edges.begin(), m.edges.end());
  m.edges.erase(std::unique(m.edges.begin(), m.edges.end()), m.edges.end());

  m.update_geometry();
  return m;
}

void TetMesh::update_geometry() {
  const Index nc = n_cells(), nf = n_faces();
  volume.resize(nc);
  cell_centroid.resize(nc);
  face_area.resize(nf);
  face_centroid.resize(nf);
#pragma omp parallel for schedule(static)
  for (Index c = 0; c < nc; ++c) {
    const auto& t = cell_nodes[c];
    volume[c] = tet_signed_volume(x[t[0]], x[t[1]], x[t[2]], x[t[3]]);
    cell_centroid[c] = 0.25 * (x[t[0]] + x[t[1]] + x[t[2]] + x[t[3]]);
  }
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < nf; ++f) {
    const Vec3 &a = x[face_nodes[f][0]], &b = x[face_nodes[f][1]], &c = x[face_nodes[f][2]];
    face_area[f] = 0.5 * (b - a).cross(c - a);
    face_centroid[f] = (a + b + c) / 3.0;
  }
}

RawMesh TetMesh::to_raw() const {
  RawMesh r;
  r.nodes = x;
  r.tets = cell_nodes;
  r.boundary_faces.assign(face_nodes.begin() + n_interior_faces, face_nodes.end());
  r.boundary_tags = boundary_tag;
  return r;
}

size_t TetMesh::memory_bytes() const {
  auto b = [](const auto& v) { return v.size() * sizeof(v[0]); };
  return b(x) + b(cell_nodes) + b(cell_faces) + b(face_nodes) + b(face_owner) + b(face_neighbour) + b(boundary_tag) +
         b(node_cell_offset) + b(node_cells) + b(edges) + b(volume) + b(cell_centroid) + b(face_area) +
         b(face_centroid);
}

}  // namespace ft::mesh

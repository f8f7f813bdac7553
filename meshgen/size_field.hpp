#pragma once
// A mesh size field given on a background tetrahedral mesh: one size per node, linear in each
// tetrahedron (what `freetrim adapt` computes from a flow, meshgen/adaptation.hpp, and the
// mesher then follows through Sizing::field). A point is located by the nearest cell centroid
// (a k-d tree, nanoflann) and a walk across faces towards it; a point outside the background's
// domain (the new body surface lies a little off the old one's flat facets) takes the value at
// the nearest point of the cell where the walk left the domain.
//
// File: a checkpoint-format file (io/checkpoint.hpp: named sections, hashed) holding the
// background mesh, the node sizes and a JSON text of how they were made.
#include <memory>
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace ft::meshgen {

class SizeField {
 public:
  // background: any cell order (it is not renumbered); node_size > 0 per node. refine_only: the
  // mesher takes the smaller of this field and the case's size keys (Sizing::at), so that the
  // field refines a geometric sizing and never coarsens it; else the field alone.
  SizeField(mesh::RawMesh background, std::vector<double> node_size, bool refine_only, std::string provenance,
            const std::string& source);
  ~SizeField();
  SizeField(SizeField&&) noexcept;
  SizeField& operator=(SizeField&&) noexcept;

  double at(const mesh::Vec3& p) const;
  const mesh::TetMesh& background() const { return mesh_; }
  const std::vector<double>& node_size() const { return node_size_; }
  const std::string& provenance() const { return provenance_; }  // JSON text
  bool refine_only() const { return refine_only_; }

  void write(const std::string& path) const;
  // Throws io::CheckpointError or mesh::MeshError naming the file.
  static SizeField read(const std::string& path);

 private:
  static SizeField read_file(const std::string& path);
  struct Locator;
  mesh::TetMesh mesh_;
  std::vector<double> node_size_;
  bool refine_only_;
  std::string provenance_;
  std::unique_ptr<Locator> locator_;
};

}  // namespace ft::meshgen

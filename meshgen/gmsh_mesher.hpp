#pragma once
// The second, independent mesh generator: the same fluid region (an axisymmetric body inside the
// far-field sphere) and the same size field (sizing.hpp), meshed by the Gmsh library instead of
// CGAL Mesh_3. The body is a solid of revolution of its meridional profile in Gmsh's OpenCASCADE
// kernel, cut from the sphere; Gmsh meshes the surfaces (Frontal-Delaunay) and the volume
// (Delaunay, one thread: the same bits on every run), optimises the tetrahedra, and writes a .msh
// file with physical surfaces "body" and "farfield", which the mesh returned is read back from
// (io::read_gmsh_mesh, the importer users' own .msh files go through).
#include <string>

#include "axisymmetric_body.hpp"
#include "body_mesher.hpp"
#include "mesh/raw_mesh.hpp"

namespace ft::meshgen {

// Gmsh's sizes are edge lengths, Mesh_3's bounds on radii: the size field is multiplied by
// kEdgeOverBound, so that a size key gives edges of about the same length with either generator.
// Writes the mesh to msh_path. MeshError if Gmsh cannot build the geometry or mesh it; an outflow
// plane is not supported (MeshError naming it).
mesh::RawMesh mesh_fluid_domain_gmsh(const geom::AxisymmetricBody& body, const MesherOptions& opt,
                                     const std::string& msh_path, MesherTimings* timings = nullptr);

}  // namespace ft::meshgen

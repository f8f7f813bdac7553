#pragma once
// A third-party mesh reader (VTK's, Gmsh's) run in a child process. Both libraries crash on some
// corrupt files (a null dereference in VTK 9.1's XML reader, a wild read in Gmsh 4.8's MSH2
// reader) and may allocate gigabytes or loop on others: in a child, a crash, a runaway
// allocation or a hang is a MeshError naming the file, never the end of the run.
#include <functional>
#include <string>

#include "mesh/raw_mesh.hpp"

namespace ft::io {

// Reads path with read() in a child, which hands the mesh back as a native mesh file (its error
// message through a pipe). The child's address space (without AddressSanitizer) and CPU time are
// bounded by what a mesh of the file's size can need. `library` names the reader in messages.
mesh::RawMesh read_mesh_isolated(const std::string& path, const std::string& format, const std::string& library,
                                 const std::function<mesh::RawMesh(const std::string&)>& read);

}  // namespace ft::io

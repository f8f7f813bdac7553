#include "mesh_files.hpp"

#include <filesystem>

#include "native_mesh.hpp"

namespace ft::io {

namespace {
std::string extension(const std::string& path) {
  return std::filesystem::path(path).extension().string();
}
}  // namespace

mesh::RawMesh read_mesh_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw mesh::MeshError(path + ": no such mesh file");
  const std::string ext = extension(path);
  if (ext == ".ftm") return read_native_mesh(path);
  if (ext == ".vtu") return read_vtu_mesh(path);
  if (ext == ".msh") return read_gmsh_mesh(path);
  throw mesh::MeshError(path + ": unknown mesh format '" + ext +
                        "' (freetrim reads .ftm, .vtu and Gmsh .msh)");
}

void write_mesh_file(const std::string& path, const mesh::RawMesh& m) {
  const std::string ext = extension(path);
  if (ext == ".ftm") return write_native_mesh(path, m);
  if (ext == ".vtu") return write_vtu_mesh(path, m);
  throw mesh::MeshError(path + ": cannot write format '" + ext + "' (freetrim writes .ftm and .vtu)");
}

}  // namespace ft::io

// Case -> mesh through the CGAL mesher. Separate from case_geometry.cpp so that ft_geometry
// does not depend on the CGAL library (which depends on ft_geometry).
#include "case_geometry.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gmsh_mesher.hpp"
#include "io/case_schema.hpp"
#include "io/native_mesh.hpp"
#include "io/temporary_file.hpp"

namespace ft::meshgen {

namespace {
std::string g_mesh_cache;  // set_mesh_cache's folder

// The case's generator on the case's body and options. Gmsh's mesh passes through a .msh file:
// msh_path, or a temporary one removed after reading.
mesh::RawMesh run_generator(const CaseOptions& c, const MesherOptions& opt, const std::string& msh_path,
                            MesherTimings* timings) {
  if (c.mesh.generator != MeshGenerator::Gmsh) return mesh_fluid_domain(body_from_case(c), opt, timings);
  if (!msh_path.empty()) return mesh_fluid_domain_gmsh(body_from_case(c), opt, msh_path, timings);
  const io::TemporaryFile tmp("freetrim_gmsh", ".msh");
  return mesh_fluid_domain_gmsh(body_from_case(c), opt, tmp.path(), timings);
}
}  // namespace

// With a cache folder (the application's FREETRIM_MESH_CACHE; verify/run_all.sh sets a fresh one
// for each call), a mesh is made once per geometry and mesh keys and kept there as the mesher returned it
// (mesh_<hash>.ftm, with the keys and the mesher's figures beside it in mesh_<hash>.json); the
// next request reads it: the same bits, as the mesher is deterministic, without its seconds.
void set_mesh_cache(const std::string& folder) { g_mesh_cache = folder; }

mesh::RawMesh generate_mesh(const CaseOptions& c, MesherTimings* timings, const std::string& msh_out) {
  return generate_mesh(c, mesher_options_from_case(c), timings, msh_out);
}

mesh::RawMesh generate_mesh(const CaseOptions& c, const MesherOptions& opt, MesherTimings* timings,
                            const std::string& msh_out) {
  const std::string& cache = g_mesh_cache;
  if (cache.empty()) return run_generator(c, opt, msh_out, timings);
  const nlohmann::ordered_json options = io::case_json(c);
  nlohmann::ordered_json keys{{"geometry", options["geometry"]}, {"mesh", options["mesh"]}};
  if (!c.mesh.size_field.empty()) {  // the field's content, not only its name
    std::ifstream field(c.mesh.size_field, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(field)), std::istreambuf_iterator<char>());
    keys["size_field_content"] = std::hash<std::string>{}(bytes);
  }
  const std::string key = keys.dump();
  std::ostringstream stem;
  stem << cache << "/mesh_" << std::hex << std::hash<std::string>{}(key);
  const std::string ftm = stem.str() + ".ftm", sidecar = stem.str() + ".json", msh = stem.str() + ".msh";
  const bool gmsh = c.mesh.generator == MeshGenerator::Gmsh;
  std::ifstream in(sidecar);
  if (in) {
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (!j.is_discarded() && j.value("key", "") == key && std::filesystem::exists(ftm) &&
        (!gmsh || std::filesystem::exists(msh))) {
      if (gmsh && !msh_out.empty())
        std::filesystem::copy_file(msh, msh_out, std::filesystem::copy_options::overwrite_existing);
      if (timings) {
        *timings = MesherTimings{};
        timings->boundary_faces_off_surface = j.value("boundary_faces_off_surface", size_t(0));
        timings->cache_file = ftm;
      }
      return io::read_native_mesh(ftm);
    }
  }
  std::filesystem::create_directories(cache);
  // Written under temporary names and renamed, so that a process beside this one (a study's
  // members) reads a whole file or none.
  const std::string tmp = stem.str() + ".tmp" + std::to_string(::getpid());
  MesherTimings t;
  mesh::RawMesh raw = run_generator(c, opt, gmsh ? tmp + ".msh" : "", &t);
  if (gmsh) {
    if (!msh_out.empty())
      std::filesystem::copy_file(tmp + ".msh", msh_out, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::rename(tmp + ".msh", msh);
  }
  io::write_native_mesh(tmp + ".ftm", raw);
  std::filesystem::rename(tmp + ".ftm", ftm);
  {
    std::ofstream out(tmp + ".json");
    out << nlohmann::json{{"key", key}, {"boundary_faces_off_surface", t.boundary_faces_off_surface}}.dump() << "\n";
  }
  std::filesystem::rename(tmp + ".json", sidecar);
  if (timings) *timings = t;
  return raw;
}

}  // namespace ft::meshgen

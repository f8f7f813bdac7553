// Case -> mesh through the CGAL mesher. Separate from case_geometry.cpp so that ft_geometry
// does not depend on the CGAL library (which depends on ft_geometry).
#include "case_geometry.hpp"

namespace ft::meshgen {

mesh::RawMesh generate_mesh(const io::Case& c, MesherTimings* timings) {
  return mesh_fluid_domain(body_from_case(c), mesher_options_from_case(c), timings);
}

io::Case reference_capsule_case(const std::string& level) {
  return io::parse_case(R"({"mesh": {"level": ")" + level +
                            R"("}, "flow": {"reference_velocity": "freestream"}})",
                        "reference capsule (" + level + " mesh)");
}

}  // namespace ft::meshgen

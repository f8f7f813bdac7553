#pragma once
// From a case to the body and the mesher's options, and how well a mesh fits its body.
#include <optional>

#include "axisymmetric_body.hpp"
#include "body_mesher.hpp"
#include "base/case_options.hpp"
#include "io/case_error.hpp"
#include "mesh/tet_mesh.hpp"

namespace ft::meshgen {

geom::AxisymmetricBody body_from_case(const CaseOptions& c);
MesherOptions mesher_options_from_case(const CaseOptions& c);
// The capsule's shoulder arc (its meridian), or nothing for another body.
std::optional<geom::ProfileSegment> shoulder_arc(const CaseOptions& c);
// The shoulder arc's length over the mean length of the body edges that lie on it: how many edges
// span it. Nothing for a body without a shoulder.
std::optional<double> shoulder_edges_along(const mesh::TetMesh& m, const CaseOptions& c);
// How many Mesh_3 size bounds an edge comes out long, about (the sizes are bounds on circumradii).
inline constexpr double kEdgeOverBound = 1.5;
// The case's body meshed with the case's options by the case's mesh.generator (CGAL Mesh_3 or
// Gmsh; in the ft_cgal_mesher library). A Gmsh mesh's .msh file is also left at msh_out when
// that is given.
// With a mesh cache (set_mesh_cache), a mesh is made once per geometry and mesh keys and read
// back from the cache after that.
mesh::RawMesh generate_mesh(const CaseOptions& c, MesherTimings* timings = nullptr, const std::string& msh_out = "");
// The same with the case's options already made (mesher_options_from_case(c)): a size field is
// then read once.
mesh::RawMesh generate_mesh(const CaseOptions& c, const MesherOptions& opt, MesherTimings* timings,
                            const std::string& msh_out);
// The folder generate_mesh keeps its meshes in (empty: none, the default). The application sets
// it from FREETRIM_MESH_CACHE; the library reads no environment.
void set_mesh_cache(const std::string& folder);

struct BodyFit {
  mesh::Index body_vertices = 0;
  double max_vertex_error = 0;  // largest |signed distance| of a body vertex
  double surface_area = 0;      // of the body triangles
  double enclosed_volume = 0;   // by the body triangles (divergence theorem)
};
// With an outflow plane (opt.outflow_plane_x) the body triangles stop at the plane: the enclosed
// volume is closed with the cut disc.
BodyFit body_fit(const mesh::TetMesh& m, const geom::AxisymmetricBody& body, const MesherOptions& opt);

// What the mesh should measure, in closed form: the body's wetted area (without the cut disc of
// an outflow plane), the body's volume and the fluid volume (sphere, less the cap behind an
// outflow plane, less the body).
struct ExactDomain {
  double body_area, body_volume, fluid_volume;
};
ExactDomain exact_domain(const geom::AxisymmetricBody& body, const MesherOptions& opt);

}  // namespace ft::meshgen

#pragma once
// Aerodynamic loads from the pressure on the body faces, in the conventions of
// docs/reference/capsule.md: body axes (x aft from the apex, z in the pitch plane), moments
// about the centre of gravity, reference area S = pi D^2 / 4 and length D (= 1).
//
//   F = sum over body faces of (p_f - p_inf) S_f   (S_f points out of the fluid, into the body)
//   M = sum of (x_f - x_cg) x (p_f - p_inf) S_f
//   CA = F_x / (q S), CN = F_z / (q S), Cm = M_y / (q S D),
//   CD = CA cos(alpha) + CN sin(alpha), CL = CN cos(alpha) - CA sin(alpha),
// so that D is along the free stream V = (cos a, 0, sin a) and L along (-sin a, 0, cos a).
// A positive Cm pitches the body about +y, which raises alpha: a stable trim has dCm/dalpha < 0.
#include <vector>

#include "gas.hpp"
#include "mesh/tet_mesh.hpp"
#include "parallel/distribution.hpp"

namespace ft::flow {

struct Loads {
  double ca = 0, cn = 0, cm = 0, cl = 0, cd = 0;
  Vec3 force{0, 0, 0}, moment{0, 0, 0};  // dimensionless (rho_inf = 1, D = 1)
};

// `face_pressure[b]` is the pressure on boundary face n_interior_faces + b.
// d: a distributed run's, whose owned cells' faces are summed over the ranks (null: one process).
Loads body_loads(const mesh::TetMesh& m, const std::vector<double>& face_pressure, const FreeStream& fs, const Vec3& cg,
                 const parallel::Distribution* d = nullptr);

inline constexpr double kReferenceArea = M_PI / 4.0;  // pi D^2 / 4 with D = 1

}  // namespace ft::flow

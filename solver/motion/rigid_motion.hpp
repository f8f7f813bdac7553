#pragma once
// Rigid pitching about the centre of gravity (capsule.md conventions). The free stream stays
// fixed at the initial angle alpha_0, V = (cos alpha_0, 0, sin alpha_0) in the initial body axes;
// pitching the body by theta (nose up: alpha = alpha_0 + theta) turns its points by -theta in the
// x-z plane about the centre of gravity, x' = cg + R(theta) (x - cg), so that the free stream in
// the turned body axes, R^T V, is at alpha_0 + theta.
#include <Eigen/Geometry>
#include <vector>

#include "flow/loads.hpp"
#include "mesh/tet_mesh.hpp"

namespace ft::motion {

inline Eigen::Matrix3d pitch_rotation(double theta) {
  // (x, z) -> (c x + s z, -s x + c z): R^T turns (cos a, sin a) into (cos(a + theta), sin(a + theta)).
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

inline mesh::Vec3 pitched(const mesh::Vec3& x0, const mesh::Vec3& cg, double theta) {
  return cg + pitch_rotation(theta) * (x0 - cg);
}

// Every node of the mesh turned rigidly (the whole-mesh rotation mode).
inline void pitch_all(const std::vector<mesh::Vec3>& x0, const mesh::Vec3& cg, double theta,
                      std::vector<mesh::Vec3>& x) {
  const Eigen::Matrix3d r = pitch_rotation(theta);
  x.resize(x0.size());
  for (size_t i = 0; i < x0.size(); ++i) x[i] = cg + r * (x0[i] - cg);
}

// The flow states of a rigidly turned frame in another: each cell's momentum turned by r (a
// scalar's value, the density and the energy, is the same in both frames).
inline void turn_momentum(std::vector<flow::State>& q, const Eigen::Matrix3d& r) {
  for (flow::State& s : q) {
    const mesh::Vec3 m = r * mesh::Vec3(s[1], s[2], s[3]);
    s[1] = m.x(), s[2] = m.y(), s[3] = m.z();
  }
}

// CA and CN of loads l in the axes of the body turned by theta (Cm about the centre of gravity is
// the same in both frames; CL and CD are the free stream's).
inline void to_turned_body_axes(flow::Loads& l, double theta, const flow::FreeStream& fs) {
  const mesh::Vec3 fb = pitch_rotation(theta).transpose() * l.force;
  l.ca = fb.x() / (fs.dynamic_pressure() * flow::kReferenceArea);
  l.cn = fb.z() / (fs.dynamic_pressure() * flow::kReferenceArea);
}

}  // namespace ft::motion

#pragma once
// Newton-Krylov steps for steady flows, with pseudo-transient continuation (Knoll & Keyes,
// J. Comput. Phys. 193, 357-397, 2004; Kelley & Keyes, SIAM J. Numer. Anal. 35, 508-523, 1998).
// Each step solves
//   (V / dtau + dR/dQ) dQ = -R(Q),   V_i / dtau_i = sum_faces lambda_f |S_f| / CFL,
// by restarted GMRES (Eigen's), Jacobian-free: dR/dQ v = (R(Q + eps v) - R(Q)) / eps with
// eps = sqrt((1 + |Q|) eps_machine) / |v| (Knoll & Keyes, eq. 12), and preconditioned by one
// LU-SGS sweep at the same CFL (time/lu_sgs.hpp: the first-order Rusanov Jacobian of the same
// system). The CFL grows as the residual falls (switched evolution relaxation, Mulder & van Leer
// 1985: CFL_n = CFL_0 R_0 / R_n), so the steps become Newton's method and the residual falls
// quadratically where R is differentiable: the limiter frozen or smooth (Venkatakrishnan's), no
// cell switching its fallback.
#include <vector>

#include "flow/residual.hpp"
#include "time/lu_sgs.hpp"

namespace ft::run {

struct NewtonStep {
  int linear_iterations = 0;
  double linear_residual = 0;  // GMRES's relative (preconditioned) residual at its end
};

class NewtonKrylov {
 public:
  NewtonKrylov(flow::Residual& residual, timestep::LuSgs& lu) : residual_(residual), lu_(lu) {}
  // dq for the state q whose residual r = R(q) was just evaluated, at pseudo-time CFL cfl; GMRES
  // stops at relative residual `tolerance` or after max_linear iterations (restarted every 30).
  NewtonStep step(const std::vector<flow::State>& q, const std::vector<flow::State>& r, double cfl, double tolerance,
                  int max_linear, std::vector<flow::State>& dq);

  // The operator's parts, for GMRES (newton_krylov.cpp).
  void apply(const double* v, double* out);  // (V / dtau + dR/dQ) v
  // One LU-SGS sweep, out = about (...)^-1 b, for the b written to preconditioner_input() (5 N
  // doubles: the sweep reads them where they are written).
  double* preconditioner_input();
  void precondition(double* out);

 private:
  flow::Residual& residual_;
  timestep::LuSgs& lu_;
  const std::vector<flow::State>* q_ = nullptr;
  const std::vector<flow::State>* r_ = nullptr;
  double cfl_ = 1, q_norm_ = 0;
  std::vector<flow::State> q_perturbed_, r_perturbed_, b_, x_;
};

}  // namespace ft::run

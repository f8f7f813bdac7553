#include "newton_krylov.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <unsupported/Eigen/IterativeSolvers>

#include <cmath>
#include <limits>

namespace ft::run {
namespace {
class Operator;
class Preconditioner;
}  // namespace
}  // namespace ft::run

// Eigen's matrix-free interface (its "Matrix-free solvers" page): an operator is an EigenBase
// with sparse traits whose product with a dense vector is given by scaleAndAddTo.
namespace Eigen::internal {
template <>
struct traits<ft::run::Operator> : public traits<Eigen::SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace ft::run {
namespace {
class Operator : public Eigen::EigenBase<Operator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };
  Operator(NewtonKrylov& nk, Eigen::Index n) : nk_(&nk), n_(n), in_(n), out_(n) {}
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  template <typename Rhs>
  Eigen::Product<Operator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<Operator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }
  NewtonKrylov& newton() const { return *nk_; }
  // One product's input and output, allocated once for the whole GMRES solve (GMRES hands the
  // product an expression, not always contiguous storage).
  Eigen::VectorXd& in() const { return in_; }
  Eigen::VectorXd& out() const { return out_; }

 private:
  NewtonKrylov* nk_;
  Eigen::Index n_;
  mutable Eigen::VectorXd in_, out_;
};

// Eigen's preconditioner interface; solve(b) is one LU-SGS sweep.
class Preconditioner {
 public:
  using Scalar = double;
  Preconditioner() = default;
  template <typename M>
  Preconditioner& analyzePattern(const M&) {
    return *this;
  }
  template <typename M>
  Preconditioner& factorize(const M&) {
    return *this;
  }
  template <typename M>
  Preconditioner& compute(const M& m) {
    op_ = &m;
    return *this;
  }
  // The result lives in the preconditioner until the next solve: GMRES copies it at once.
  template <typename Rhs>
  const Eigen::VectorXd& solve(const Eigen::MatrixBase<Rhs>& b) const {
    NewtonKrylov& nk = op_->newton();
    Eigen::Map<Eigen::VectorXd>(nk.preconditioner_input(), b.size()) = b;
    out_.resize(b.size());  // sized once: no allocation after the first sweep
    nk.precondition(out_.data());
    return out_;
  }
  Eigen::ComputationInfo info() { return Eigen::Success; }

 private:
  const Operator* op_ = nullptr;
  mutable Eigen::VectorXd out_;
};
}  // namespace
}  // namespace ft::run

namespace Eigen::internal {
template <typename Rhs>
struct generic_product_impl<ft::run::Operator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<ft::run::Operator, Rhs, generic_product_impl<ft::run::Operator, Rhs>> {
  template <typename Dest>
  static void scaleAndAddTo(Dest& dst, const ft::run::Operator& op, const Rhs& rhs, const double& alpha) {
    op.in() = rhs;
    op.newton().apply(op.in().data(), op.out().data());
    dst += alpha * op.out();
  }
};
}  // namespace Eigen::internal

namespace ft::run {

namespace {
// The states as one vector of 5 N doubles (State is std::array<double, 5>: contiguous).
const double* flat(const std::vector<flow::State>& v) { return v.data()->data(); }
double* flat(std::vector<flow::State>& v) { return v.data()->data(); }
}  // namespace

void NewtonKrylov::apply(const double* v, double* out) {
  const long n = long(5 * q_->size());
  double v_norm = 0;  // in one order, whatever the threads: the same bits on any thread count
  for (long i = 0; i < n; ++i) v_norm += v[i] * v[i];
  v_norm = std::sqrt(v_norm);
  if (v_norm == 0.0) {
    std::fill(out, out + n, 0.0);
    return;
  }
  const double eps = std::sqrt((1.0 + q_norm_) * std::numeric_limits<double>::epsilon()) / v_norm;
  const double* q = flat(*q_);
  double* qp = flat(q_perturbed_);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) qp[i] = q[i] + eps * v[i];
  residual_.evaluate(q_perturbed_, {}, r_perturbed_);
  const double* r = flat(*r_);
  const double* rp = flat(r_perturbed_);
  const auto& lambda = lu_.lambda_sums();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) out[i] = lambda[i / 5] / cfl_ * v[i] + (rp[i] - r[i]) / eps;
}

double* NewtonKrylov::preconditioner_input() { return flat(b_); }

void NewtonKrylov::precondition(double* out) {
  // LU-SGS solves M dq = -r_star: with r_star = b, M^-1 b = -dq.
  lu_.solve(*q_, b_, {}, residual_.mesh().volume, 0.0, cfl_, x_);
  const double* x = flat(x_);
  const long n = long(5 * q_->size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) out[i] = -x[i];
}

NewtonStep NewtonKrylov::step(const std::vector<flow::State>& q, const std::vector<flow::State>& r, double cfl,
                              double tolerance, int max_linear, std::vector<flow::State>& dq) {
  q_ = &q, r_ = &r, cfl_ = cfl;
  q_perturbed_.resize(q.size()), r_perturbed_.resize(q.size()), b_.resize(q.size()), x_.resize(q.size());
  dq.resize(q.size());
  const Eigen::Index n = Eigen::Index(5 * q.size());
  q_norm_ = Eigen::Map<const Eigen::VectorXd>(flat(q), n).norm();
  lu_.solve(q, r, {}, residual_.mesh().volume, 0.0, cfl, x_);  // (the wave speeds at q, lambda_sums)
  Operator op(*this, n);
  Eigen::GMRES<Operator, Preconditioner> gmres;
  gmres.set_restart(30);
  gmres.setMaxIterations(max_linear);
  gmres.setTolerance(tolerance);
  gmres.compute(op);
  const Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(flat(r), n);
  const Eigen::VectorXd x = gmres.solve(rhs);
  Eigen::Map<Eigen::VectorXd>(flat(dq), n) = x;
  return {int(gmres.iterations()), gmres.error()};
}

}  // namespace ft::run

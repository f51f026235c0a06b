#pragma once
// The Hermite-Simpson defect block (collocation.h) with its exact Hessian assembled by the chain rule from
// second derivatives of the system's rhs and path functions at the three points of the interval.
//
// Why: the defect has 2 nx + 2 nu + 1 inputs (15 for the stance), and forward-over-forward AD of the whole
// block runs nested Jets of that size through three rhs evaluations: ~256 numbers per operation. The rhs
// itself has only n = nx + nu inputs (7), so three nested-Jet passes of that size (~64 numbers per operation)
// plus a few small matrix products give the same Hessian several times faster. Values and the Jacobian
// still come from the AutoDiffBlock of HermiteSimpsonDefect, the one definition of the defect; the tests
// compare this Hessian with that block's nested-Jet Hessian.
//
// Derivation (inputs x = [A, B, T], A = (z_k, u0), B = (z_k+1, u1), h = T f, c = dh/dT = f,
// f the interval's share of the duration):
//   C = (z_c, u_c),  z_c = (z_A + z_B)/2 + h/8 (f_A - f_B),  u_c = (u_A + u_B)/2,
//   out_i = R_i h^-p_i,  R = z_B - z_A - h/6 (f_A + 4 f_C + f_B),  out_nx+j = g_j(C).
// With weights w (defects) and mu (path), s_i = w_i h^-p_i and q_i = s_i h / 6:
//   phi = sum_i s_i (z_B,i - z_A,i) - sum_i q_i F_i + mu . g(C),  F = f_A + 4 f_C + f_B.
// The part through C, Psi = -4 q . f(C) + mu . g(C) (q held fixed), has
//   d2 Psi = J_C' H_Psi J_C + sum_m beta_m d2 z_c,m,  beta = dPsi/dz_c,
// and d2 z_c,m = h/8 (d2 f_A,m - d2 f_B,m) + c/8 sym(e_T (grad f_A,m - grad f_B,m)').
// Collecting: the A block gets the rhs Hessian weighted by -q + h/8 beta, the B block by -q - h/8 beta, and
// the T row/column the derivatives of s and q (the only inputs through which h enters besides z_c).
#include <array>
#include <cmath>
#include <memory>
#include <type_traits>

#include <Eigen/Core>

#include "seahop/ocp/collocation.h"

namespace seahop::ocp {

// How many leading inputs of (z, u) the system's rhs and path functions are curved in: Sys::kCurvedInputs
// where it declares one (they must then be affine in the rest, cross terms included: the tests compare the
// Hessian with the nested-Jet one of the whole block), otherwise all of them.
template <class Sys, class = void>
struct CurvedInputs {
  static constexpr int value = Sys::kStates + Sys::kControls;
};
template <class Sys>
struct CurvedInputs<Sys, std::void_t<decltype(Sys::kCurvedInputs)>> {
  static constexpr int value = Sys::kCurvedInputs;
};

class HermiteSimpsonBlockBase : public Block {
 public:
  using Block::Block;
  // The nested-Jet Hessian of the whole block: the reference the chain-rule Hessian is tested against.
  virtual void reference_hessian(const double* in, const double* w, double* hess) const = 0;
};

template <class Sys>
class HermiteSimpsonBlock final : public HermiteSimpsonBlockBase {
  using Defect = HermiteSimpsonDefect<Sys>;
  static constexpr int nx = Sys::kStates, nu = Sys::kControls, np = Sys::kPath, n = nx + nu;
  static constexpr int nc = CurvedInputs<Sys>::value;  // rhs and path are affine in (z, u)[nc..n-1]
  static constexpr int K = Defect::kIn;
  static_assert(K == 2 * n + 1, "inputs: z_k, u0, z_k+1, u1, T");
  using VecK = Eigen::Matrix<double, K, 1>;
  using VecX = Eigen::Matrix<double, nx, 1>;

 public:
  explicit HermiteSimpsonBlock(Defect d) : HermiteSimpsonBlockBase(Defect::kIn, Defect::kOut), ad_(d) {}

  void eval(const double* in, double* out) const override { ad_.eval(in, out); }
  void jacobian(const double* in, double* out, double* jac) const override { ad_.jacobian(in, out, jac); }
  void reference_hessian(const double* in, const double* w, double* hess) const override {
    ad_.hessian(in, w, hess);
  }

  void hessian(const double* in, const double* w, double* hess) const override {
    const Sys& sys = ad_.functor().sys;
    const double c = ad_.functor().fraction, h = in[2 * n] * c;
    const auto rhs = [&sys](const auto* pt, auto* out) { sys.rhs(pt, pt + nx, out); };
    const SecondOrder<nx, n, nc> A(rhs, in), B(rhs, in + n);
    std::array<double, n> mid;
    for (int m = 0; m < nx; ++m) mid[m] = 0.5 * (in[m] + in[n + m]) + h / 8 * (A.value[m] - B.value[m]);
    for (int j = 0; j < nu; ++j) mid[nx + j] = 0.5 * (in[nx + j] + in[n + nx + j]);
    const SecondOrder<nx, n, nc> C(rhs, mid.data());

    // Weights and their T-derivatives (see the header comment).
    VecX s, ds, d2s, q, dq, d2q;
    for (int i = 0; i < nx; ++i) {
      const int p = ad_.functor().power[i];
      s[i] = w[i] * std::pow(h, -p);
      ds[i] = -p * s[i] * c / h;
      d2s[i] = p * (p + 1) * s[i] * c * c / (h * h);
      q[i] = s[i] * h / 6;
      dq[i] = (1 - p) * s[i] * c / 6;
      d2q[i] = -p * (1 - p) * s[i] * c * c / (6 * h);
    }

    // Jacobian of the midpoint C with respect to the block inputs.
    Eigen::Matrix<double, n, K> JC = Eigen::Matrix<double, n, K>::Zero();
    for (int m = 0; m < nx; ++m) {
      JC(m, m) = JC(m, n + m) = 0.5;
      JC.row(m).template segment<n>(0) += h / 8 * A.jac.row(m);
      JC.row(m).template segment<n>(n) -= h / 8 * B.jac.row(m);
      JC(m, 2 * n) = c / 8 * (A.value[m] - B.value[m]);
    }
    for (int j = 0; j < nu; ++j) JC(nx + j, nx + j) = JC(nx + j, n + nx + j) = 0.5;

    // Psi = -4 q . f(C) + mu . g(C): its Hessian and gradient in C.
    Eigen::Matrix<double, n, n> Hpsi = -4 * C.weighted(q);
    Eigen::Matrix<double, n, 1> beta = -4 * C.jac.transpose() * q;
    if constexpr (np > 0) {
      const auto path = [&sys](const auto* pt, auto* out) { sys.path(pt, pt + nx, out); };
      const SecondOrder<np, n, nc> G(path, mid.data());
      const Eigen::Matrix<double, np, 1> mu = Eigen::Map<const Eigen::Matrix<double, np, 1>>(w + nx);
      Hpsi += G.weighted(mu);
      beta += G.jac.transpose() * mu;
    }
    const VecX bz = beta.template head<nx>();

    Eigen::Matrix<double, K, K> H = JC.transpose() * Hpsi * JC;
    H.template block<n, n>(0, 0) += A.weighted(-q + h / 8 * bz);
    H.template block<n, n>(n, n) += B.weighted(-q - h / 8 * bz);

    // Mixed T terms, added as sym(e_T v').
    VecK v = VecK::Zero();
    v.template segment<n>(0) += c / 8 * A.jac.transpose() * bz - A.jac.transpose() * dq;
    v.template segment<n>(n) += -c / 8 * B.jac.transpose() * bz - B.jac.transpose() * dq;
    v -= 4 * JC.transpose() * (C.jac.transpose() * dq);
    v.template segment<nx>(0) -= ds;
    v.template segment<nx>(n) += ds;
    H.col(2 * n) += v;
    H.row(2 * n) += v.transpose();
    double tt = 0;
    for (int i = 0; i < nx; ++i)
      tt += d2s[i] * (in[n + i] - in[i]) - d2q[i] * (A.value[i] + 4 * C.value[i] + B.value[i]);
    H(2 * n, 2 * n) += tt;
    Eigen::Map<Eigen::Matrix<double, K, K, Eigen::RowMajor>> out(hess);
    out = H;
  }

 private:
  AutoDiffBlock<Defect, Defect::kIn, Defect::kOut> ad_;
};

template <class Sys>
std::shared_ptr<const Block> make_hermite_simpson_block(HermiteSimpsonDefect<Sys> d) {
  return std::make_shared<HermiteSimpsonBlock<Sys>>(std::move(d));
}

}  // namespace seahop::ocp

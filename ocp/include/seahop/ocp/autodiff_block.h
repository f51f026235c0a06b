#pragma once
// A Block (nlp.h) from a templated functor by forward-mode automatic differentiation with ceres::Jet:
//   struct F { template <class T> void operator()(const T* in, T* out) const; };
// Jacobian: one pass with Jet<double, NIN>. Hessian of w . out: one pass with the nested
// Jet<Jet<double, NIN>, NIN> (forward over forward), whose .v[j].v[i] is d2/dx_i dx_j.
//
// This is the only public seahop header that includes Ceres (header-only jet.h).
#include <array>
#include <type_traits>

#include <Eigen/Core>
#include <ceres/jet.h>

#include "seahop/ocp/nlp.h"

// ceres::Jet mixes only with its own scalar type T (Jet<T,N> * T). The templated model equations multiply
// by double parameters (p.k * ..., 0.5 * ...), which for a nested Jet<Jet<double,M>,N> would need
// Jet * double with T = Jet<double,M>. These overloads promote the double to T; they are enabled only for
// nested Jets, so they never compete with Ceres' own operators for Jet<double,N>.
namespace ceres {
namespace seahop_detail {
template <class T>
struct is_jet : std::false_type {};
template <class T, int N>
struct is_jet<Jet<T, N>> : std::true_type {};
}  // namespace seahop_detail

#define SEAHOP_NESTED_JET_OP(OP)                                                                     \
  template <class T, int N, std::enable_if_t<seahop_detail::is_jet<T>::value, int> = 0>              \
  inline Jet<T, N> operator OP(const Jet<T, N>& f, double s) {                                       \
    return f OP T(s);                                                                                 \
  }                                                                                                   \
  template <class T, int N, std::enable_if_t<seahop_detail::is_jet<T>::value, int> = 0>              \
  inline Jet<T, N> operator OP(double s, const Jet<T, N>& f) {                                       \
    return T(s) OP f;                                                                                 \
  }
SEAHOP_NESTED_JET_OP(+)
SEAHOP_NESTED_JET_OP(-)
SEAHOP_NESTED_JET_OP(*)
SEAHOP_NESTED_JET_OP(/)
#undef SEAHOP_NESTED_JET_OP
}  // namespace ceres

namespace Eigen {
// double (*) Matrix<nested Jet> and back, as Eigen needs for p-scaled vectors in the model equations.
template <class T, int N, int M, typename BinaryOp>
struct ScalarBinaryOpTraits<ceres::Jet<ceres::Jet<T, M>, N>, double, BinaryOp> {
  using ReturnType = ceres::Jet<ceres::Jet<T, M>, N>;
};
template <class T, int N, int M, typename BinaryOp>
struct ScalarBinaryOpTraits<double, ceres::Jet<ceres::Jet<T, M>, N>, BinaryOp> {
  using ReturnType = ceres::Jet<ceres::Jet<T, M>, N>;
};
}  // namespace Eigen

namespace seahop::ocp {

// Value, Jacobian and every output's Hessian of a small templated map R^M -> R^R at one point (nested Jets).
// K < M: the map is affine in its inputs K..M-1 (no second derivative involves them, cross terms included),
// so the nested Jets carry only the first K (their cost grows as (K + 1)^2 per operation) and one
// first-order pass gives the Jacobian columns of the others.
template <int R, int M, int K = M>
struct SecondOrder {
  static_assert(K >= 1 && K <= M, "curved inputs: 1..M");
  std::array<double, R> value{};
  Eigen::Matrix<double, R, M> jac = Eigen::Matrix<double, R, M>::Zero();
  std::array<Eigen::Matrix<double, M, M>, R> hess{};  // zero outside the leading K x K block

  template <class F>
  SecondOrder(const F& f, const double* pt) {
    using J1 = ceres::Jet<double, K>;
    using J2 = ceres::Jet<J1, K>;
    std::array<J2, M> x;
    for (int i = 0; i < M; ++i) {
      x[i].a = i < K ? J1(pt[i], i) : J1(pt[i]);
      x[i].v.setConstant(J1(0.0));
      if (i < K) x[i].v[i] = J1(1.0);
    }
    std::array<J2, R> y;
    f(x.data(), y.data());
    for (int r = 0; r < R; ++r) {
      value[r] = y[r].a.a;
      hess[r].setZero();
      for (int i = 0; i < K; ++i) {
        jac(r, i) = y[r].a.v[i];
        for (int j = 0; j < K; ++j) hess[r](i, j) = y[r].v[j].v[i];
      }
    }
    if constexpr (K < M) {
      using J = ceres::Jet<double, M - K>;
      std::array<J, M> z;
      for (int i = 0; i < M; ++i) z[i] = i < K ? J(pt[i]) : J(pt[i], i - K);
      std::array<J, R> w;
      f(z.data(), w.data());
      for (int r = 0; r < R; ++r)
        for (int i = K; i < M; ++i) jac(r, i) = w[r].v[i - K];
    }
  }
  // sum_r w[r] * Hessian of output r.
  Eigen::Matrix<double, M, M> weighted(const Eigen::Matrix<double, R, 1>& w) const {
    Eigen::Matrix<double, M, M> H = Eigen::Matrix<double, M, M>::Zero();
    for (int r = 0; r < R; ++r) H += w[r] * hess[r];
    return H;
  }
};

template <class F, int NIN, int NOUT>
class AutoDiffBlock final : public Block {
 public:
  explicit AutoDiffBlock(F f) : Block(NIN, NOUT), f_(std::move(f)) {}
  const F& functor() const { return f_; }

  void eval(const double* in, double* out) const override { f_(in, out); }

  void jacobian(const double* in, double* out, double* jac) const override {
    using J1 = ceres::Jet<double, NIN>;
    std::array<J1, NIN> x;
    for (int i = 0; i < NIN; ++i) x[i] = J1(in[i], i);
    std::array<J1, NOUT> y;
    f_(x.data(), y.data());
    for (int r = 0; r < NOUT; ++r) {
      out[r] = y[r].a;
      for (int c = 0; c < NIN; ++c) jac[r * NIN + c] = y[r].v[c];
    }
  }

  void hessian(const double* in, const double* w, double* hess) const override {
    const SecondOrder<NOUT, NIN> d(f_, in);
    Eigen::Map<Eigen::Matrix<double, NIN, NIN, Eigen::RowMajor>> out(hess);
    out = d.weighted(Eigen::Map<const Eigen::Matrix<double, NOUT, 1>>(w));
  }

 private:
  F f_;
};

template <int NIN, int NOUT, class F>
std::shared_ptr<const Block> make_autodiff_block(F f) {
  return std::make_shared<AutoDiffBlock<F, NIN, NOUT>>(std::move(f));
}

}  // namespace seahop::ocp

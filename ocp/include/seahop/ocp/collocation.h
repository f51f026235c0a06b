#pragma once
// Direct collocation transcription, separate from any particular problem (the Drake DirectCollocation
// pattern): it adds knot states, controls, the free duration and the defect constraints of a system to an
// Nlp and returns the variable layout, to which a problem then adds its own costs and constraints.
//
// A system is a struct with
//   static constexpr int kStates, kControls, kPath;
//   template <class T> void rhs(const T* z, const T* u, T* zdot) const;    // the ODE z' = f(z, u)
//   template <class T> void path(const T* z, const T* u, T* out) const;    // kPath path-constraint outputs
// written once for any scalar T (double, ceres::Jet, nested Jets).
//
// Mesh: N intervals over the free duration T, interval k of length h_k = T (tau_k+1 - tau_k) for fixed
// normalised knot times 0 = tau_0 < ... < tau_N = 1 (TranscriptionOptions::mesh; uniform tau_k = k/N by
// default). The knots move with T, so a refined mesh keeps the problem's size fixed per solve. Controls: each interval carries its
// own control at its start and end (u0, u1) and the control is linear in between (first-order hold, allowed
// to jump at knots). Hermite-Simpson (compressed form, 4th order):
//   z_c = (z_k + z_k+1)/2 + h/8 (f_k - f_k+1),  u_c = (u0 + u1)/2,
//   z_k+1 - z_k - h/6 (f_k + 4 f(z_c, u_c) + f_k+1) = 0,  path(z_c, u_c) bounded at the midpoint too.
// Trapezoid (2nd order): z_k+1 - z_k - h/2 (f(z_k, u0) + f(z_k+1, u1)) = 0.
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "seahop/ocp/autodiff_block.h"
#include "seahop/ocp/nlp.h"

namespace seahop::ocp {

enum class Scheme { hermite_simpson, trapezoid };
std::string to_string(Scheme s);
// "hermite-simpson" | "trapezoid"; throws InputError naming `option` otherwise.
Scheme parse_scheme(const std::string& name, const std::string& option = "scheme");

// Where the transcription put its variables.
struct Mesh {
  Scheme scheme = Scheme::hermite_simpson;
  int intervals = 0, nx = 0, nu = 0;
  int first_state = 0, first_control = 0, duration = 0;
  int state(int k, int i) const { return first_state + k * nx + i; }
  // Control j at the start (side 0) or the end (side 1) of interval k.
  int control(int k, int side, int j) const { return first_control + (2 * k + side) * nu + j; }
  // Inputs of interval k's defect block, in block order: z_k, u0, z_k+1, u1, T.
  std::vector<int> interval_inputs(int k) const {
    std::vector<int> v;
    for (int i = 0; i < nx; ++i) v.push_back(state(k, i));
    for (int j = 0; j < nu; ++j) v.push_back(control(k, 0, j));
    for (int i = 0; i < nx; ++i) v.push_back(state(k + 1, i));
    for (int j = 0; j < nu; ++j) v.push_back(control(k, 1, j));
    v.push_back(duration);
    return v;
  }
};

struct TranscriptionOptions {
  Scheme scheme = Scheme::hermite_simpson;
  int intervals = 32;
  // Normalised knot times tau_0 = 0 < ... < tau_N = 1 (N + 1 of them); empty: uniform, N = intervals.
  std::vector<double> mesh;
  double duration_lo = 0, duration_hi = kInf, duration_init = 1;
  std::vector<double> state_lo, state_hi;      // per state component (empty: unbounded)
  std::vector<double> control_lo, control_hi;  // per control component (empty: unbounded)
  std::vector<double> path_lo, path_hi;        // per path output (kPath entries)
  int path_first_knot = 0, path_last_knot = -1;  // knots with path constraints (-1: the last knot)
  // The control may jump at a knot; when the path outputs depend on it, check both one-sided values.
  bool path_both_sides = false;
  // Defect i is divided by h^defect_power[i] >= 0 (empty: none). Ipopt's constr_viol_tol then bounds the error in
  // that unit: a chain L_a' = v, v' = u with powers 2 and 1 makes the replayed cubic's second derivative
  // (a second difference of knot values, which amplifies a defect by 1/h^2) equal u to that tolerance.
  std::vector<int> defect_power;
  // Hermite-Simpson Hessian by the chain rule through the rhs (hermite_simpson_block.h, several times
  // faster); false: nested-Jet AD of the whole defect block (the reference, same values).
  bool chain_rule_hessian = true;
};

template <class T>
T scaled(const T& defect, const T& h, int power) {
  T d = defect;
  for (int p = 0; p < power; ++p) d = d / h;
  return d;
}

// A defect block's inputs in Mesh::interval_inputs order: z_k, u0, z_k+1, u1, T; h = T * fraction, the
// interval's share of the duration.
template <class T, int nx, int nu>
struct IntervalInputs {
  const T *zk, *u0, *z1, *u1;
  T h;
  IntervalInputs(const T* in, double fraction)
      : zk(in), u0(in + nx), z1(in + nx + nu), u1(in + 2 * nx + nu), h(in[2 * nx + 2 * nu] * fraction) {}
};

// The normalised knot times of o (o.mesh, or uniform over o.intervals); throws std::invalid_argument for a
// mesh that does not rise strictly from 0 to 1.
inline std::vector<double> knot_times(const TranscriptionOptions& o) {
  if (o.mesh.empty()) {
    std::vector<double> tau(o.intervals + 1);
    for (int k = 0; k <= o.intervals; ++k) tau[k] = double(k) / o.intervals;
    return tau;
  }
  if (o.mesh.size() < 2 || o.mesh.front() != 0.0 || o.mesh.back() != 1.0)
    throw std::invalid_argument("transcribe: mesh must run from 0 to 1");
  for (size_t k = 1; k < o.mesh.size(); ++k)
    if (!(o.mesh[k] > o.mesh[k - 1])) throw std::invalid_argument("transcribe: mesh times must increase");
  return o.mesh;
}

template <class Sys>
struct HermiteSimpsonDefect {
  static constexpr int nx = Sys::kStates, nu = Sys::kControls, np = Sys::kPath;
  static constexpr int kIn = 2 * nx + 2 * nu + 1, kOut = nx + np;
  Sys sys;
  double fraction;  // h / T
  std::array<int, nx> power{};
  template <class T>
  void operator()(const T* in, T* out) const {
    const IntervalInputs<T, nx, nu> x(in, fraction);
    const T *zk = x.zk, *u0 = x.u0, *z1 = x.z1, *u1 = x.u1;
    const T h = x.h;
    std::array<T, nx> fk, f1, zc, fc;
    std::array<T, nu> uc;
    sys.rhs(zk, u0, fk.data());
    sys.rhs(z1, u1, f1.data());
    for (int i = 0; i < nx; ++i) zc[i] = 0.5 * (zk[i] + z1[i]) + h * (fk[i] - f1[i]) / 8.0;
    for (int j = 0; j < nu; ++j) uc[j] = 0.5 * (u0[j] + u1[j]);
    sys.rhs(zc.data(), uc.data(), fc.data());
    for (int i = 0; i < nx; ++i) out[i] = scaled(z1[i] - zk[i] - h * (fk[i] + 4.0 * fc[i] + f1[i]) / 6.0, h, power[i]);
    if constexpr (np > 0) sys.path(zc.data(), uc.data(), out + nx);
  }
};

template <class Sys>
struct TrapezoidDefect {
  static constexpr int nx = Sys::kStates, nu = Sys::kControls;
  static constexpr int kIn = 2 * nx + 2 * nu + 1, kOut = nx;
  Sys sys;
  double fraction;  // h / T
  std::array<int, nx> power{};
  template <class T>
  void operator()(const T* in, T* out) const {
    const IntervalInputs<T, nx, nu> x(in, fraction);
    const T *zk = x.zk, *u0 = x.u0, *z1 = x.z1, *u1 = x.u1;
    const T h = x.h;
    std::array<T, nx> fk, f1;
    sys.rhs(zk, u0, fk.data());
    sys.rhs(z1, u1, f1.data());
    for (int i = 0; i < nx; ++i) out[i] = scaled(z1[i] - zk[i] - h * (fk[i] + f1[i]) / 2.0, h, power[i]);
  }
};

// Path constraints at a knot: inputs z_k, u (the control at the start of the interval that begins there,
// or the end of the last interval).
template <class Sys>
struct PathAtKnot {
  static constexpr int kIn = Sys::kStates + Sys::kControls, kOut = Sys::kPath;
  Sys sys;
  template <class T>
  void operator()(const T* in, T* out) const {
    sys.path(in, in + Sys::kStates, out);
  }
};

// hermite_simpson_block.h
template <class Sys>
std::shared_ptr<const Block> make_hermite_simpson_block(HermiteSimpsonDefect<Sys> d);

template <class Sys>
Mesh transcribe(Nlp& nlp, const Sys& sys, const TranscriptionOptions& o) {
  Mesh m;
  const std::vector<double> tau = knot_times(o);
  const int N = static_cast<int>(tau.size()) - 1;
  m.scheme = o.scheme;
  m.intervals = N;
  m.nx = Sys::kStates;
  m.nu = Sys::kControls;
  m.first_state = nlp.add_variables("z", (N + 1) * m.nx, -kInf, kInf, 0.0);
  m.first_control = nlp.add_variables("u", 2 * N * m.nu, -kInf, kInf, 0.0);
  m.duration = nlp.add_variables("T", 1, o.duration_lo, o.duration_hi, o.duration_init);
  for (int k = 0; k <= N; ++k)
    for (int i = 0; i < m.nx; ++i)
      if (!o.state_lo.empty()) nlp.set_bounds(m.state(k, i), o.state_lo[i], o.state_hi[i]);
  for (int k = 0; k < N; ++k)
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < m.nu; ++j)
        if (!o.control_lo.empty()) nlp.set_bounds(m.control(k, s, j), o.control_lo[j], o.control_hi[j]);

  std::vector<double> zero(m.nx, 0.0);
  std::vector<double> lo = zero, hi = zero;
  std::array<int, Sys::kStates> power{};
  for (size_t i = 0; i < o.defect_power.size() && i < power.size(); ++i) {
    if (o.defect_power[i] < 0) throw std::invalid_argument("transcribe: defect_power must be >= 0");
    power[i] = o.defect_power[i];
  }
  // One defect block per distinct interval length (a uniform mesh shares one block).
  auto make_defect = [&](double fraction) -> std::shared_ptr<const Block> {
    if (o.scheme == Scheme::hermite_simpson) {
      using D = HermiteSimpsonDefect<Sys>;
      if (o.chain_rule_hessian) return make_hermite_simpson_block(D{sys, fraction, power});
      return make_autodiff_block<D::kIn, D::kOut>(D{sys, fraction, power});
    }
    using D = TrapezoidDefect<Sys>;
    return make_autodiff_block<D::kIn, D::kOut>(D{sys, fraction, power});
  };
  if (o.scheme == Scheme::hermite_simpson && Sys::kPath > 0) {
    lo.insert(lo.end(), o.path_lo.begin(), o.path_lo.end());
    hi.insert(hi.end(), o.path_hi.begin(), o.path_hi.end());
  }
  std::vector<std::pair<double, std::shared_ptr<const Block>>> blocks;
  for (int k = 0; k < N; ++k) {
    const double fraction = tau[k + 1] - tau[k];
    std::shared_ptr<const Block> defect;
    for (const auto& [f, b] : blocks)
      if (f == fraction) defect = b;
    if (!defect) {
      defect = make_defect(fraction);
      blocks.emplace_back(fraction, defect);
    }
    nlp.add_constraint({"defect[" + std::to_string(k) + "]", defect, m.interval_inputs(k), lo, hi});
  }

  if constexpr (Sys::kPath > 0) {
    using P = PathAtKnot<Sys>;
    auto path = make_autodiff_block<P::kIn, P::kOut>(P{sys});
    const int last = o.path_last_knot < 0 ? N : o.path_last_knot;
    for (int k = o.path_first_knot; k <= last; ++k) {
      std::vector<int> vars;
      for (int i = 0; i < m.nx; ++i) vars.push_back(m.state(k, i));
      for (int j = 0; j < m.nu; ++j) vars.push_back(k < N ? m.control(k, 0, j) : m.control(N - 1, 1, j));
      nlp.add_constraint({"path[" + std::to_string(k) + "]", path, vars, o.path_lo, o.path_hi});
      if (o.path_both_sides && k > 0 && k < N) {  // with the control's left limit at the knot as well
        for (int j = 0; j < m.nu; ++j) vars[m.nx + j] = m.control(k - 1, 1, j);
        nlp.add_constraint({"path_left[" + std::to_string(k) + "]", path, vars, o.path_lo, o.path_hi});
      }
    }
  }
  return m;
}

}  // namespace seahop::ocp

#include "seahop/ocp/hermite_simpson_block.h"

#include "seahop/deadbeat/deadbeat.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace seahop {
namespace {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

// The residual map F(t0, A) of one decision, counting simulations.
struct TargetMap {
  const Params& p;
  const DeadbeatOptions& opt;
  double xdot, y, alpha_td, xt, yt;
  double t0_max;
  int sims = 0;

  struct Eval {
    bool valid = false;  // the step reached a next apex
    Vec2 z = Vec2::Zero();  // the command (t0, A)
    Vec2 r = Vec2::Zero();
    StepResult step;
  };
  Eval operator()(const Vec2& z) {
    Eval e;
    e.z = z;
    ++sims;
    e.step = apex_step(p, xdot, y, alpha_td, deadbeat_profile(p, opt, z[0], z[1]), opt.step);
    e.valid = e.step.status == StepStatus::ok && std::isfinite(e.step.xdot) && std::isfinite(e.step.y);
    if (e.valid) e.r = Vec2(e.step.xdot - xt, e.step.y - yt);
    return e;
  }
  Vec2 lo() const { return Vec2(0.0, p.La_min); }
  Vec2 hi() const { return Vec2(t0_max, p.La_max); }
  Vec2 clamp(const Vec2& z) const { return z.cwiseMax(lo()).cwiseMin(hi()); }
  bool acceptable(const Eval& e) const { return !opt.spring_limit || !e.step.bottomed_out; }
};

double norm_inf(const Vec2& r) { return r.cwiseAbs().maxCoeff(); }

// Damped Newton from z with a forward-difference Jacobian, projected onto the command box. Returns the last
// evaluation; converged when its residual is below tol.
TargetMap::Eval newton(TargetMap& F, Vec2 z, TargetMap::Eval e, int max_iter, double tol, int* iterations) {
  const double h = F.opt.fd_step;
  for (int it = 0; it < max_iter && e.valid && norm_inf(e.r) >= tol; ++it) {
    ++*iterations;
    Mat2 J;
    bool ok = true;
    for (int k = 0; k < 2 && ok; ++k) {
      // Step inward at the upper bound so the difference stays in the box.
      const double step = z[k] + h > F.hi()[k] ? -h : h;
      Vec2 zk = z;
      zk[k] += step;
      const TargetMap::Eval ek = F(zk);
      ok = ek.valid;
      if (ok) J.col(k) = (ek.r - e.r) / step;
    }
    if (!ok) break;
    // Levenberg-Marquardt-regularised Newton step; the regulariser only matters near a fold of the map.
    const double lambda = 1e-12 * J.squaredNorm();
    Vec2 dz = (J.transpose() * J + lambda * Mat2::Identity()).ldlt().solve(-J.transpose() * e.r);
    if (!dz.allFinite()) break;
    bool improved = false;
    for (int back = 0; back < 30; ++back) {
      const Vec2 zn = F.clamp(z + dz);
      const TargetMap::Eval en = F(zn);
      if (en.valid && en.r.norm() < e.r.norm()) {
        z = zn;
        e = en;
        improved = true;
        break;
      }
      dz *= 0.5;
    }
    if (!improved) break;
  }
  return e;
}

}  // namespace

std::string to_string(DeadbeatStatus s) {
  switch (s) {
    case DeadbeatStatus::ok: return "ok";
    case DeadbeatStatus::no_touchdown: return "no_touchdown";
    case DeadbeatStatus::no_solution: return "no_solution";
    case DeadbeatStatus::only_bottomed_out: return "only_bottomed_out";
    case DeadbeatStatus::no_neutral_angle: return "no_neutral_angle";
  }
  return "?";
}

ActuatorProfile deadbeat_profile(const Params& p, const DeadbeatOptions& opt, double t0, double A) {
  return ActuatorProfile::step(opt.motion, t0, A, p.v_max, p.a_max);
}

DeadbeatCommand deadbeat_command(const Params& p, double xdot, double y, double alpha_td, double xt, double yt,
                                 const DeadbeatOptions& opt, const std::vector<std::pair<double, double>>& hints) {
  DeadbeatCommand cmd;
  const StepResult passive = apex_step(p, xdot, y, alpha_td, ActuatorProfile::none(), opt.step);
  cmd.simulations = 1;
  if (passive.status == StepStatus::no_touchdown) {
    cmd.status = DeadbeatStatus::no_touchdown;
    cmd.step = passive;
    return cmd;
  }
  // A motion that starts after the passive take-off never acts; beyond it the map is constant.
  const double t0_max = passive.status == StepStatus::ok ? passive.stance_time : p.t_max;
  TargetMap F{p, opt, xdot, y, alpha_td, xt, yt, t0_max};
  cmd.t0_max = t0_max;

  // Seeds: the hints (tried first, before any scan: continuation usually converges in a few iterations),
  // then the best points of a scan of the box, kept apart by at least one scan cell so that the starts
  // explore different branches.
  struct Seed {
    Vec2 z;
    TargetMap::Eval e;
  };
  bool found_bottomed = false;
  double best = std::numeric_limits<double>::infinity();
  auto try_seed = [&](const Seed& s) {
    TargetMap::Eval e = newton(F, s.z, s.e, opt.max_iter, opt.tol, &cmd.iterations);
    if (!e.valid) return false;
    const double res = norm_inf(e.r);
    const bool hit = res < opt.tol;
    if (hit) found_bottomed = found_bottomed || !F.acceptable(e);
    if ((hit && F.acceptable(e)) || res < best) {  // the command, or the best attempt so far
      best = res;
      cmd.t0 = e.z[0];
      cmd.A = e.z[1];
      cmd.residual = res;
      cmd.step = e.step;
    }
    return hit && F.acceptable(e);
  };
  auto done = [&](DeadbeatStatus st) {
    cmd.status = st;
    cmd.simulations += F.sims;
    return cmd;
  };
  for (const auto& h : hints) {
    const Vec2 z = F.clamp(Vec2(h.first, h.second));
    TargetMap::Eval e = F(z);
    if (e.valid && try_seed({z, std::move(e)})) return done(DeadbeatStatus::ok);
  }

  std::vector<Seed> scan;
  const int nt = std::max(opt.scan_t0, 2), na = std::max(opt.scan_A, 2);
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < na; ++j) {
      const Vec2 z(t0_max * (i + 0.5) / nt, p.La_min + (p.La_max - p.La_min) * (j + 0.5) / na);
      TargetMap::Eval e = F(z);
      if (e.valid) scan.push_back({z, std::move(e)});
    }
  // Order: acceptable points first, then by residual. Diversity: first the best point of each t0 column
  // (the map is often flat in A for late starts, where the best residuals of a coarse scan cluster without
  // a root nearby), then the rest, never two seeds in the same cell neighbourhood.
  std::stable_sort(scan.begin(), scan.end(), [&](const Seed& a, const Seed& b) {
    const bool aa = F.acceptable(a.e), ab = F.acceptable(b.e);
    if (aa != ab) return aa;
    return a.e.r.norm() < b.e.r.norm();
  });
  std::vector<Seed> seeds;
  const Vec2 cell(t0_max / nt, (p.La_max - p.La_min) / na);
  auto near = [&](const Seed& s) {
    for (const Seed& q : seeds)
      if (std::fabs(q.z[0] - s.z[0]) < 1.01 * cell[0] && std::fabs(q.z[1] - s.z[1]) < 1.01 * cell[1]) return true;
    return false;
  };
  std::vector<bool> column_used(nt, false);
  for (const Seed& s : scan) {  // best of each column, best columns first
    if (seeds.size() >= static_cast<size_t>(opt.seeds)) break;
    const int col = std::min(nt - 1, static_cast<int>(s.z[0] / cell[0]));
    if (column_used[col] || near(s)) continue;
    column_used[col] = true;
    seeds.push_back(s);
  }
  for (const Seed& s : scan) {
    if (seeds.size() >= static_cast<size_t>(2 * opt.seeds)) break;
    if (!near(s)) seeds.push_back(s);
  }
  for (const Seed& s : seeds)
    if (try_seed(s)) return done(DeadbeatStatus::ok);
  return done(found_bottomed ? DeadbeatStatus::only_bottomed_out : DeadbeatStatus::no_solution);
}

}  // namespace seahop

#include "seahop/models/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "seahop/models/dop853.h"
#include "seahop/models/roots.h"

namespace seahop {
namespace {

// Stance state integrated by the simulator: the Cartesian body state [x, y, x', y'] (foot at the origin). The
// actuator work W = int F(L_k) L_a' dt is the integrator's quadrature: integrated with the same weights, it
// does not steer the step, and it adds no component to the stage arithmetic.
using State = Vec4<double>;

double spring_energy(double Lk, const Params& p) {
  const double c = p.L_k0 - Lk;
  return 0.5 * p.k * c * c;
}

// The smooth motion on one piece of the actuator profile.
struct Piece {
  Piece(const ActuatorProfile& La, size_t i) : c(La.coefficients(i)), t0(La.knot(i)) {}
  std::array<double, 4> c;
  double t0;
  double pos(double t) const { return ActuatorProfile::eval_poly(c, t - t0, 0); }
  double vel(double t) const { return ActuatorProfile::eval_poly(c, t - t0, 1); }
};

// Event functions (docs/model.md §1): take-off when the spring reaches its stop, the body on the ground, and the
// spring's shortest length (where L_k' changes sign from - to +).
struct Events {
  const Params& p;
  const Piece& piece;
  double to(double t, const State& y) const {
    return spring_length(leg_length(y), piece.pos(t), p) - p.Lk_max();
  }
  double ground(const State& y) const { return y[kY]; }
  bool below_ground(const State& y) const { return y[kY] <= 0; }
  double dLk(double t, const State& y) const { return leg_rate(y) - piece.vel(t); }
};

double spring_length_of(const State& y, double La, const Params& p) {
  return spring_length(leg_length(y), La, p);
}

}  // namespace

std::string to_string(StepStatus s) {
  switch (s) {
    case StepStatus::ok: return "ok";
    case StepStatus::no_touchdown: return "no_touchdown";
    case StepStatus::fell: return "fell";
    case StepStatus::stance_timeout: return "stance_timeout";
    case StepStatus::no_flight: return "no_flight";
    case StepStatus::integration_failed: return "integration_failed";
  }
  return "?";
}

double apex_energy(const Params& p, double xdot, double y) {
  return p.total_mass() * (0.5 * xdot * xdot + p.g * y);
}

Touchdown touchdown(const Params& p, double xdot, double y, double alpha_td) {
  Touchdown td;
  const double y_td = touchdown_com_height(alpha_td, p);
  if (!(y_td > 0) || !(y >= y_td)) return td;  // leg pointing into the ground, or apex below TD height
  const double vx = xdot, vy = -std::sqrt(2 * p.g * (y - y_td));
  const double c = std::cos(alpha_td), s = std::sin(alpha_td);
  td.ok = true;
  td.flight_time = -vy / p.g;
  td.x_com_from_apex = vx * td.flight_time;
  // The body keeps the COM's flight velocity (eq. 5); the foot stops and its kinetic energy is lost.
  td.state << p.L0, vx * c + vy * s, alpha_td, (-vx * s + vy * c) / p.L0;
  td.energy_lost = 0.5 * p.m_f * (vx * vx + vy * vy);
  return td;
}

StepResult apex_step(const Params& p, double xdot, double y, double alpha_td, const ActuatorProfile& La,
                     const StepOptions& opt) {
  StepResult r;
  r.alpha_td = alpha_td;
  r.xdot_in = xdot;
  r.y_in = y;
  const Touchdown td = touchdown(p, xdot, y, alpha_td);
  if (!td.ok) {
    r.status = StepStatus::no_touchdown;
    return r;
  }
  r.td_state = td.state;
  r.lost_touchdown = td.energy_lost;

  State state = cartesian_from_polar(td.state);
  double work = 0;  // actuator work so far [J]
  double t = 0;
  double La_now = 0;  // L_a is 0 in flight
  r.min_spring_length = p.Lk_max();
  auto record = [&](double tt, const State& yy, double la) {
    if (!opt.record_trajectory) return;
    const Vec4<double> s = polar_from_cartesian(yy);
    r.trajectory.push_back({tt, s[kL], s[kLdot], s[kAlpha], s[kAlphaDot], la, spring_length(s[kL], la, p)});
  };
  record(0, state, 0);

  enum class Stop { none, takeoff, fell, failed } stop = Stop::none;
  if (!state.allFinite()) stop = Stop::failed;  // an apex or parameters so extreme that touchdown overflows
  OdeOptions ode;
  ode.rtol = opt.rtol;
  ode.atol = opt.atol;
  ode.h_initial = 0;     // the integrator's own starting step; later pieces continue with the last one

  for (size_t i = La.piece_index(0); i < La.piece_count() && stop == Stop::none && t < p.t_max; ++i) {
    const Piece piece{La, i};
    // Piece start: an actuator jump moves L_k at fixed body position; its work is the spring energy change.
    const double La_next = piece.pos(t);
    if (La_next != La_now) {
      const double Lk_before = spring_length_of(state, La_now, p);
      const double Lk_after = spring_length_of(state, La_next, p);
      if (Lk_after > p.Lk_max()) {
        // The spring would pass its stop: take-off at once. The spring releases only down to its stop; the
        // rest of the jump is internal motion of the free leg, which (like any instantaneous internal
        // impulse) leaves the COM's position and momentum as they were, so the take-off state is the body's
        // state at the jump. This is the limit of ever faster ramps.
        work += spring_energy(p.Lk_max(), p) - spring_energy(Lk_before, p);
        r.takeoff_by_jump = true;
        La_now = La_next;
        stop = Stop::takeoff;
        record(t, state, La_now);
        break;
      }
      work += spring_energy(Lk_after, p) - spring_energy(Lk_before, p);
      r.min_spring_length = std::min(r.min_spring_length, Lk_after);
      La_now = La_next;
      record(t, state, La_now);
    }
    const Events ev{p, piece};
    if (t == 0 && ev.dLk(0, state) >= 0 && ev.to(0, state) >= 0) {  // leaving the stop at once
      stop = Stop::takeoff;
      break;
    }
    const double t_end = std::min(i + 1 < La.piece_count() ? La.knot(i + 1) : p.t_max, p.t_max);
    if (!(t_end > t)) continue;

    // The stance equations and the actuator power F(L_k) L_a' as the quadrature's integrand.
    auto rhs = [&](double tt, const State& q, double& power) {
      const double la = piece.pos(tt), L = leg_length(q);
      power = spring_force(spring_length(L, la, p), p) * piece.vel(tt);
      return stance_rhs_cartesian(q, L, la, p);
    };
    double stop_time = 0;
    double end_time = t, stop_work = 0, end_work = 0;  // the quadrature runs from 0 at this piece's start
    State stop_state = state, end_state = state;
    auto on_step = [&](const auto& dense) {
      const double ta = dense.t0, tb = dense.t1();
      const State& y_old = dense.y0();
      const State& y_new = dense.y1();
      end_state = y_new;
      end_time = tb;
      end_work = dense.q1();
      const double da = ev.dLk(ta, y_old), db = ev.dLk(tb, y_new);
      double ga = ev.to(ta, y_old);
      const double gb = ev.to(tb, y_new);
      // Shortest spring inside the step.
      if (da < 0 && db >= 0) {
        const double tm = brent_root([&](double s) { return ev.dLk(s, dense(s)); }, ta, tb, da, db, opt.event_tol);
        r.min_spring_length = std::min(r.min_spring_length, spring_length_of(dense(tm), piece.pos(tm), p));
      }
      // Terminal events: the earliest of take-off and body-on-ground.
      double t_hit = std::numeric_limits<double>::infinity();
      Stop what = Stop::none;
      if (gb >= 0) {
        double a = ta;
        if (ga >= 0) {  // only right after touchdown (L_k on the stop, moving off it): find where it dips
          for (int k = 1; k < 16 && ga >= 0; ++k) {
            a = ta + (tb - ta) * k / 16.0;
            ga = ev.to(a, dense(a));
          }
        }
        if (ga < 0) {
          t_hit = brent_root([&](double s) { return ev.to(s, dense(s)); }, a, tb, ga, gb, opt.event_tol);
          what = Stop::takeoff;
        }
      }
      if (ev.below_ground(y_new)) {
        const double tf = brent_root([&](double s) { return ev.ground(dense(s)); }, ta, tb, ev.ground(y_old),
                                     ev.ground(y_new), opt.event_tol);
        if (tf < t_hit) {
          t_hit = tf;
          what = Stop::fell;
        }
      }
      // A recorded trajectory is sampled inside the step from its continuous extension, every
      // record_dt at most: the steps themselves are some 20 ms long.
      auto record_inside = [&](double t_stop) {
        if (!opt.record_trajectory) return;
        const int n = static_cast<int>(std::min(1e4, std::ceil((t_stop - ta) / opt.record_dt)));
        for (int j = 1; j < n; ++j) {
          const double tj = ta + (t_stop - ta) * j / n;
          record(tj, dense(tj), piece.pos(tj));
        }
      };
      if (what != Stop::none) {
        stop = what;
        stop_time = t_hit;
        stop_state = dense(t_hit);
        stop_work = dense.quadrature(t_hit);
        record_inside(t_hit);
        return true;
      }
      r.min_spring_length = std::min(r.min_spring_length, gb + p.Lk_max());
      record_inside(tb);
      record(tb, y_new, piece.pos(tb));
      return false;
    };
    ode.max_steps = opt.max_steps - r.integrator_steps;
    const OdeRun run = dop853<4>(rhs, t, state, t_end, ode, on_step);
    r.rhs_evaluations += run.evaluations;
    r.integrator_steps += run.steps;
    ode.h_initial = run.h_next;  // carry the step size across the breakpoint
    if (run.failed()) {  // keep the last accepted state for the record
      stop = Stop::failed;
      t = end_time;
      state = end_state;
      work += end_work;
      break;
    }
    if (stop != Stop::none) {
      t = stop_time;
      state = stop_state;
      work += stop_work;
      La_now = piece.pos(t);
      r.min_spring_length = std::min(r.min_spring_length, spring_length_of(state, La_now, p));
      record(t, state, La_now);
    } else {
      t = t_end;
      state = end_state;
      work += end_work;
      La_now = piece.pos(t);
    }
  }

  r.stance_time = t;
  r.to_state = polar_from_cartesian(state);
  r.La_takeoff = La_now;
  r.actuator_work = work;
  r.bottomed_out = r.min_spring_length < p.Lk_min;
  if (stop == Stop::failed || !state.allFinite()) {
    r.status = StepStatus::integration_failed;
    return r;
  }
  if (stop == Stop::fell) {
    r.status = StepStatus::fell;
    return r;
  }
  if (stop == Stop::none) {
    r.status = StepStatus::stance_timeout;
    return r;
  }
  // At a take-off through the stop the leg is L_f + L_a + L_kmax = L; after a jump the foot is picked up
  // where it stood (see above): either way the foot is at the foothold, L from the body.
  const Vec4<double> apex = takeoff_to_apex(r.to_state, r.to_state[kL], p);
  const double vb2 = state[kXdot] * state[kXdot] + state[kYdot] * state[kYdot];
  // Inelastic pick-up of the foot: momentum is kept, the relative kinetic energy is lost.
  r.lost_takeoff = 0.5 * p.M * p.m_f / p.total_mass() * vb2;
  if (!(apex[3] > 0)) {
    r.status = StepStatus::no_flight;
    return r;
  }
  r.x = apex[0];
  r.xdot = apex[1];
  r.y = apex[2];
  // Finite inputs can still overflow on the way (a huge apex speed squared): never report such a step as ok.
  const bool finite = std::isfinite(r.x) && std::isfinite(r.xdot) && std::isfinite(r.y) &&
                      std::isfinite(r.lost_takeoff) && std::isfinite(r.actuator_work) &&
                      std::isfinite(r.min_spring_length) && std::isfinite(r.stance_time) && r.to_state.allFinite();
  r.status = finite ? StepStatus::ok : StepStatus::integration_failed;
  return r;
}

std::string trajectory_csv(const StepResult& r) {
  std::ostringstream o;
  o.precision(12);
  // Angles in files are degrees (docs/model.md §7).
  o << "t_s,L_m,Ldot_mps,alpha_deg,alphadot_degps,La_m,Lk_m\n";
  const double deg = 180 / M_PI;
  for (const auto& s : r.trajectory)
    o << s.t << "," << s.L << "," << s.Ldot << "," << s.alpha * deg << "," << s.alphadot * deg << "," << s.La << ","
      << s.Lk << "\n";
  return o.str();
}

}  // namespace seahop

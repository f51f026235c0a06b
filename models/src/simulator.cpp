#include "seahop/models/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "seahop/models/ode.h"
#include "seahop/models/roots.h"

namespace seahop {
namespace {

// Stance state integrated by the simulator: eqs. (3)-(4) plus the actuator work W' = F(L_k) L_a', padded
// with a constant sixth component so that Eigen vectorises the stage arithmetic in pairs.
using Vec5 = Eigen::Matrix<double, 6, 1>;

double spring_energy(double Lk, const Params& p) {
  const double c = p.L_k0 - Lk;
  return 0.5 * p.k * c * c;
}

Vec4<double> head(const Vec5& y) { return y.head<4>(); }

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
  double to(double t, const Vec5& y) const { return spring_length(y[kL], piece.pos(t), p) - p.Lk_max(); }
  double ground(const Vec5& y) const { return y[kL] * std::sin(y[kAlpha]); }
  // Cheap test for "ground(y) <= 0" (L > 0 in stance): the leg has rotated out of (0, pi).
  bool below_ground(const Vec5& y) const { return y[kL] <= 0 || y[kAlpha] <= 0 || y[kAlpha] >= M_PI; }
  double dLk(double t, const Vec5& y) const { return y[kLdot] - piece.vel(t); }
};

}  // namespace

std::string to_string(StepStatus s) {
  switch (s) {
    case StepStatus::ok: return "ok";
    case StepStatus::no_touchdown: return "no_touchdown";
    case StepStatus::fell: return "fell";
    case StepStatus::stance_timeout: return "stance_timeout";
    case StepStatus::no_flight: return "no_flight";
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

  Vec5 state;
  state << td.state, 0.0, 0.0;
  double t = 0;
  double La_now = 0;  // L_a is 0 in flight
  r.min_spring_length = p.Lk_max();
  auto record = [&](double tt, const Vec5& yy, double la) {
    if (opt.record_trajectory)
      r.trajectory.push_back({tt, yy[kL], yy[kLdot], yy[kAlpha], yy[kAlphaDot], la, spring_length(yy[kL], la, p)});
  };
  record(0, state, 0);

  enum class Stop { none, takeoff, fell } stop = Stop::none;
  OdeOptions ode;
  ode.rtol = opt.rtol;
  ode.atol = opt.atol;
  ode.error_dims = 4;     // the work integral follows the state's accuracy
  ode.h_initial = 1e-4;  // the first step sees L_k on its stop: keep it short

  for (size_t i = La.piece_index(0); i < La.piece_count() && stop == Stop::none && t < p.t_max; ++i) {
    const Piece piece{La, i};
    // Piece start: an actuator jump moves L_k at fixed body position; its work is the spring energy change.
    const double La_next = piece.pos(t);
    if (La_next != La_now) {
      const double Lk_before = spring_length(state[kL], La_now, p);
      const double Lk_after = spring_length(state[kL], La_next, p);
      if (Lk_after > p.Lk_max()) {
        // The spring would pass its stop: take-off at once. The spring releases only down to its stop; the
        // rest of the jump is internal motion of the free leg, which (like any instantaneous internal
        // impulse) leaves the COM's position and momentum as they were, so the take-off state is the body's
        // state at the jump. This is the limit of ever faster ramps.
        state[4] += spring_energy(p.Lk_max(), p) - spring_energy(Lk_before, p);
        r.takeoff_by_jump = true;
        La_now = La_next;
        stop = Stop::takeoff;
        record(t, state, La_now);
        break;
      }
      state[4] += spring_energy(Lk_after, p) - spring_energy(Lk_before, p);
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

    auto rhs = [&](double tt, const Vec5& yy) {
      Vec5 d;
      const double la = piece.pos(tt);
      d.head<4>() = stance_rhs(head(yy), la, p);
      d[4] = spring_force(spring_length(yy[kL], la, p), p) * piece.vel(tt);
      d[5] = 0;
      return d;
    };
    double stop_time = 0;
    Vec5 stop_state = state;
    auto on_step = [&](const DenseStep<6>& dense) {
      const Vec5& y_old = dense.y0();
      const Vec5& y_new = dense.y1();
      const double ta = dense.t0, tb = dense.t1();
      // Shortest spring inside the step.
      const double da = ev.dLk(ta, y_old), db = ev.dLk(tb, y_new);
      if (da < 0 && db >= 0) {
        const double tm = brent_root([&](double s) { return ev.dLk(s, dense(s)); }, ta, tb, da, db, opt.event_tol);
        r.min_spring_length = std::min(r.min_spring_length, spring_length(dense(tm)[kL], piece.pos(tm), p));
      }
      // Terminal events: the earliest of take-off and body-on-ground.
      double t_hit = std::numeric_limits<double>::infinity();
      Stop what = Stop::none;
      double ga = ev.to(ta, y_old);
      const double gb = ev.to(tb, y_new);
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
      if (what != Stop::none) {
        stop = what;
        stop_time = t_hit;
        stop_state = dense(t_hit);
        return true;
      }
      r.min_spring_length = std::min(r.min_spring_length, spring_length(y_new[kL], piece.pos(tb), p));
      record(tb, y_new, piece.pos(tb));
      return false;
    };
    Vec5 end_state = state;
    const OdeRun run = dopri5<6>(rhs, t, state, t_end, ode, [&](const DenseStep<6>& d) {
      end_state = d.y1();
      return on_step(d);
    });
    r.rhs_evaluations += run.evaluations;
    ode.h_initial = run.h_next;  // carry the step size across the breakpoint
    if (stop != Stop::none) {
      t = stop_time;
      state = stop_state;
      La_now = piece.pos(t);
      r.min_spring_length = std::min(r.min_spring_length, spring_length(state[kL], La_now, p));
      record(t, state, La_now);
    } else {
      t = t_end;
      state = end_state;
      La_now = piece.pos(t);
    }
  }

  r.stance_time = t;
  r.to_state = head(state);
  r.La_takeoff = La_now;
  r.actuator_work = state[4];
  r.bottomed_out = r.min_spring_length < p.Lk_min;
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
  const double vb2 = body_velocity(r.to_state).squaredNorm();
  // Inelastic pick-up of the foot: momentum is kept, the relative kinetic energy is lost.
  r.lost_takeoff = 0.5 * p.M * p.m_f / p.total_mass() * vb2;
  if (!(apex[3] > 0)) {
    r.status = StepStatus::no_flight;
    return r;
  }
  r.status = StepStatus::ok;
  r.x = apex[0];
  r.xdot = apex[1];
  r.y = apex[2];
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

// The SLIP's viability problem on a grid (viability.h): the transition map, the two kernels, the measure,
// the policy and the capture basins.
#include "seahop/viability/viability.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "seahop/base/errors.h"
#include "seahop/models/simulator.h"
#include "seahop/viability/policy.h"

namespace seahop::viability {

std::string to_string(Coords c) { return c == Coords::apex ? "apex" : "energy"; }

// Energy coordinates as grid-based SLIP codes write them (y = E s / m / g, xdot = sqrt(2 E (1 - s) / m)),
// with m the hopper's whole mass: its COM is the point whose apex the state is.
std::array<double, 2> apex_of(const Params& p, Coords c, double v0, double v1) {
  if (c == Coords::apex) return {v0, v1};
  const double m = p.total_mass();
  return {std::sqrt(((v0 * (1 - v1)) / m) * 2), ((v0 * v1) / m) / p.g};
}

std::array<double, 2> coords_of(const Params& p, Coords c, double xdot, double y) {
  if (c == Coords::apex) return {xdot, y};
  const double m = p.total_mass();
  const double pe = m * p.g * y, ke = m / 2 * xdot * xdot;
  return {pe + ke, pe / (pe + ke)};
}

namespace {

// The controls of a class in search order: the passive motion first, then by growing |A| (the least
// actuation that keeps the hopper viable), t0 rising; the family's A = 0 nodes are the passive motion once.
std::vector<std::array<double, 2>> control_grid(const Params& p, const ViabilityOptions& o) {
  if (o.motion == MotionClass::none) return {{0.0, 0.0}};
  double t0_max = o.t0_max;
  if (t0_max < 0) {
    const NeutralResult n = neutral_touchdown_angle(p, o.xdot_ref, o.y_ref);
    const StepResult r = n.ok ? apex_step(p, o.xdot_ref, o.y_ref, n.alpha_td, ActuatorProfile::none()) : StepResult{};
    if (!n.ok || r.status != StepStatus::ok)
      throw InputError("--t0-range: the passive step fails at the reference apex, so there is no default range");
    t0_max = r.stance_time;
  }
  std::vector<std::array<double, 2>> c{{0.0, 0.0}};
  const std::vector<double> t0 = linspace(o.t0_min, t0_max, o.n_t0), A = linspace(o.A_min, o.A_max, o.n_A);
  std::vector<double> amps;
  for (double a : A)
    if (a != 0) amps.push_back(a);
  std::stable_sort(amps.begin(), amps.end(), [](double a, double b) { return std::fabs(a) < std::fabs(b); });
  for (double a : amps)
    for (double t : t0) c.push_back({t, a});
  return c;
}

// The angle of a viable node with the largest margin: the most consecutive viable angles on its weaker
// side, so that an error in the committed angle still keeps the hopper viable; ties to the lower index.
int policy_angle(const KernelResult& k, int i, int A) {
  int best = -1, best_margin = -1;
  for (int a = 0; a < A; ++a) {
    if (!k.action_viable[i * A + a]) continue;
    int left = 0, right = 0;
    while (a - left - 1 >= 0 && k.action_viable[i * A + a - left - 1]) ++left;
    while (a + right + 1 < A && k.action_viable[i * A + a + right + 1]) ++right;
    const int margin = std::min(left, right);
    if (margin > best_margin) best = a, best_margin = margin;
  }
  return best;
}

double kernel_area(const StateGrid& g, const std::vector<uint8_t>& K, Rule rule) {
  const int c0 = std::max(1, g.size0() - 1), c1 = std::max(1, g.size1() - 1);
  double area = 0;
  for (int i0 = 0; i0 < c0; ++i0)
    for (int i1 = 0; i1 < c1; ++i1) {
      const int hi0 = g.size0() > 1 ? i0 + 1 : i0, hi1 = g.size1() > 1 ? i1 + 1 : i1;
      const bool in[4] = {K[g.node(i0, i1)] != 0, K[g.node(hi0, i1)] != 0, K[g.node(i0, hi1)] != 0,
                          K[g.node(hi0, hi1)] != 0};
      const bool all = in[0] && in[1] && in[2] && in[3], any = in[0] || in[1] || in[2] || in[3];
      if (rule == Rule::conservative ? all : any) area += g.cell_area(i0, i1);
    }
  return area;
}

// The policy of every conservative-kernel node: its angle with the largest margin, and per dh the witness.
void fill_policy(ViabilityResult& r) {
  const ViabilityOptions& o = r.options;
  const int N = r.grid.nodes(), A = static_cast<int>(o.alpha_td.size()), J = static_cast<int>(r.dh.size());
  r.policy.clear();
  for (int i = 0; i < N; ++i) {
    if (!r.conservative.viable[i]) continue;
    PolicyEntry e;
    e.node = i;
    const int a = o.sensed ? -1 : policy_angle(r.conservative, i, A);
    e.alpha_td = a >= 0 ? o.alpha_td[a] : NAN;
    e.viable.assign(r.conservative.action_viable.begin() + static_cast<long>(i) * A,
                    r.conservative.action_viable.begin() + static_cast<long>(i + 1) * A);
    if (a >= 0)
      for (int j = 0; j < J; ++j) {
        const int m = r.conservative.witness[(static_cast<size_t>(i) * A + a) * J + j];
        e.motions.push_back({r.dh[j], r.controls[m][0], r.controls[m][1]});
      }
    r.policy.push_back(std::move(e));
  }
}

}  // namespace

ViabilityOptions default_viability_options(const Params& p) {
  ViabilityOptions o;
  o.axis0 = linspace(0.2, 2.0, 41);
  o.axis1 = linspace(p.L0, 2 * p.L0, 41);
  for (double a : linspace(90, 120, 31)) o.alpha_td.push_back(a * M_PI / 180);
  o.terrain = 0.05;
  o.terrain_grid = 9;
  o.target = std::array<double, 4>{1.0, 1.0, 0.7, 0.7};
  return o;
}

ViabilityProblem::ViabilityProblem(const Params& p, const ViabilityOptions& o)
    : p_(p), o_(o), grid_(o.axis0, o.axis1, o.edges) {
  dh_ = o.terrain > 0 ? linspace(-o.terrain, o.terrain, std::max(1, o.terrain_grid)) : std::vector<double>{0.0};
  controls_ = control_grid(p, o);
  for (const auto& c : controls_) profiles_.push_back(ActuatorProfile::step(o.motion, c[0], c[1], p.v_max, p.a_max));
  apex_.resize(grid_.nodes());
  for (int i = 0; i < grid_.nodes(); ++i) apex_[i] = apex_of(p, o.coords, grid_.value(i, 0), grid_.value(i, 1));
  map_.grid = &grid_;
  map_.actions = static_cast<int>(o.alpha_td.size());
  map_.disturbances = static_cast<int>(dh_.size());
  map_.controls = static_cast<int>(controls_.size());
  map_.next = [this](int i, int a, int j, int m) -> CellCode {
    // The apex is above the ground the step left; the stance happens on ground dh higher.
    const StepResult s = apex_step(p_, apex_[i][0], apex_[i][1] - dh_[j], o_.alpha_td[a], profiles_[m], o_.step);
    if (s.status == StepStatus::no_touchdown) return kFailedForAll;
    if (s.status != StepStatus::ok) return kFailed;
    if (o_.spring_limit && s.bottomed_out) return kFailed;
    if (!o_.allow_reversal && !(s.xdot > 0)) return kFailed;
    const auto c = coords_of(p_, o_.coords, s.xdot, s.y);
    return grid_.cell(c[0], c[1]);
  };
}

KernelOptions ViabilityProblem::first_round_options() const {
  KernelOptions ko;
  ko.sensed = o_.sensed;
  ko.rule = Rule::conservative;
  return ko;
}

ViabilityResult viability(const Params& p, const ViabilityOptions& o) {
  const ViabilityProblem problem(p, o);
  TransitionCache cache(problem.map());
  return viability(problem, cache, o.workers);
}

ViabilityResult viability(const ViabilityProblem& problem, TransitionCache& cache, int workers) {
  const auto t_start = std::chrono::steady_clock::now();
  const Params& p = problem.params();
  ViabilityOptions o = problem.options();
  o.workers = workers;
  ViabilityResult r;
  r.options = o;
  r.grid = problem.grid();
  r.dh = problem.dh();
  r.controls = problem.controls();
  const StateGrid& g = r.grid;
  const TransitionMap& map = problem.map();
  KernelOptions ko;
  ko.sensed = o.sensed;
  ko.workers = o.workers;
  ko.progress = o.progress;
  ko.rule = Rule::conservative;
  r.conservative = viability_kernel(cache, ko);
  fill_policy(r);
  // The policy at finer terrain: a node whose angle meets a dh between the grid's values that no motion
  // absorbs is removed, and the kernel computed again within the rest, until every node passes.
  if (o.verify_factor > 1 && !o.sensed && r.dh.size() > 1) {
    r.verification.factor = o.verify_factor;
    std::vector<uint8_t> within;
    for (;;) {
      const PolicyCheck c = check_policy(policy_of(p, r), o.verify_factor, o.workers);
      r.verification.dh_values = static_cast<int>(c.dh.size());
      r.verification.transitions += c.transitions;
      if (c.failing.empty()) {
        // The policy keeps the angles that passed (the policy angle itself, where it did).
        const int A = map.actions, J = map.disturbances;
        for (PolicyEntry& e : r.policy) {
          const double alpha = c.alpha_td[e.node];
          if (alpha == e.alpha_td) continue;
          e.alpha_td = alpha;
          const int a = static_cast<int>(std::find(o.alpha_td.begin(), o.alpha_td.end(), alpha) - o.alpha_td.begin());
          e.motions.clear();
          for (int j = 0; j < J; ++j) {
            const int m = r.conservative.witness[(static_cast<size_t>(e.node) * A + a) * J + j];
            e.motions.push_back({r.dh[j], r.controls[m][0], r.controls[m][1]});
          }
        }
        break;
      }
      r.verification.removed += static_cast<int>(c.failing.size());
      ++r.verification.iterations;
      within = r.conservative.viable;
      for (int n : c.failing) within[n] = 0;
      ko.within = &within;
      r.conservative = viability_kernel(cache, ko);
      fill_policy(r);
    }
    ko.within = nullptr;
  }
  const int N = g.nodes(), A = map.actions, J = map.disturbances;
  if (o.target) {
    const auto& t = *o.target;
    r.target_nodes.assign(N, 0);
    bool any = false;
    for (int i = 0; i < N; ++i) {
      const double v0 = g.value(i, 0), v1 = g.value(i, 1);
      const bool in0 = g.size0() == 1 || (v0 >= t[0] && v0 <= t[1]);
      const bool in1 = g.size1() == 1 || (v1 >= t[2] && v1 <= t[3]);
      if (in0 && in1) r.target_nodes[i] = 1, any = true;
    }
    r.capture_nodes = r.target_nodes;
    if (!any) {  // a point (or a box between nodes): the corners of its cell
      const CellCode c = g.cell(0.5 * (t[0] + t[1]), 0.5 * (t[2] + t[3]));
      if (c == kFailed) throw InputError("--target: outside the grid's box");
      std::array<int, 4> nodes{};
      const int n = g.corners(c, nodes);
      for (int k = 0; k < n; ++k) r.target_nodes[nodes[k]] = 1;
      // Capture aims at the nodes within capture_cells of that cell.
      const int lo = c / 4, c0 = g.index0(lo), c1 = g.index1(lo), w = o.capture_cells;
      r.capture_nodes.assign(N, 0);
      for (int i = 0; i < N; ++i) {
        const int i0 = g.index0(i), i1 = g.index1(i);
        if (i0 >= c0 - w && i0 <= c0 + 1 + w && i1 >= c1 - w && i1 <= c1 + 1 + w) r.capture_nodes[i] = 1;
      }
    }
  }
  if (!o.full_report) {
    r.transitions = cache.transitions();
    r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    return r;
  }
  ko.rule = Rule::optimistic;
  r.optimistic = viability_kernel(cache, ko);

  r.measure.assign(N, 0.0);
  for (int i = 0; i < N; ++i) {
    if (!r.conservative.viable[i]) continue;
    if (!o.sensed) {
      int n = 0;
      for (int a = 0; a < A; ++a) n += r.conservative.action_viable[i * A + a];
      r.measure[i] = static_cast<double>(n) / A;
    } else {
      double sum = 0;
      for (int j = 0; j < J; ++j) {
        int n = 0;
        for (int a = 0; a < A; ++a) n += r.conservative.witness[(static_cast<size_t>(i) * A + a) * J + j] >= 0;
        sum += static_cast<double>(n) / A;
      }
      r.measure[i] = sum / J;
    }
  }
  if (o.target) {
    ko.rule = Rule::conservative;
    r.capture = capture_steps(cache, r.conservative, r.capture_nodes, o.capture_max_steps, ko);
  }
  r.area_conservative = kernel_area(g, r.conservative.viable, Rule::conservative);
  r.area_optimistic = kernel_area(g, r.optimistic.viable, Rule::optimistic);
  r.transitions = cache.transitions();
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return r;
}

bool contains_target(const ViabilityResult& r) {
  if (r.target_nodes.empty()) return false;
  for (size_t i = 0; i < r.target_nodes.size(); ++i)
    if (r.target_nodes[i] && !r.conservative.viable[i]) return false;
  return true;
}

MaxTerrain max_terrain(const Params& p, ViabilityOptions o, double hi, double tol) {
  MaxTerrain m;
  o.full_report = false;
  auto holds = [&](double D) {
    o.terrain = D;
    ++m.kernels;
    return contains_target(viability(p, o));
  };
  if (!holds(0)) {
    m.D = NAN;
    return m;
  }
  double lo = 0;
  if (holds(hi)) {
    m.D = hi;
    m.bracket = 0;
    return m;
  }
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    (holds(mid) ? lo : hi) = mid;
  }
  m.D = lo;
  m.bracket = hi - lo;
  return m;
}

}  // namespace seahop::viability

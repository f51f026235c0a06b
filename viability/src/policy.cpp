// A kernel's policy: from a result or viability.json, one step, a closed-loop run, the finer-terrain check
// (policy.h).
#include "seahop/viability/policy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <random>

#include <nlohmann/json.hpp>

#include "seahop/base/errors.h"
#include "seahop/base/input_file.h"
#include "seahop/base/io.h"
#include "seahop/base/validate.h"
#include "seahop/models/simulator.h"

#include "seahop/parallel/batch.h"

namespace seahop::viability {

namespace {

// Grid steps (4-neighbours) from each node to the nearest node outside the kernel; a node on the box's edge
// is one step from the outside.
std::vector<int> kernel_depth(const StateGrid& g, const std::vector<uint8_t>& K) {
  const int N = g.nodes();
  std::vector<int> d(N, std::numeric_limits<int>::max());
  std::deque<int> q;
  for (int i = 0; i < N; ++i) {
    const int i0 = g.index0(i), i1 = g.index1(i);
    const bool edge = (g.size0() > 1 && (i0 == 0 || i0 == g.size0() - 1)) || (g.size1() > 1 && (i1 == 0 || i1 == g.size1() - 1));
    if (!K[i]) d[i] = 0, q.push_back(i);
    else if (edge) d[i] = 1, q.push_back(i);
  }
  while (!q.empty()) {
    const int i = q.front();
    q.pop_front();
    const int i0 = g.index0(i), i1 = g.index1(i);
    const int nb[4][2] = {{i0 - 1, i1}, {i0 + 1, i1}, {i0, i1 - 1}, {i0, i1 + 1}};
    for (const auto& n : nb) {
      if (n[0] < 0 || n[1] < 0 || n[0] >= g.size0() || n[1] >= g.size1()) continue;
      const int j = g.node(n[0], n[1]);
      if (d[j] > d[i] + 1) d[j] = d[i] + 1, q.push_back(j);
    }
  }
  return d;
}

// The kernel node nearest to (v0, v1) in grid-index units (the cell's corners first); -1 when the kernel is
// empty.
int nearest_kernel_node(const KernelPolicy& k, double v0, double v1) {
  const StateGrid& g = k.grid;
  auto frac = [&](int axis, double v) {
    const std::vector<double>& a = g.axis(axis);
    if (a.size() == 1) return 0.0;
    const int i = std::clamp<int>(static_cast<int>(std::upper_bound(a.begin(), a.end(), v) - a.begin()) - 1, 0,
                                  static_cast<int>(a.size()) - 2);
    return i + std::clamp((v - a[i]) / (a[i + 1] - a[i]), 0.0, 1.0);
  };
  const double u0 = frac(0, v0), u1 = frac(1, v1);
  int best = -1;
  double best_d = INFINITY;
  for (int i = 0; i < g.nodes(); ++i) {
    if (!k.kernel[i]) continue;
    const double d = std::hypot(g.index0(i) - u0, g.index1(i) - u1);
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

const nlohmann::json& key(const nlohmann::json& j, const char* name, const std::string& where) {
  if (!j.is_object() || !j.contains(name)) throw InputError(where + ": missing key '" + name + "'");
  return j.at(name);
}

}  // namespace

KernelPolicy policy_of(const Params& p, const ViabilityResult& r) {
  KernelPolicy k;
  k.params = p;
  k.coords = r.options.coords;
  k.grid = r.grid;
  k.kernel = r.conservative.viable;
  k.depth = kernel_depth(k.grid, k.kernel);
  k.alpha_td.assign(k.grid.nodes(), NAN);
  k.angles = r.options.alpha_td;
  k.viable.assign(static_cast<size_t>(k.grid.nodes()) * k.angles.size(), 0);
  for (const PolicyEntry& e : r.policy) {
    k.alpha_td[e.node] = e.alpha_td;
    std::copy(e.viable.begin(), e.viable.end(), k.viable.begin() + static_cast<long>(e.node) * k.angles.size());
  }
  k.motion = r.options.motion;
  k.controls = r.controls;
  k.terrain = r.options.terrain;
  k.terrain_grid = static_cast<int>(r.dh.size());
  k.spring_limit = r.options.spring_limit;
  k.allow_reversal = r.options.allow_reversal;
  k.step = r.options.step;
  return k;
}

KernelPolicy read_policy(const std::string& path) {
  const std::string text = read_input_file(path, "policy file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InputError(printable(path, 200) + ": not a JSON file (expected viability.json of `seahop viability`)");
  }
  const std::string where = printable(path, 200);
  KernelPolicy k;
  try {
    Params p = preset("initial");
    const nlohmann::json& params = key(j, "parameters", where);
    for (auto it = params.begin(); it != params.end(); ++it)
      if (it.key() != "precompression") set_param(p, it.key(), it.value().get<double>());
    validate(p, where + ": parameters");
    k.params = p;
    const std::string coords = key(j, "coords", where).get<std::string>();
    if (coords != "apex" && coords != "energy") throw InputError(where + ": coords: expected apex or energy");
    k.coords = coords == "apex" ? Coords::apex : Coords::energy;
    const nlohmann::json& axes = key(j, "axes", where);
    if (!axes.is_array() || axes.size() != 2) throw InputError(where + ": axes: expected two axes");
    const std::string edges = key(j, "edges", where).get<std::string>();
    k.grid = StateGrid(axes[0].at("values").get<std::vector<double>>(), axes[1].at("values").get<std::vector<double>>(),
                       edges == "clamp" ? EdgeRule::clamp : EdgeRule::fail);
    const nlohmann::json& cons = key(key(j, "kernel", where), "conservative", where + ": kernel");
    k.kernel.assign(k.grid.nodes(), 0);
    if (!cons.is_array() || static_cast<int>(cons.size()) != k.grid.size0())
      throw InputError(where + ": kernel.conservative: expected the grid's shape");
    for (int i0 = 0; i0 < k.grid.size0(); ++i0) {
      if (static_cast<int>(cons[i0].size()) != k.grid.size1())
        throw InputError(where + ": kernel.conservative: expected the grid's shape");
      for (int i1 = 0; i1 < k.grid.size1(); ++i1) k.kernel[k.grid.node(i0, i1)] = cons[i0][i1].get<int>() != 0;
    }
    k.depth = kernel_depth(k.grid, k.kernel);
    k.alpha_td.assign(k.grid.nodes(), NAN);
    for (double a : key(key(j, "actions", where), "alpha_td_deg", where + ": actions").get<std::vector<double>>())
      k.angles.push_back(a * M_PI / 180);
    k.viable.assign(static_cast<size_t>(k.grid.nodes()) * k.angles.size(), 0);
    for (const nlohmann::json& e : key(j, "policy", where)) {
      const auto s = key(e, "state", where + ": policy").get<std::vector<double>>();
      const CellCode c = k.grid.cell(s.at(0), s.at(1));
      if (c < 0) throw InputError(where + ": policy: a state outside the grid");
      const int node = c / 4;
      const nlohmann::json& a = key(e, "alpha_td_deg", where + ": policy");
      if (a.is_number()) k.alpha_td[node] = a.get<double>() * M_PI / 180;
      for (double v : key(e, "viable_alpha_deg", where + ": policy").get<std::vector<double>>())
        for (size_t q = 0; q < k.angles.size(); ++q)
          if (std::fabs(k.angles[q] * 180 / M_PI - v) < 1e-9) k.viable[node * k.angles.size() + q] = 1;
    }
    const nlohmann::json& motion = key(j, "motion", where);
    k.motion = parse_motion_class(key(motion, "class", where + ": motion").get<std::string>());
    for (const nlohmann::json& c : key(motion, "controls", where + ": motion"))
      k.controls.push_back({key(c, "t0", where).get<double>(), key(c, "amp", where).get<double>()});
    k.terrain = key(key(j, "terrain", where), "D_m", where + ": terrain").get<double>();
    k.terrain_grid = static_cast<int>(key(key(j, "terrain", where), "dh_m", where + ": terrain").size());
    const nlohmann::json& failure = key(j, "failure", where);
    k.spring_limit = key(failure, "spring_limit", where + ": failure").get<bool>();
    k.allow_reversal = key(failure, "allow_reversal", where + ": failure").get<bool>();
    if (j.contains("integrator_rtol")) k.step.rtol = j["integrator_rtol"].get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": not the layout of viability.json (" + e.what() + ")");
  }
  if (k.controls.empty()) throw InputError(where + ": motion.controls: expected at least one motion");
  return k;
}

PolicyStep policy_step(const KernelPolicy& k, double xdot, double y, double dh) {
  PolicyStep s;
  const auto c = coords_of(k.params, k.coords, xdot, y);
  s.node = nearest_kernel_node(k, c[0], c[1]);
  if (s.node < 0) {
    s.step.status = StepStatus::no_touchdown;
    return s;
  }
  s.alpha_td = k.alpha_td[s.node];
  // An angle every kernel corner of the apex's cell keeps: by continuity of the apex map the best guess for a
  // state between nodes, where the nearest node's own angle can sit at the edge of what its neighbours allow.
  const CellCode here = k.grid.cell(c[0], c[1]);
  const size_t A = k.angles.size();
  if (here >= 0 && A > 0) {
    std::array<int, 4> corners{};
    const int n = k.grid.corners(here, corners);
    std::vector<uint8_t> common(A, 1);
    int used = 0;
    for (int q = 0; q < n; ++q) {
      if (!k.kernel[corners[q]]) continue;
      ++used;
      for (size_t a = 0; a < A; ++a) common[a] &= k.viable[corners[q] * A + a];
    }
    int best = -1, best_margin = -1;
    for (size_t a = 0; a < A && used > 0; ++a) {
      if (!common[a]) continue;
      int left = 0, right = 0;
      while (static_cast<int>(a) - left - 1 >= 0 && common[a - left - 1]) ++left;
      while (a + right + 1 < A && common[a + right + 1]) ++right;
      if (std::min(left, right) > best_margin) best_margin = std::min(left, right), best = static_cast<int>(a);
    }
    if (best >= 0) s.alpha_td = k.angles[best];
  }
  const Params& p = k.params;
  int best_depth = -1;
  bool have_ok = false;
  for (const auto& m : k.controls) {
    const StepResult r = apex_step(p, xdot, y - dh, s.alpha_td, ActuatorProfile::step(k.motion, m[0], m[1], p.v_max, p.a_max), k.step);
    const bool ok = r.status == StepStatus::ok && !(k.spring_limit && r.bottomed_out) && (k.allow_reversal || r.xdot > 0);
    if (!ok) {
      if (!have_ok && s.step.status == StepStatus::ok) s.step = r, s.t0 = m[0], s.A = m[1];  // the first failure's reason
      continue;
    }
    const auto nc = coords_of(p, k.coords, r.xdot, r.y);
    const CellCode cell = k.grid.cell(nc[0], nc[1]);
    int depth = 0;
    if (cell >= 0) {
      std::array<int, 4> nodes{};
      const int n = k.grid.corners(cell, nodes);
      depth = std::numeric_limits<int>::max();
      for (int q = 0; q < n; ++q) depth = std::min(depth, k.depth[nodes[q]]);
    }
    if (depth > 0) ++s.candidates;
    if (!have_ok || depth > best_depth) {
      have_ok = true;
      best_depth = depth;
      s.step = r;
      s.t0 = m[0];
      s.A = m[1];
    }
  }
  if (have_ok && s.step.status == StepStatus::ok && !(k.spring_limit && s.step.bottomed_out)) s.in_kernel = best_depth > 0;
  if (!have_ok && s.step.status == StepStatus::ok) s.step.status = StepStatus::fell;  // every motion failed a limit
  return s;
}

std::string to_string(PolicyRunStatus s) {
  switch (s) {
    case PolicyRunStatus::completed: return "completed";
    case PolicyRunStatus::left_kernel: return "left_kernel";
    case PolicyRunStatus::step_failed: return "step_failed";
  }
  return "unknown";
}

PolicyRun run_policy(const KernelPolicy& k, const PolicyRunOptions& o) {
  PolicyRun run;
  {
    const auto c = coords_of(k.params, k.coords, o.xdot, o.y);
    std::vector<uint8_t> K = k.kernel;
    const CellCode cell = k.grid.cell(c[0], c[1]);
    run.start_in_kernel = inside(k.grid, cell, K, Rule::conservative);
  }
  std::mt19937_64 gen(o.seed);
  // Uniform in [-D, D]: 53 random bits, so that a seed gives the same terrain everywhere.
  auto uniform_dh = [&] { return o.terrain * (2.0 * (static_cast<double>(gen() >> 11) * (1.0 / 9007199254740992.0)) - 1.0); };
  double xdot = o.xdot, y = o.y, ground = 0;
  for (int h = 1; h <= o.steps; ++h) {
    PolicyHop hop;
    hop.hop = h;
    hop.dh = uniform_dh();
    hop.ground = ground + hop.dh;
    hop.xdot_in = xdot;
    hop.y_in = y;
    const PolicyStep s = policy_step(k, xdot, y, hop.dh);
    hop.alpha_td = s.alpha_td;
    hop.t0 = s.t0;
    hop.A = s.A;
    const bool ok = s.node >= 0 && s.step.status == StepStatus::ok && !(k.spring_limit && s.step.bottomed_out) &&
                    (k.allow_reversal || s.step.xdot > 0);
    hop.status = ok ? StepStatus::ok : (s.step.status == StepStatus::ok ? StepStatus::fell : s.step.status);
    hop.xdot_out = s.step.xdot;
    hop.y_out = s.step.y;
    hop.in_kernel = s.in_kernel;
    run.hops.push_back(hop);
    report(o.progress, "hops", h, o.steps);
    if (!ok) {
      run.status = PolicyRunStatus::step_failed;
      return run;
    }
    ++run.hops_completed;
    if (!s.in_kernel) ++run.left_kernel;
    ground = hop.ground;
    xdot = s.step.xdot;
    y = s.step.y;
  }
  run.status = run.left_kernel > 0 ? PolicyRunStatus::left_kernel : PolicyRunStatus::completed;
  return run;
}

nlohmann::json to_json(const PolicyRun& r) {
  return {{"status", to_string(r.status)},
          {"start_in_kernel", r.start_in_kernel},
          {"hops_completed", r.hops_completed},
          {"hops_left_kernel", r.left_kernel}};
}

std::string policy_run_csv(const PolicyRun& r) {
  std::string s = "hop,ground_m,dh_m,apex_in_xdot_mps,apex_in_y_m,alpha_td_deg,t0_s,A_m,status,apex_xdot_mps,apex_y_m,in_kernel\n";
  char row[320];
  for (const PolicyHop& h : r.hops) {
    const bool ok = h.status == StepStatus::ok;
    std::snprintf(row, sizeof row, "%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s,", h.hop, h.ground, h.dh, h.xdot_in, h.y_in,
                  h.alpha_td * 180 / M_PI, h.t0, h.A, to_string(h.status).c_str());
    s += row;
    if (ok) {
      std::snprintf(row, sizeof row, "%.9g,%.9g", h.xdot_out, h.y_out);
      s += row;
    } else {
      s += ",";
    }
    s += std::string(",") + (h.in_kernel ? "1" : "0") + "\n";
  }
  return s;
}

PolicyCheck check_policy(const KernelPolicy& k, int factor, int workers) {
  PolicyCheck c;
  c.factor = factor;
  c.dh = k.terrain > 0 && k.terrain_grid > 1 ? linspace(-k.terrain, k.terrain, (k.terrain_grid - 1) * factor + 1)
                                             : std::vector<double>{0.0};
  const int N = k.grid.nodes(), A = static_cast<int>(k.angles.size());
  std::vector<int> nodes;
  for (int i = 0; i < N; ++i)
    if (k.kernel[i]) nodes.push_back(i);
  c.alpha_td.assign(N, NAN);
  std::vector<long> maps(nodes.size(), 0);
  std::vector<ActuatorProfile> profiles;
  for (const auto& m : k.controls) profiles.push_back(ActuatorProfile::step(k.motion, m[0], m[1], k.params.v_max, k.params.a_max));
  parallel::run_on_threads(static_cast<int>(nodes.size()), workers, [&](int t) {
    const int i = nodes[t];
    const auto apex = apex_of(k.params, k.coords, k.grid.value(i, 0), k.grid.value(i, 1));
    auto holds = [&](double alpha) {
      for (double dh : c.dh) {
        bool found = false;
        for (size_t m = 0; m < profiles.size() && !found; ++m) {
          ++maps[t];
          const StepResult r = apex_step(k.params, apex[0], apex[1] - dh, alpha, profiles[m], k.step);
          if (r.status != StepStatus::ok || (k.spring_limit && r.bottomed_out) || (!k.allow_reversal && !(r.xdot > 0)))
            continue;
          const auto nc = coords_of(k.params, k.coords, r.xdot, r.y);
          found = inside(k.grid, k.grid.cell(nc[0], nc[1]), k.kernel, Rule::conservative);
        }
        if (!found) return false;
      }
      return true;
    };
    // The policy angle, then the node's other viable angles from the middle of their runs outwards.
    std::vector<std::pair<int, double>> order;  // (-margin, angle)
    for (int a = 0; a < A; ++a) {
      if (!k.viable[static_cast<size_t>(i) * A + a] || k.angles[a] == k.alpha_td[i]) continue;
      int left = 0, right = 0;
      while (a - left - 1 >= 0 && k.viable[static_cast<size_t>(i) * A + a - left - 1]) ++left;
      while (a + right + 1 < A && k.viable[static_cast<size_t>(i) * A + a + right + 1]) ++right;
      order.push_back({-std::min(left, right), k.angles[a]});
    }
    std::stable_sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    if (std::isfinite(k.alpha_td[i])) order.insert(order.begin(), {0, k.alpha_td[i]});
    for (const auto& [margin, alpha] : order)
      if (holds(alpha)) {
        c.alpha_td[i] = alpha;
        return;
      }
  }, {});
  for (size_t t = 0; t < nodes.size(); ++t) {
    if (std::isnan(c.alpha_td[nodes[t]])) c.failing.push_back(nodes[t]);
    c.transitions += maps[t];
  }
  return c;
}

}  // namespace seahop::viability

// Reading and checking a sweep spec, and expanding it into designs. Every message names the spec file and
// the line of the offending key (yaml-cpp marks), and everything is checked before the first design runs.
#include <cmath>
#include <map>
#include <set>

#include <yaml-cpp/yaml.h>

#include "seahop/models/config.h"
#include "seahop/base/errors.h"
#include "seahop/base/input_file.h"
#include "seahop/base/validate.h"
#include "seahop/base/yaml_strict.h"
#include "seahop/sweep/sweep.h"

namespace seahop {
namespace {

const char* const kTopKeys[] = {"preset", "config", "set", "apex", "alpha_td", "vary", "combine", "metrics", "options"};
const char* const kDesignKeys[] = {"apex_xdot", "apex_y", "alpha_td"};

struct Reader {
  std::string file;
  std::string at(const YAML::Node& n, const std::string& key) const {
    return file + ":" + std::to_string(n.Mark().line + 1) + ": " + key;
  }
  std::string scalar(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) throw InputError(at(n, key) + ": expected a single value");
    return n.Scalar();
  }
  double number(const YAML::Node& n, const std::string& key) const {
    return parse_number(scalar(n, key), at(n, key));
  }
};

// Scalars become numbers where they read as one (sweep.json, the journal's identity), else strings.
nlohmann::json to_json_any(const YAML::Node& n) {
  if (n.IsScalar()) {
    try {
      return parse_number(n.Scalar(), "");
    } catch (const InputError&) {
      return n.Scalar();
    }
  }
  if (n.IsSequence()) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& e : n) a.push_back(to_json_any(e));
    return a;
  }
  if (n.IsMap()) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& kv : n) o[kv.first.Scalar()] = to_json_any(kv.second);
    return o;
  }
  return nullptr;
}

// Metric options: scalars stay text (each metric parses them as its command parses the option), lists of
// scalars become arrays.
nlohmann::json options_json(const Reader& r, const YAML::Node& n, const std::string& key) {
  if (n.IsScalar()) return n.Scalar();
  if (n.IsSequence()) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& e : n) a.push_back(r.scalar(e, key));
    return a;
  }
  throw InputError(r.at(n, key) + ": expected a value or a list of values");
}

SweepAxis read_axis(const Reader& r, const std::string& key, const YAML::Node& v) {
  SweepAxis a;
  a.key = key;
  a.line = v.Mark().line + 1;
  const std::string where = "vary." + key;
  if (v.IsSequence()) {
    for (const auto& e : v) a.values.push_back(r.number(e, where));
    if (a.values.empty()) throw InputError(r.at(v, where) + ": empty list: expected at least one value");
    return a;
  }
  if (!v.IsMap()) throw InputError(r.at(v, where) + ": expected a list [v, ...] or {from: A, to: B, steps: N}");
  for (const auto& kv : v) {
    const std::string k = kv.first.Scalar();
    if (k != "from" && k != "to" && k != "steps" && k != "scale")
      throw InputError(r.at(kv.first, where + "." + k) + ": unknown key (expected from, to, steps, scale)");
  }
  for (const char* k : {"from", "to", "steps"})
    if (!v[k]) throw InputError(r.at(v, where) + ": missing '" + k + "' (expected {from: A, to: B, steps: N})");
  const double from = r.number(v["from"], where + ".from"), to = r.number(v["to"], where + ".to");
  const int n = static_cast<int>(parse_count(r.scalar(v["steps"], where + ".steps"), r.at(v["steps"], where + ".steps"), 1, 1000000));
  std::string scale = "linear";
  if (v["scale"]) scale = r.scalar(v["scale"], where + ".scale");
  if (scale != "linear" && scale != "log")
    throw InputError(r.at(v["scale"], where + ".scale") + ": '" + scale + "': expected linear or log");
  if (n > 1 && from == to) throw InputError(r.at(v, where) + ": empty range: from = to with " + std::to_string(n) + " steps");
  a.log_scale = scale == "log";
  if (a.log_scale && !(from > 0 && to > 0))
    throw InputError(r.at(v, where) + ": scale log needs from > 0 and to > 0");
  for (int i = 0; i < n; ++i) {
    const double s = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
    a.values.push_back(a.log_scale ? std::exp(std::log(from) + (std::log(to) - std::log(from)) * s) : from + (to - from) * s);
  }
  if (n > 1) a.values.back() = to;  // exactly the end the user wrote
  return a;
}

std::string design_label(const SweepSpec& s, const SweepDesign& d) {
  std::string out = "design " + std::to_string(d.index) + " (";
  for (size_t i = 0; i < s.axes.size(); ++i) out += (i ? ", " : "") + s.axes[i].key + " = " + shortest_number(d.values[i]);
  return out + ")";
}

// The values of design `index`: product (the first key slowest) or zip.
std::vector<double> design_values(const SweepSpec& s, long index) {
  std::vector<double> v(s.axes.size());
  if (s.zip) {
    for (size_t i = 0; i < s.axes.size(); ++i) v[i] = s.axes[i].values[index];
    return v;
  }
  for (size_t i = s.axes.size(); i-- > 0;) {
    const long n = static_cast<long>(s.axes[i].values.size());
    v[i] = s.axes[i].values[index % n];
    index /= n;
  }
  return v;
}

}  // namespace

std::vector<SweepDesign> sweep_designs(const SweepSpec& s) {
  long n = s.axes.empty() ? 1 : (s.zip ? static_cast<long>(s.axes[0].values.size()) : 1);
  if (!s.zip)
    for (const auto& a : s.axes) n *= static_cast<long>(a.values.size());
  std::vector<SweepDesign> out;
  out.reserve(n);
  for (long i = 0; i < n; ++i) {
    SweepDesign d;
    d.index = static_cast<int>(i);
    d.values = design_values(s, i);
    d.p = s.base;
    d.xdot = s.apex_xdot;
    d.y = s.apex_y;
    d.alpha_neutral = s.alpha_neutral;
    d.alpha_td_deg = s.alpha_td_deg;
    // Parameters first, precompression after them (it is relative to L0 - L_f), then the apex keys.
    for (int pass = 0; pass < 2; ++pass)
      for (size_t k = 0; k < s.axes.size(); ++k) {
        const std::string& key = s.axes[k].key;
        const bool is_param = key != "apex_xdot" && key != "apex_y" && key != "alpha_td";
        if (!is_param || (key == "precompression") != (pass == 1)) continue;
        try {  // set_param checks the key's range: name the design it belongs to
          set_param(d.p, key, d.values[k]);
        } catch (const InputError& e) {
          throw InputError(design_label(s, d) + ": parameters: " + e.what());
        }
      }
    for (size_t k = 0; k < s.axes.size(); ++k) {
      if (s.axes[k].key == "apex_xdot") d.xdot = d.values[k];
      if (s.axes[k].key == "apex_y") d.y = d.values[k];
      if (s.axes[k].key == "alpha_td") {
        d.alpha_neutral = false;
        d.alpha_td_deg = check_touchdown_deg(d.values[k], design_label(s, d) + ": alpha_td");
      }
    }
    out.push_back(std::move(d));
  }
  return out;
}

SweepSpec load_sweep_spec(const std::string& path) {
  Reader r{path};
  // The one reader of input files and strict YAML (base): a folder, a FIFO or an unreadable file is named,
  // and a key given twice at any level (`vary: {k: [1000], k: [2000]}`) is an error, not the last one wins.
  const YAML::Node root = load_yaml_strict(read_input_file(path, "sweep spec", limits::kMaxYamlBytes), printable(path, 200));
  if (!root.IsMap()) throw InputError(path + ": expected a mapping (preset, apex, vary, metrics, ...)");
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (std::find(std::begin(kTopKeys), std::end(kTopKeys), k) == std::end(kTopKeys))
      throw InputError(r.at(kv.first, k) +
                       ": unknown key (expected preset, config, set, apex, alpha_td, vary, combine, metrics, options)");
  }
  SweepSpec s;
  s.file = path;
  s.source = to_json_any(root);

  // Parameters: preset -> config (relative to the spec's folder) -> set.
  std::string preset_name = "initial";
  if (root["preset"]) {
    preset_name = r.scalar(root["preset"], "preset");
    try {
      s.base = preset(preset_name);
    } catch (const InputError& e) {
      throw InputError(r.at(root["preset"], "preset") + ": " + e.what());
    }
  } else {
    s.base = preset(preset_name);
  }
  if (root["config"]) {
    std::string cfg = r.scalar(root["config"], "config");
    const auto slash = path.rfind('/');
    if (!cfg.empty() && cfg[0] != '/' && slash != std::string::npos) cfg = path.substr(0, slash + 1) + cfg;
    s.base = load_config(cfg, s.base);
  }
  if (const YAML::Node set = root["set"]) {
    if (!set.IsMap()) throw InputError(r.at(set, "set") + ": expected a mapping {key: value}");
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& kv : set) {
        const std::string k = kv.first.Scalar();
        if ((k == "precompression") != (pass == 1)) continue;
        const double v = r.number(kv.second, "set." + k);
        try {
          set_param(s.base, k, v);
        } catch (const InputError& e) {
          throw InputError(r.at(kv.first, "set." + k) + ": " + e.what());
        }
      }
  }
  try {
    validate(s.base, "parameters");
  } catch (const InputError& e) {
    const char* last = root["set"] ? "set" : root["config"] ? "config" : "preset";  // what made them
    throw InputError((root[last] ? r.at(root[last], last) : path + ": preset") + ": " + e.what());
  }

  if (const YAML::Node a = root["apex"]) {
    if (!a.IsSequence() || a.size() != 2) throw InputError(r.at(a, "apex") + ": expected [XDOT_MPS, Y_M]");
    s.apex_xdot = r.number(a[0], "apex");
    s.apex_y = r.number(a[1], "apex");
    if (!(s.apex_y > 0)) throw InputError(r.at(a, "apex") + ": expected an apex height > 0");
  }
  if (const YAML::Node a = root["alpha_td"]) {
    const std::string v = r.scalar(a, "alpha_td");
    s.alpha_neutral = v == "neutral";
    if (!s.alpha_neutral) {
      s.alpha_td_deg = parse_number(v, r.at(a, "alpha_td") + " (degrees or 'neutral')");
      check_touchdown_deg(s.alpha_td_deg, r.at(a, "alpha_td"));
    }
  }

  const YAML::Node vary = root["vary"];
  if (!vary || !vary.IsMap() || vary.size() == 0)
    throw InputError((vary ? r.at(vary, "vary") : path + ": vary") + ": expected a mapping of keys to values (at least one)");
  for (const auto& kv : vary) {
    const std::string k = kv.first.Scalar();
    const auto& pk = param_keys();
    if (std::find(pk.begin(), pk.end(), k) == pk.end() &&
        std::find(std::begin(kDesignKeys), std::end(kDesignKeys), k) == std::end(kDesignKeys)) {
      std::string list;
      for (const auto& n : pk) list += n + " ";
      throw InputError(r.at(kv.first, "vary." + k) + ": unknown key (expected a parameter: " + list +
                       "or apex_xdot, apex_y, alpha_td)");
    }
    s.axes.push_back(read_axis(r, k, kv.second));
  }
  if (const YAML::Node c = root["combine"]) {
    const std::string v = r.scalar(c, "combine");
    if (v != "product" && v != "zip") throw InputError(r.at(c, "combine") + ": '" + v + "': expected product or zip");
    s.zip = v == "zip";
    if (s.zip)
      for (const auto& a : s.axes)
        if (a.values.size() != s.axes[0].values.size())
          throw InputError(r.at(c, "combine") + ": zip needs lists of one length: vary." + s.axes[0].key + " has " +
                           std::to_string(s.axes[0].values.size()) + " values, vary." + a.key + " has " +
                           std::to_string(a.values.size()));
  }
  if (!s.zip) {
    double n = 1;
    for (const auto& a : s.axes) n *= a.values.size();
    if (n > 1e7) throw InputError(r.at(vary, "vary") + ": " + std::to_string(static_cast<long>(n)) + " designs: at most 1e7");
  }

  const YAML::Node metrics = root["metrics"];
  if (!metrics || !metrics.IsSequence() || metrics.size() == 0)
    throw InputError((metrics ? r.at(metrics, "metrics") : path + ": metrics") + ": expected a list of metric names (at least one)");
  const YAML::Node options = root["options"];
  if (options && !options.IsMap()) throw InputError(r.at(options, "options") + ": expected a mapping {METRIC: {option: value}}");
  std::set<std::string> names;
  for (const auto& m : metrics) {
    const std::string name = r.scalar(m, "metrics");
    if (!names.insert(name).second) throw InputError(r.at(m, "metrics") + ": '" + name + "' listed twice");
    nlohmann::json opts = nlohmann::json::object();
    std::map<std::string, std::string> places;
    std::string base_place = r.at(m, "metrics");
    if (options && options[name]) {
      const YAML::Node o = options[name];
      base_place = r.at(o, "options." + name);
      if (!o.IsMap()) throw InputError(base_place + ": expected a mapping {option: value}");
      for (const auto& kv : o) {
        const std::string k = kv.first.Scalar();
        places[k] = r.at(kv.first, "options." + name + "." + k);
        opts[k] = options_json(r, kv.second, "options." + name + "." + k);
      }
    }
    const std::string item_place = r.at(m, "metrics");
    auto where = [places, base_place, item_place](const std::string& k) {
      if (k.empty()) return item_place;
      const auto it = places.find(k);
      return it != places.end() ? it->second : base_place + "." + k;
    };
    s.metrics.push_back(make_sweep_metric(name, opts, where));
  }
  if (options)
    for (const auto& kv : options)
      if (!names.count(kv.first.Scalar()))
        throw InputError(r.at(kv.first, "options." + kv.first.Scalar()) + ": options for a metric not in metrics");

  // Every design's parameters and options, before any work. The message points at the varied key it names
  // (else the first one).
  auto line_for = [&](const std::string& msg) {
    for (const SweepAxis& a : s.axes)
      if (msg.find("'" + a.key + "'") != std::string::npos || msg.rfind(a.key + ":", 0) == 0) return a.line;
    return s.axes.front().line;
  };
  std::vector<SweepDesign> designs;
  try {
    designs = sweep_designs(s);
  } catch (const InputError& e) {
    throw InputError(path + ":" + std::to_string(line_for(e.what())) + ": vary: " + e.what());
  }
  for (const SweepDesign& d : designs) {
    try {
      validate(d.p, "parameters");
      if (!(d.y > 0)) throw InputError("apex_y: expected an apex height > 0");
      if (!d.alpha_neutral && !(d.alpha_td_deg > 0 && d.alpha_td_deg < 180))
        throw InputError("alpha_td: expected degrees in (0, 180)");
    } catch (const InputError& e) {
      throw InputError(path + ":" + std::to_string(line_for(e.what())) + ": vary: " + design_label(s, d) + ": " + e.what());
    }
    for (const auto& m : s.metrics) m->check(d);
  }
  return s;
}

}  // namespace seahop

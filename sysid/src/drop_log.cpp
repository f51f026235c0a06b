#include "seahop/sysid/drop_log.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "seahop/base/input_file.h"
#include "seahop/base/errors.h"
#include "seahop/base/validate.h"
#include "seahop/base/yaml_strict.h"

namespace seahop::sysid {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(trim(item));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// The manifest's optional `columns: {QUANTITY: HEADER}` and `units: {QUANTITY: UNIT}` for t, body_height,
// leg_compression.
LogColumns manifest_columns(const YAML::Node& root, const std::string& path) {
  LogColumns c;
  const char* quantity[3] = {"t", "body_height", "leg_compression"};
  auto line_of = [](const YAML::Node& n) { return std::to_string(n.Mark().line + 1); };
  auto index_of = [&](const YAML::Node& key, const char* block) {
    const std::string k = key.as<std::string>();
    for (int r = 0; r < 3; ++r)
      if (k == quantity[r]) return r;
    throw InputError(path + ":" + line_of(key) + ": " + block + ": unknown quantity '" + k +
                     "' (expected t, body_height, leg_compression)");
  };
  for (const char* block : {"columns", "units"}) {
    const YAML::Node n = root[block];
    if (!n) continue;
    if (!n.IsMap())
      throw InputError(path + ":" + line_of(n) + ": key '" + block + "': expected a mapping, e.g. " +
                       (std::string(block) == "columns" ? "{t: time, body_height: z_mm}" : "{body_height: mm}"));
    for (const auto& kv : n) {
      const int r = index_of(kv.first, block);
      const std::string v = kv.second.IsScalar() ? kv.second.Scalar() : "";
      const std::string where = path + ":" + line_of(kv.first) + ": " + block + "." + quantity[r];
      if (std::string(block) == "columns") {
        if (v.empty()) throw InputError(where + ": expected the CSV column header");
        c.name[r] = v;
      } else if (r == 0) {
        if (v == "s") c.scale[0] = 1;
        else if (v == "ms") c.scale[0] = 1e-3;
        else if (v == "us") c.scale[0] = 1e-6;
        else throw InputError(where + ": unit '" + v + "': expected s, ms or us");
      } else {
        if (v == "m") c.scale[r] = 1;
        else if (v == "mm") c.scale[r] = 1e-3;
        else if (v == "um") c.scale[r] = 1e-6;
        else throw InputError(where + ": unit '" + v + "': expected m, mm or um");
      }
    }
  }
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      if (c.name[a] == c.name[b])
        throw InputError(path + ": columns: " + quantity[a] + " and " + quantity[b] + " both read column '" +
                         c.name[a] + "'");
  return c;
}

}  // namespace

DropLog read_drop_log(const std::string& path, const LogColumns& columns) {
  return parse_drop_log(read_input_file(path, "drop log"), path, columns);
}

DropLog parse_drop_log(const std::string& text, const std::string& source, const LogColumns& columns) {
  const std::string path = printable(source, 200);
  std::istringstream in(strip_utf8_bom(text));
  DropLog log;
  log.file = source;
  std::string line;
  size_t lineno = 0;
  // Header: the first non-empty line.
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineno;
    if (!trim(line).empty()) {
      header = split_csv(line);
      break;
    }
  }
  if (header.empty()) throw InputError(path + ": empty file: expected a header line 't,body_height,leg_compression'");
  const std::string required[3] = {columns.name[0], columns.name[1], columns.name[2]};
  int col[3] = {-1, -1, -1};
  for (int r = 0; r < 3; ++r)
    for (size_t c = 0; c < header.size(); ++c)
      if (header[c] == required[r]) {
        if (col[r] >= 0)
          throw InputError(path + ":" + std::to_string(lineno) + ": column '" + required[r] + "' appears twice");
        col[r] = int(c);
      }
  for (int r = 0; r < 3; ++r)
    if (col[r] < 0)
      throw InputError(path + ":" + std::to_string(lineno) + ": missing column '" + required[r] + "' (expected a header with " +
                       required[0] + ", " + required[1] + ", " + required[2] +
                       "; the manifest's `columns:` maps other names, e.g. columns: {t: time})");
  const size_t header_line = lineno;
  while (std::getline(in, line)) {
    ++lineno;
    if (trim(line).empty()) continue;
    const std::vector<std::string> f = split_csv(line);
    const std::string where = path + ":" + std::to_string(lineno);
    if (f.size() != header.size())
      throw InputError(where + ": expected " + std::to_string(header.size()) + " comma-separated fields (as in the header), got " +
                       std::to_string(f.size()));
    // Cells in the rig's range: a log that says 2147483648 m holds a sensor glitch, not a drop.
    static const Range cell_range[3] = {{-1e6, 1e6, "s"}, {-10.0, 10.0, "m"}, {-1.0, 1.0, "m"}};
    double v[3];
    for (int r = 0; r < 3; ++r)
      v[r] = check_range(columns.scale[r] * parse_number(f[size_t(col[r])], where + ": column '" + required[r] + "'"),
                         where + ": column '" + required[r] + "'", cell_range[r]);
    if (log.size() >= size_t(limits::kMaxLogSamples))
      throw InputError(where + ": more than " + std::to_string(limits::kMaxLogSamples) + " samples in one log");
    if (!log.t.empty()) {
      if (v[0] == log.t.back())
        throw InputError(where + ": duplicate time t = " + fmt(v[0]) + " s (expected strictly increasing time)");
      if (v[0] < log.t.back())
        throw InputError(where + ": time goes backwards, t = " + fmt(v[0]) + " s after " + fmt(log.t.back()) +
                         " s (expected strictly increasing time)");
    }
    log.t.push_back(v[0]);
    log.body_height.push_back(v[1]);
    log.leg_compression.push_back(v[2]);
  }
  if (log.size() < kMinLogSamples)
    throw InputError(path + ":" + std::to_string(header_line) + ": only " + std::to_string(log.size()) +
                     " samples: expected at least " + std::to_string(kMinLogSamples));
  return log;
}

std::vector<DropLog> read_manifest(const std::string& path) {
  return parse_manifest(read_input_file(path, "manifest", limits::kMaxYamlBytes), path);
}

std::vector<DropLog> parse_manifest(const std::string& text, const std::string& source) {
  const std::string path = printable(source, 200);
  const YAML::Node root = load_yaml_strict(text, path);
  auto line_of = [](const YAML::Node& n) { return yaml_line(n); };
  if (!root.IsMap() || !root["logs"])
    throw InputError(path + ": expected a mapping with key 'logs: [{file: NAME.csv, added_mass: KG}, ...]'");
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();  // load_yaml_strict: plain scalar keys
    if (key != "logs" && key != "columns" && key != "units")
      throw InputError(path + ":" + line_of(kv.first) + ": unknown key '" + printable(key) +
                       "' (expected 'logs', and optionally 'columns' and 'units')");
  }
  const LogColumns columns = manifest_columns(root, path);
  const YAML::Node list = root["logs"];
  if (!list.IsSequence() || list.size() == 0)
    throw InputError(path + ":" + line_of(list) + ": key 'logs': expected a non-empty list of {file, added_mass}");
  const std::filesystem::path base = std::filesystem::path(source).parent_path();
  std::vector<DropLog> logs;
  std::set<std::string> seen;
  for (const auto& entry : list) {
    const std::string where = path + ":" + line_of(entry);
    if (!entry.IsMap()) throw InputError(where + ": expected an entry {file: NAME.csv, added_mass: KG}");
    std::string file;
    double added = 0;
    bool has_file = false, has_mass = false;
    for (const auto& kv : entry) {
      const std::string key = kv.first.Scalar();
      const std::string kwhere = path + ":" + line_of(kv.first) + ": key '" + printable(key) + "'";
      if (!kv.second.IsScalar()) throw InputError(kwhere + ": expected a scalar");
      if (key == "file") {
        file = kv.second.Scalar();
        has_file = !file.empty();
      } else if (key == "added_mass") {
        added = parse_in_range(kv.second.Scalar(), kwhere, {0.0, 1e4, "kg"});
        has_mass = true;
      } else {
        throw InputError(kwhere + ": unknown key (expected 'file' and 'added_mass')");
      }
    }
    if (!has_file) throw InputError(where + ": missing key 'file' (expected the log's CSV path)");
    if (!has_mass) throw InputError(where + ": log '" + file + "': missing key 'added_mass' [kg]");
    const std::filesystem::path full = std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : base / file;
    std::error_code ec;
    const std::string problem = input_file_problem(full.string());  // a folder or a FIFO says so, not "no such file"
    if (!problem.empty())
      throw InputError(where + ": log '" + printable(file, 200) + "': " + printable(full.string(), 200) + ": " + problem);
    // The same file under two names (drop_00.csv, ./drop_00.csv, a symlink) would count its data twice.
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(full, ec);
    if (!seen.insert(ec ? full.lexically_normal().string() : canonical.string()).second)
      throw InputError(where + ": log '" + printable(file, 200) + "' is listed twice (the same file as an earlier entry)");
    DropLog log = read_drop_log(full.string(), columns);
    log.file = file;  // as the manifest names it (results refer to it so)
    log.added_mass = added;
    logs.push_back(std::move(log));
  }
  return logs;
}

std::string drop_log_csv(const DropLog& log) {
  std::string s = "t,body_height,leg_compression\n";
  for (size_t j = 0; j < log.size(); ++j)
    s += fmt(log.t[j]) + "," + fmt(log.body_height[j]) + "," + fmt(log.leg_compression[j]) + "\n";
  return s;
}

std::string manifest_yaml(const std::vector<DropLog>& logs) {
  std::string s = "# Drop-test manifest: paths relative to this file, added_mass in kg over the base.\nlogs:\n";
  for (const auto& l : logs) s += "  - {file: " + l.file + ", added_mass: " + fmt(l.added_mass) + "}\n";
  return s;
}

}  // namespace seahop::sysid

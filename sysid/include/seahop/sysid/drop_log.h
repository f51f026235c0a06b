#pragma once
// Drop-test logs (paper Sec. V): one CSV per drop and a YAML manifest listing them with their added mass.
//
// CSV: a header line naming the columns; `t` [s], `body_height` [m] and `leg_compression` [m] are required
// (any order), extra columns are ignored. Time must rise strictly; every value must be a finite number.
// Manifest: `logs: [{file: drop_00.csv, added_mass: 0.0}, ...]` (flow or block style), paths relative to
// the manifest, added_mass [kg] >= 0 over the base configuration; optional `columns: {t: time, body_height:
// z_mm, leg_compression: x_mm}` (the CSV header of each quantity) and `units: {t: ms, body_height: mm,
// leg_compression: mm}` (s|ms|us and m|mm|um) for logs written by other tools.
// Every reader throws seahop::InputError naming the file and line and what was expected: a fit never runs
// on silently dropped data.
#include <string>
#include <vector>

namespace seahop::sysid {

// Fewer samples than this cannot pin a release time, an offset and a trajectory.
constexpr size_t kMinLogSamples = 10;

struct DropLog {
  std::string file;       // as named in the manifest (or the path read)
  double added_mass = 0;  // [kg]
  std::vector<double> t;                // [s], strictly increasing
  std::vector<double> body_height;      // [m], encoder frame (unknown offset per log)
  std::vector<double> leg_compression;  // [m], spring compression from its stop
  size_t size() const { return t.size(); }
};

// How a log's CSV names and scales the three quantities (the manifest's `columns:` and `units:`): the column
// header of each quantity and the factor from its unit to SI (m or s). The default reads t, body_height and
// leg_compression in s and m.
struct LogColumns {
  std::string name[3] = {"t", "body_height", "leg_compression"};
  double scale[3] = {1.0, 1.0, 1.0};
};

DropLog read_drop_log(const std::string& path, const LogColumns& columns = {});
// Reads the manifest and every log it lists.
std::vector<DropLog> read_manifest(const std::string& path);
// The same from text already read (`source` names it in messages; the manifest's log paths are relative
// to its folder). For tests and the fuzz targets.
DropLog parse_drop_log(const std::string& text, const std::string& source, const LogColumns& columns = {});
std::vector<DropLog> parse_manifest(const std::string& text, const std::string& source);

// CSV text of a log (header t,body_height,leg_compression; %.9g) and a manifest's YAML text.
std::string drop_log_csv(const DropLog& log);
std::string manifest_yaml(const std::vector<DropLog>& logs);

}  // namespace seahop::sysid

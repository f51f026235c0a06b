#include "seahop/deadbeat/terrain.h"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "seahop/base/input_file.h"
#include "seahop/base/errors.h"
#include "seahop/base/validate.h"

namespace seahop {
std::vector<double> read_terrain_csv(const std::string& path) {
  return parse_terrain_csv(read_input_file(path, "terrain file"), path);
}

std::vector<double> parse_terrain_csv(const std::string& text, const std::string& source) {
  const std::string path = printable(source, 200);
  std::istringstream in(strip_utf8_bom(text));
  std::vector<double> h;
  std::string line;
  int n = 0;
  bool header_allowed = true;
  while (std::getline(in, line)) {
    ++n;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(n) + ": ";
    if (header_allowed && s == "height_m") {
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (s.find(',') != std::string::npos)
      throw InputError(where + "expected one foothold height per line (column height_m), got '" + printable(s) + "'");
    if (h.size() >= 1000000) throw InputError(where + "more than 1000000 foothold heights");
    h.push_back(parse_in_range(s, where + "foothold height", ranges::terrain_height));
  }
  if (h.empty()) throw InputError(path + ": no foothold heights (expected one number per line, header height_m)");
  return h;
}

std::vector<double> random_terrain(int n, double sigma, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  auto uniform = [&] { return (static_cast<double>(gen() >> 11) + 0.5) * (1.0 / 9007199254740992.0); };
  std::vector<double> h;
  double z = 0;
  while (static_cast<int>(h.size()) < n) {
    const double u1 = uniform(), u2 = uniform();
    const double r = std::sqrt(-2 * std::log(u1));
    for (double g : {r * std::cos(2 * M_PI * u2), r * std::sin(2 * M_PI * u2)}) {
      if (static_cast<int>(h.size()) >= n) break;
      z += sigma * g;
      h.push_back(z);
    }
  }
  return h;
}

}  // namespace seahop

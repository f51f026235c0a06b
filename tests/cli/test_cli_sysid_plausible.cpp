// A fit that converges to estimates no parameter file accepts is not `converged` but `implausible`: the
// message names the estimate and the log that disagrees with the others, no fitted.yaml is written (an
// earlier one is removed), and fit.json carries no NaN. Logs: a mislabelled added mass, time in ms.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_run.h"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> files_in(const fs::path& d) {
  std::vector<std::string> n;
  for (const auto& e : fs::directory_iterator(d)) n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}

// The simulated logs of `drops`, as the manifest lists them, with drop_00's added mass replaced.
std::string manifest_with_first_mass(const std::string& drops, const std::string& mass) {
  std::string m = slurp(drops + "/manifest.yaml");
  const std::string from = "{file: drop_00.csv, added_mass: 0}";
  const auto at = m.find(from);
  EXPECT_NE(at, std::string::npos) << m;
  return m.replace(at, from.size(), "{file: drop_00.csv, added_mass: " + mass + "}");
}

// Every log rewritten with its time in ms (the column read as s): ms_NN.csv and ms.yaml beside them.
std::string manifest_in_ms(const std::string& drops) {
  std::string m = slurp(drops + "/manifest.yaml");
  for (int i = 0; i < 4; ++i) {
    const std::string name = "drop_0" + std::to_string(i) + ".csv", ms = "ms_0" + std::to_string(i) + ".csv";
    std::istringstream in(slurp(drops + "/" + name));
    std::ofstream out(drops + "/" + ms);
    std::string line;
    std::getline(in, line);
    out << line << "\n";  // the header
    while (std::getline(in, line)) {
      const auto comma = line.find(',');
      out << std::stod(line.substr(0, comma)) * 1000 << line.substr(comma) << "\n";
    }
    m.replace(m.find(name), name.size(), ms);
  }
  return write_file(drops + "/ms.yaml", m);
}

nlohmann::json fit_json(const std::string& dir) { return nlohmann::json::parse(slurp(dir + "/fit.json")); }

}  // namespace

TEST(CliSysidPlausible, MislabelledAddedMassIsImplausibleAndNamesTheLog) {
  const std::string d = fresh_dir("sysid_plausible");
  ASSERT_EQ(run_seahop("sysid simulate --drops 2 --added-masses 0,1.5 --duration 1.2 --seed 3 --out " + d + "/drops").code, 0);
  // The honest logs: converged, and the fitted.yaml they give is one that --config reads.
  const CliResult good = run_seahop("sysid fit " + d + "/drops/manifest.yaml --out " + d + "/fit");
  ASSERT_EQ(good.code, 0) << good.err;
  EXPECT_EQ(fit_json(d + "/fit")["solver"]["status"], "converged");
  EXPECT_FALSE(fit_json(d + "/fit")["solver"].contains("suspect_log"));
  EXPECT_EQ(run_seahop("apex --config " + d + "/fit/fitted.yaml").code, 0);

  // drop_00 (no added mass) said to carry 15 kg: the fit runs off to M ~ 2e8 kg.
  const std::string bad = write_file(d + "/drops/bad.yaml", manifest_with_first_mass(d + "/drops", "15.0"));
  const CliResult r = run_seahop("sysid fit " + bad + " --out " + d + "/fit");
  EXPECT_EQ(r.code, 0) << r.err;  // a numerical outcome, not bad input
  EXPECT_NE(r.err.find("fitted.yaml not written: fit status implausible"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("parameter 'M' = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("suspect log 'drop_00.csv' (added_mass 15 kg)"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(d + "/fit"), (std::vector<std::string>{"fit.json", "fit.svg"}));  // the earlier one removed
  const std::string text = slurp(d + "/fit/fit.json");
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["solver"]["status"], "implausible");
  EXPECT_EQ(j["solver"]["suspect_log"], "drop_00.csv");
  EXPECT_NE(j["solver"]["message"].get<std::string>().find("drop_00.csv"), std::string::npos);
}

TEST(CliSysidPlausible, TimeInMillisecondsIsImplausibleAndSaysSo) {
  const std::string d = fresh_dir("sysid_plausible_ms");
  ASSERT_EQ(run_seahop("sysid simulate --drops 2 --added-masses 0,1.5 --duration 1.2 --seed 3 --out " + d + "/drops").code, 0);
  const CliResult r = run_seahop("sysid fit " + manifest_in_ms(d + "/drops") + " --out " + d + "/fit");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("fit status implausible"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("parameter 'precompression' = "), std::string::npos) << r.err;
  // Every log alike: none is singled out, and the sample interval of 1 s is pointed at.
  EXPECT_NE(r.err.find("no single log disagrees"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sampled every 1 s: is the time in ms?"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(d + "/fit"), (std::vector<std::string>{"fit.json", "fit.svg"}));
  const nlohmann::json j = fit_json(d + "/fit");
  EXPECT_EQ(j["solver"]["status"], "implausible");
  EXPECT_FALSE(j["solver"].contains("suspect_log"));
}

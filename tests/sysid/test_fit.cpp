// The joint drop fit against known truth: noise-free recovery, sigma calibration on the acceptance
// reference configuration, Huber against spikes, the non-separable single-mass case, autodiff vs numeric.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "seahop/sysid/fit.h"
#include "seahop/sysid/simulate.h"
#include "../support/sanitizer_pass.h"

namespace {

using namespace seahop::sysid;

std::vector<DropLog> logs_of(const std::vector<SimulatedDrop>& drops) {
  std::vector<DropLog> logs;
  for (const auto& d : drops) logs.push_back(d.log);
  return logs;
}

struct Z {
  double z[7];
};
// (estimate - truth) / sigma for k, p, M, c, F_c, omega_n, zeta.
Z z_scores(const FitResult& r, const DropTruth& t) {
  const double w = std::sqrt(t.k / t.mass), zeta = t.damping / (2 * std::sqrt(t.k * t.mass));
  const Estimate* e[7] = {&r.k, &r.precompression, &r.mass, &r.damping, &r.friction, &r.omega_n, &r.zeta};
  const double truth[7] = {t.k, t.precompression, t.mass, t.damping, t.friction, w, zeta};
  Z z;
  for (int i = 0; i < 7; ++i) z.z[i] = (e[i]->value - truth[i]) / e[i]->sigma;
  return z;
}

TEST(Fit, NoiseFreeLogsGiveTheTruthBack) {
  DropTruth truth;
  SimulateOptions o;
  o.drops_per_mass = 4;
  o.noise = 0;
  o.quantization = 0;
  const auto drops = simulate_drops(truth, o);
  const FitResult r = fit_drops(logs_of(drops));
  ASSERT_EQ(r.status, FitStatus::converged) << r.message;
  EXPECT_NEAR(r.k.value / truth.k, 1.0, 1e-7);
  EXPECT_NEAR(r.precompression.value / truth.precompression, 1.0, 1e-7);
  EXPECT_NEAR(r.mass.value / truth.mass, 1.0, 1e-7);
  EXPECT_NEAR(r.damping.value / truth.damping, 1.0, 1e-7);
  EXPECT_NEAR(r.friction.value / truth.friction, 1.0, 1e-6);
  for (size_t i = 0; i < drops.size(); ++i) {
    EXPECT_NEAR(r.logs[i].t_release, drops[i].t_release, 1e-9);
    EXPECT_NEAR(r.logs[i].height_offset, drops[i].height_offset, 1e-9);
    EXPECT_GT(r.logs[i].fit_percent, 99.9999);
  }
}

// The generator and the fitted rounding model agree exactly: logs whose readings are the exact expectation
// of a rounded noisy reading, E[Q(x + n)] = sum_m m Q P(m Q - Q/2 <= x + n < m Q + Q/2) (computed here from
// the normal CDF, independently of the fit's Fourier series), are fitted back to the truth. Any systematic
// mismatch between simulate_drops and the stage-2 model (damping from zeta, friction reversals, release,
// stick, time grid, the rounding series) would show here as an offset, free of noise.
TEST(Fit, ExpectedRoundedReadingsGiveTheTruthBack) {
  DropTruth truth;
  SimulateOptions o;
  o.drops_per_mass = 6;
  o.noise = 0;
  o.quantization = 0;
  const double Q = 15e-6, s = 5e-6;
  auto expected_reading = [&](double v) {
    const long m0 = std::lround(v / Q);
    double e = 0;
    for (long m = m0 - 8; m <= m0 + 8; ++m) {
      const double lo = (double(m) - 0.5) * Q - v, hi = (double(m) + 0.5) * Q - v;
      e += double(m) * Q * 0.5 * (std::erfc(lo / (s * std::sqrt(2.0))) - std::erfc(hi / (s * std::sqrt(2.0))));
    }
    return e;
  };
  auto logs = logs_of(simulate_drops(truth, o));
  for (DropLog& log : logs)
    for (size_t j = 0; j < log.size(); ++j) {
      log.leg_compression[j] = expected_reading(log.leg_compression[j]);
      log.body_height[j] = expected_reading(log.body_height[j]);
    }
  FitOptions fo;
  fo.noise = s;
  fo.quantization = Q;
  fo.compute_covariance = false;
  const FitResult r = fit_drops(logs, fo);
  ASSERT_EQ(r.status, FitStatus::converged) << r.message;
  EXPECT_NEAR(r.k.value / truth.k, 1.0, 1e-9);
  EXPECT_NEAR(r.precompression.value / truth.precompression, 1.0, 1e-9);
  EXPECT_NEAR(r.mass.value / truth.mass, 1.0, 1e-9);
  EXPECT_NEAR(r.damping.value / truth.damping, 1.0, 1e-9);
  EXPECT_NEAR(r.friction.value / truth.friction, 1.0, 1e-9);
  // Without the rounding model the same readings leave offsets of a few 1e-6 (about one sigma of the
  // acceptance data): the test above is sensitive to mismatches of that size.
  fo.quantization = 0;
  const FitResult plain = fit_drops(logs, fo);
  ASSERT_EQ(plain.status, FitStatus::converged) << plain.message;
  EXPECT_GT(std::abs(plain.precompression.value / truth.precompression - 1.0), 1e-6);
}

// The reference configuration (Table V truth, 25 drops at 0 and 1.5 kg, 15 um rounding, 5 um noise)
// over six seeds: sigma(k)/k < 1 %, omega_n within 0.1 rad/s of sqrt(k/M), and the sigmas calibrated: at
// least 90 % of the 42 estimates within 2 sigma of the truth (a Gaussian gives 95.4 %), none beyond 4.
TEST(Fit, AcceptanceConfigurationSigmasCoverTheTruth) {
  SEAHOP_SKIP_IN_SANITIZER_PASS("the same fit over six seeds, a statistical check; the fit runs in the other Fit tests");
  const DropTruth truth;
  int within = 0, total = 0;
  double q_sigma_sum = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SimulateOptions o;
    o.seed = seed;
    const FitResult r = fit_drops(logs_of(simulate_drops(truth, o)));
    ASSERT_EQ(r.status, FitStatus::converged) << r.message;
    ASSERT_EQ(r.covariance_status, CovarianceStatus::ok) << r.message;
    EXPECT_NEAR(r.quantization, 15e-6, 1e-9);
    q_sigma_sum += r.quantization_sigma;
    EXPECT_LT(r.k.sigma / r.k.value, 0.01);
    EXPECT_LT(std::abs(r.omega_n.value - std::sqrt(truth.k / truth.mass)), 0.1);
    const Z z = z_scores(r, truth);
    std::printf("seed %d z: k %.2f p %.2f M %.2f c %.2f Fc %.2f wn %.2f zeta %.2f; sigma(k)/k %.2e\n", int(seed),
                z.z[0], z.z[1], z.z[2], z.z[3], z.z[4], z.z[5], z.z[6], r.k.sigma / r.k.value);
    for (double v : z.z) {
      EXPECT_LT(std::abs(v), 4.0);
      within += std::abs(v) <= 2.0;
      ++total;
    }
  }
  EXPECT_GE(within, int(std::ceil(0.9 * total))) << within << " of " << total << " within 2 sigma";
  // The noise before rounding, estimated for the rounding model (no --noise given): the true 5 um to 1 %
  // on average (the uniform-cell estimate total^2 - Q^2/12 gave 5.13 um, see docs/sysid.md).
  EXPECT_NEAR(q_sigma_sum / 6.0, 5e-6, 0.01 * 5e-6);
}

TEST(Fit, HuberKeepsSpikedLogsWithinTwoSigma) {
  const DropTruth truth;
  SimulateOptions o;
  o.seed = 1;
  o.spikes = 0.1;
  const auto logs = logs_of(simulate_drops(truth, o));
  FitOptions fo;
  fo.huber = 1.345;
  const FitResult r = fit_drops(logs, fo);
  ASSERT_EQ(r.status, FitStatus::converged) << r.message;
  ASSERT_EQ(r.covariance_status, CovarianceStatus::ok) << r.message;
  const Z z = z_scores(r, truth);
  for (double v : z.z) EXPECT_LT(std::abs(v), 2.0);
  EXPECT_LT(r.k.sigma / r.k.value, 0.01);
  // Plain least squares on the same logs: spikes (symmetric here) cost it two orders of magnitude in sigma.
  const FitResult ls = fit_drops(logs);
  EXPECT_GT(ls.k.sigma, 20 * r.k.sigma);
}

TEST(Fit, SingleAddedMassIsReportedRankDeficient) {
  const DropTruth truth;
  SimulateOptions o;
  o.drops_per_mass = 8;
  o.added_masses = {0.0};
  const FitResult r = fit_drops(logs_of(simulate_drops(truth, o)));
  EXPECT_NE(r.status, FitStatus::failed) << r.message;
  EXPECT_EQ(r.covariance_status, CovarianceStatus::rank_deficient) << r.message;
  EXPECT_TRUE(std::isnan(r.k.sigma));
  // What one mass does determine: k/M (omega_n), zeta and the precompression.
  EXPECT_NEAR(r.omega_n.value, std::sqrt(truth.k / truth.mass), 1e-3);
  EXPECT_NEAR(r.zeta.value, truth.damping / (2 * std::sqrt(truth.k * truth.mass)), 1e-4);
  EXPECT_NEAR(r.precompression.value, truth.precompression, 1e-6);
  const nlohmann::json j = to_json(r);
  EXPECT_TRUE(j["k"]["sigma"].is_null());
  EXPECT_TRUE(j["correlation"].is_null());
  EXPECT_EQ(j["solver"]["covariance"], "rank_deficient");
  EXPECT_FALSE(r.covariance_model.has_value());  // no sigmas, so no model they were computed under
  EXPECT_EQ(j["solver"]["covariance_model"], "");
  EXPECT_EQ(j.dump().find("NaN"), std::string::npos);
}

TEST(Fit, ALogWithoutADropIsAFailedStatusNotAResult) {
  DropTruth truth;
  SimulateOptions o;
  o.drops_per_mass = 2;
  auto logs = logs_of(simulate_drops(truth, o));
  for (double& x : logs[1].leg_compression) x = 0.0;
  logs[1].file = "flat.csv";
  const FitResult r = fit_drops(logs);
  EXPECT_EQ(r.status, FitStatus::failed);
  EXPECT_NE(r.message.find("flat.csv"), std::string::npos) << r.message;
  EXPECT_EQ(to_json(r).dump().find("NaN"), std::string::npos);
}

TEST(Fit, NumericDifferentiationAgreesWithAutodiff) {
  DropTruth truth;
  SimulateOptions o;
  o.drops_per_mass = 3;
  o.seed = 7;
  const auto logs = logs_of(simulate_drops(truth, o));
  FitOptions fo;
  fo.compute_covariance = false;
  const FitResult a = fit_drops(logs, fo);
  fo.numeric_diff = true;
  const FitResult n = fit_drops(logs, fo);
  ASSERT_EQ(a.status, FitStatus::converged);
  ASSERT_EQ(n.status, FitStatus::converged);
  EXPECT_NEAR(a.k.value, n.k.value, 1e-6 * a.k.value);
  EXPECT_NEAR(a.mass.value, n.mass.value, 1e-6 * a.mass.value);
  EXPECT_NEAR(a.friction.value, n.friction.value, 1e-5 * a.friction.value);
}

TEST(Fit, JsonHasTheDocumentedKeys) {
  DropTruth truth;
  SimulateOptions o;
  o.drops_per_mass = 6;
  const FitResult r = fit_drops(logs_of(simulate_drops(truth, o)));
  const nlohmann::json j = to_json(r);
  for (const char* key : {"k", "precompression", "M", "c_k", "F_k", "omega_n", "zeta"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(j[key]["value"].is_number()) << key;
    EXPECT_TRUE(j[key]["sigma"].is_number()) << key;
  }
  ASSERT_EQ(j["correlation"].size(), 5u);
  for (int a = 0; a < 5; ++a) EXPECT_NEAR(j["correlation"][a][a].get<double>(), 1.0, 1e-12);
  ASSERT_EQ(j["logs"].size(), 12u);
  EXPECT_TRUE(j["logs"][0].contains("file") && j["logs"][0].contains("fit_percent") && j["logs"][0].contains("rms"));
  for (const char* key : {"status", "iterations", "time"}) EXPECT_TRUE(j["solver"].contains(key)) << key;
  // 12 logs: the default per-log sandwich applies.
  EXPECT_EQ(r.covariance_model, FitOptions::Covariance::per_log_robust);
  EXPECT_EQ(j["solver"]["covariance_model"], "per_log_robust");
}

// The per-log sandwich needs at least 10 logs; with 8 the sigmas fall back to the white model and say so.
TEST(Fit, FewerThanTenLogsFallBackToTheWhiteCovariance) {
  DropTruth truth;
  SimulateOptions o;
  o.drops_per_mass = 4;
  const FitResult r = fit_drops(logs_of(simulate_drops(truth, o)));
  ASSERT_EQ(r.covariance_status, CovarianceStatus::ok) << r.message;
  EXPECT_EQ(r.covariance_model, FitOptions::Covariance::white);
  EXPECT_EQ(to_json(r)["solver"]["covariance_model"], "white");
  EXPECT_STREQ(to_string(FitOptions::Covariance::per_log_robust), "per_log_robust");
}

TEST(Simulate, SameSeedSameLogsOtherSeedOtherLogs) {
  DropTruth truth;
  SimulateOptions o;
  o.drops_per_mass = 2;
  const auto a = simulate_drops(truth, o), b = simulate_drops(truth, o);
  o.seed = 2;
  const auto c = simulate_drops(truth, o);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a[3].log.leg_compression, b[3].log.leg_compression);
  EXPECT_EQ(a[3].t_release, b[3].t_release);
  EXPECT_NE(a[3].t_release, c[3].t_release);
  // Readings on the 15 um grid, found again by the detector.
  EXPECT_NEAR(detect_quantization(logs_of(a)), 15e-6, 1e-12);
  o.quantization = 0;
  EXPECT_EQ(detect_quantization(logs_of(simulate_drops(truth, o))), 0.0);
}

}  // namespace

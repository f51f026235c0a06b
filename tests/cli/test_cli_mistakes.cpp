// The mistakes a new user makes do not pass silently: an option without effect, a unit slip, a typo. Each
// is exit 2 with one line naming the option and what was expected, and nothing is written.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_run.h"
#include "cli_checks.h"

namespace {

// Exit 2, one line holding every one of `names`, and the folder `out` (the command's --out) not created.
void expect_refused(const std::string& args, std::initializer_list<std::string> names, const std::string& out = "") {
  expect_rejected(args, names);
  if (!out.empty()) EXPECT_FALSE(std::filesystem::exists(out)) << args << ": wrote " << out;
}

TEST(CliMistakes, OptionWithoutEffectIsAnErrorNamingWhatGivesItEffect) {
  // The passive step ignores the motion's start and amplitude.
  expect_refused("apex --t0 0.05 --amp 0.08", {"--t0: has no effect with --motion none", "--motion unit|ramp|accel"});
  expect_refused("apex --amp 0.08 --motion none --json", {"--amp: has no effect with --motion none"});
  // With a motion both take effect: the same step as the documented accel example.
  const CliResult ok = run_seahop("apex --motion accel --t0 0.05 --amp 0.08 --json");
  EXPECT_EQ(ok.code, 0) << ok.err;

  const std::string d = fresh_dir("mistakes_effect");
  // A terrain file fixes the footholds: no random draws for the seed to seed.
  expect_refused("run --terrain " + kData + "/terrain/steps.csv --seed 3 --steps 2 --out " + d + "/run",
                 {"--seed: has no effect with --terrain", "--random-terrain or --policy"}, d + "/run");
  // --format csv writes the summary JSON already.
  expect_refused("reach --grid 5x5 --format csv --summary --out " + d + "/reach",
                 {"--summary: has no effect with --format csv", "--format json"}, d + "/reach");
  expect_refused("reach --method ocp --refine off --refine-budget 3 --out " + d + "/ocp",
                 {"--refine-budget: has no effect with --refine off", "--refine on"}, d + "/ocp");
  // The heartbeat timeout belongs to the MPI engine.
  expect_refused("sweep spec.yaml --engine threads --worker-timeout 3 --out " + d + "/sweep",
                 {"--worker-timeout: has no effect with --engine threads", "--engine auto|mpi"}, d + "/sweep");
  expect_refused("viability --engine threads --worker-timeout 3 --out " + d + "/via",
                 {"--worker-timeout: has no effect with --engine threads"}, d + "/via");
}

}  // namespace

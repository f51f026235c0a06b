// Eq. (8) spring sizing against hand computation and the energy balance.
#include <cmath>

#include <gtest/gtest.h>

#include "seahop/base/errors.h"
#include "seahop/models/spring_sizing.h"

namespace seahop {
namespace {

TEST(Design, SpringRateOfThePaperInputsByHand) {
  SpringSizing in;
  in.sprung_mass = 6;
  in.hop = 0.25;
  in.deflection = 0.25;
  const SpringSizingResult r = size_spring(in);
  // 2 * 6 * 9.81 * (0.25 + 0.25) / 0.25^2 = 58.86 / 0.0625 = 941.76 N/m (the paper quotes 1600 N/m).
  EXPECT_NEAR(r.rate, 941.76, 1e-9);
  EXPECT_EQ(r.solved_for, "rate");
  EXPECT_NEAR(r.stored_energy, 6 * 9.81 * 0.5, 1e-9);
}

TEST(Design, EverySolveSatisfiesTheEnergyBalance) {
  const double Ms = 6, hop = 0.25, dL = 0.177, k = 1600;
  for (int omit = 0; omit < 4; ++omit) {
    SpringSizing in;
    if (omit != 0) in.sprung_mass = Ms;
    if (omit != 1) in.hop = hop;
    if (omit != 2) in.deflection = dL;
    if (omit != 3) in.rate = k;
    if (omit == 1) in.rate = 3000;  // stiff enough for a positive hop
    const SpringSizingResult r = size_spring(in);
    EXPECT_NEAR(spring_sizing_balance(r.sprung_mass, r.g, r.hop, r.deflection, r.rate), 0.0, 1e-9) << omit;
  }
  // The deflection that makes 1600 N/m consistent with 6 kg and a 0.25 m hop, by hand:
  // 800 L^2 - 58.86 L - 14.715 = 0 -> L = (58.86 + sqrt(58.86^2 + 4 * 800 * 14.715)) / 1600.
  SpringSizing in;
  in.sprung_mass = 6;
  in.hop = 0.25;
  in.rate = 1600;
  EXPECT_NEAR(size_spring(in).deflection, (58.86 + std::sqrt(58.86 * 58.86 + 4 * 800 * 14.715)) / 1600, 1e-12);
}

TEST(Design, BadInputsNameTheOption) {
  SpringSizing in;
  in.sprung_mass = 6;
  in.hop = 0.25;
  EXPECT_THROW(size_spring(in), InputError);  // only two given
  in.deflection = -0.25;
  try {
    size_spring(in);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--deflection"), std::string::npos);
  }
  in.deflection = 0.25;
  in.rate = 900;
  EXPECT_THROW(size_spring(in), InputError);  // all four given
  in.rate.reset();
  in.g = 0;
  EXPECT_THROW(size_spring(in), InputError);
}

}  // namespace
}  // namespace seahop

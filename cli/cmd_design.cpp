// `seahop design spring`: spring sizing from the hop energy (paper Sec. III, eq. 8).
#include <cmath>
#include <iostream>

#include "commands.h"
#include "common.h"
#include "option_checks.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/base/provenance.h"
#include "seahop/models/spring_sizing.h"

namespace seahop::cli {
namespace {

}  // namespace

void add_design_commands(CLI::App& app) {
  auto* design = app.add_subcommand("design", "design sizing (paper Sec. III)");
  design->require_subcommand(1);
  auto in = std::make_shared<SpringSizing>();
  auto* spring = design->add_subcommand(
      "spring",
      "spring rate from eq. (8), M_s g (hop + deflection) = 1/2 k deflection^2; give three of --sprung-mass, "
      "--hop, --deflection, --rate and the fourth is solved for. Prints JSON.");
  spring->add_option("--sprung-mass", in->sprung_mass, "sprung mass M_s [kg]")->check(in_range({1e-3, 1e4, "kg"}));
  spring->add_option("--hop", in->hop, "vertical hop height dX_hop [m]")->check(in_range({0.0, 10.0, "m"}));
  spring->add_option("--deflection", in->deflection, "maximum leg (spring) deflection dL_max [m]")
      ->check(in_range({1e-4, 10.0, "m"}));
  spring->add_option("--rate", in->rate, "spring rate k [N/m]")->check(in_range({1.0, 1e8, "N/m"}));
  spring->add_option("--g", in->g, "gravity [m/s^2]")->check(in_range({0.1, 100.0, "m/s^2"}))->capture_default_str();
  spring->add_flag("--json", "accepted for symmetry with other commands: the output is always JSON");
  spring->callback([in] {
    const SpringSizingResult r = size_spring(*in);
    for (double v : {r.rate, r.sprung_mass, r.hop, r.deflection, r.stored_energy})
      if (!std::isfinite(v))  // inside the ranges this cannot happen; never print a null as a result
        throw InputError("design spring: the inputs give a non-finite " + r.solved_for);
    print_json_result(with_provenance(to_json(r)));
  });
}

}  // namespace seahop::cli

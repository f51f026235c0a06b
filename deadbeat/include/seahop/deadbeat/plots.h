#pragma once
// The deadbeat tolerance figures: `seahop deadbeat`'s deadbeat.svg, for C++ and Python users as for the
// command.
#include <string>

#include "seahop/deadbeat/deadbeat.h"
#include "seahop/deadbeat/deadbeat_ocp.h"
#include "seahop/plot/figure.h"

namespace seahop {

// The step-class tolerance: the command's amplitude and start time against dh in two panels, failed nodes
// as crosses, the edges as lines and the unreachable band beyond dh_min shaded. The curves run out to the
// edges found: commands beyond t's grid are solved here for the figure (with `opt`), not added to t.
std::string tolerance_svg(const Params& p, const TerrainTolerance& t, const DeadbeatOptions& opt,
                          const FigureOptions& fig = {});

// The true-limit tolerance (--motion ocp): the stance duration of each verified command against dh.
std::string ocp_tolerance_svg(const OcpTolerance& t, const FigureOptions& fig = {});

}  // namespace seahop

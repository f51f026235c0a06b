#pragma once
// The figure options every figure-writing command has: --figure-width (inches), --figure-format (svg, pdf,
// png, or several: svg,pdf) and --figure-dpi (PNG), added by one call, read into the library's
// FigureOptions, and the figure written in each format through the command's output session.
#include <string>

#include <CLI/CLI.hpp>

#include "seahop/plot/figure.h"

namespace seahop::cli {

struct FigureArgs {
  double width_in = 3.5;
  std::string format = "svg";
  double dpi = 300;
  FigureOptions resolve() const;
};

// Adds the three options to `cmd`; a bad value is a parse error (exit 2) naming the option.
void add_figure_options(CLI::App* cmd, FigureArgs* args);

// DIR/NAME (an .svg name) in each format of `f`: NAME itself for svg, the same stem with .pdf or .png for
// the others, staged like every other output file. Nothing is rendered for a run that writes no files.
void write_figure(const std::string& dir, const std::string& svg_name, const std::string& svg, const FigureOptions& f);

// The figure's file names, "region.svg" or "region.svg, region.pdf", for a command's "wrote ..." line.
std::string figure_names(const std::string& svg_name, const FigureOptions& f);

}  // namespace seahop::cli

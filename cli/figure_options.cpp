// --figure-width, --figure-format and --figure-dpi, and the writing of a figure in its formats.
#include "figure_options.h"

#include <algorithm>

#include "option_checks.h"
#include "output_session.h"

namespace seahop::cli {
namespace {

// The formats of a --figure-format text, or false with the reason.
bool parse_formats(const std::string& text, std::vector<FigureFormat>* out, std::string* why) {
  out->clear();
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    FigureFormat f;
    if (!parse_figure_format(item, &f)) {
      *why = "'" + printable(item) + "' is not a format";
      return false;
    }
    if (std::find(out->begin(), out->end(), f) != out->end()) {
      *why = "'" + item + "' is named twice";
      return false;
    }
    out->push_back(f);
    if (comma == std::string::npos) return true;
    start = comma + 1;
  }
}

}  // namespace

FigureOptions FigureArgs::resolve() const {
  FigureOptions f;
  f.width_in = width_in;
  f.dpi = dpi;
  std::string why;
  if (!parse_formats(format, &f.formats, &why))  // the option's check makes this unreachable from the CLI
    throw InputError("--figure-format '" + printable(format) + "': " + why + "; expected svg, pdf, png or a list such as svg,pdf");
  return f;
}

void add_figure_options(CLI::App* cmd, FigureArgs* args) {
  *args = FigureArgs{};
  cmd->add_option("--figure-width", args->width_in, "width of the figures [in] (3.5: a journal column; text sizes are in pt)")
      ->check(in_range({0.0, kMaxFigureWidthIn, "in", true}))
      ->capture_default_str();
  cmd->add_option("--figure-format", args->format, "figure file formats: svg, pdf, png, or a list such as svg,pdf")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            std::vector<FigureFormat> f;
            std::string why;
            if (!parse_formats(text, &f, &why)) return why + "; expected svg, pdf, png or a list such as svg,pdf";
            return "";
          },
          "svg|pdf|png[,...]"))
      ->capture_default_str();
  cmd->add_option("--figure-dpi", args->dpi, "pixels per inch of PNG figures")
      ->check(in_range({10.0, 2400.0, "dpi"}))
      ->capture_default_str();
}

void write_figure(const std::string& dir, const std::string& svg_name, const std::string& svg, const FigureOptions& f) {
  if (!output().writes_files()) return;
  try {
    for (const auto& [name, content] : figure_files(svg_name, svg, f)) output().stage(dir, name, content);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw OutputError(dir + "/" + svg_name + ": " + e.what());
  }
}

std::string figure_names(const std::string& svg_name, const FigureOptions& f) {
  const size_t dot = svg_name.rfind('.');
  const std::string stem = svg_name.substr(0, dot);
  std::string out;
  for (FigureFormat g : f.formats) out += (out.empty() ? "" : ", ") + stem + "." + to_string(g);
  return out;
}

}  // namespace seahop::cli

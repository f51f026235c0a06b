// The plotting layer: legends inside the frame with one entry per labelled series, gaps at NaN, 1-2-5
// ticks on log axes, readable linear tick labels, shared x ranges for stacked panels.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "seahop/plot/svg.h"
#include "svg_check.h"

using namespace seahop;
using seahop::svgcheck::panels;

namespace {

std::vector<Point2> sine(double phase, int n = 200) {
  std::vector<Point2> v;
  for (int i = 0; i < n; ++i) v.emplace_back(i * 0.01, std::sin(i * 0.05 + phase));
  return v;
}

std::vector<std::string> tick_labels(const std::string& svg, const char* anchor) {
  return svgcheck::all(svg, std::regex(std::string("text-anchor=\"") + anchor + "\" font-size=\"[0-9.]+\">([-0-9.e+]+)</text>"));
}

}  // namespace

TEST(Svg, LegendInsideFrameOneEntryPerLabelledSeries) {
  SvgPlot p("t", "x [s]", "y [m]");
  for (int i = 0; i < 5; ++i)
    p.line(sine(i), series_style(i), "a rather long series label number " + std::to_string(i));
  p.line(sine(9), series_style(6));  // unlabelled: no entry
  p.note("something empty");
  for (double w : {180.0, 500.0}) {
    const std::string svg = p.render(w, 200);
    const auto ps = panels(svg);
    ASSERT_EQ(ps.size(), 1u);
    ASSERT_TRUE(ps[0].has_legend);
    // Curves fill the frame: the legend goes below it rather than over them.
    EXPECT_GE(ps[0].legend.y, ps[0].frame.y + ps[0].frame.h) << "width " << w;
    EXPECT_EQ(svgcheck::paper_checks(svg), std::vector<std::string>{}) << "width " << w;
    EXPECT_EQ(ps[0].entries.size(), 6u);
    EXPECT_EQ(ps[0].series.size(), 6u);
    EXPECT_EQ(ps[0].entries, ps[0].series);
  }
}

TEST(Svg, PaletteGivesDistinctColourAndDash) {
  for (size_t i = 0; i < 7; ++i)
    for (size_t j = i + 1; j < 7; ++j) {
      EXPECT_NE(series_style(i).color, series_style(j).color) << i << " " << j;
      EXPECT_NE(series_style(i).dash, series_style(j).dash) << i << " " << j;
    }
}

TEST(Svg, LegendAvoidsTheData) {
  // Data fills the top right: the legend goes to another corner.
  SvgPlot p("t", "x", "y");
  std::vector<Point2> corner, diag;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) corner.emplace_back(0.6 + 0.02 * i, 0.6 + 0.02 * j);
  diag = {{0, 0}, {1, 1}};
  p.points(corner, series_style(0), "cloud").line(diag, series_style(1), "");
  const auto ps = panels(p.render(600, 400));
  ASSERT_TRUE(ps[0].has_legend);
  const auto& f = ps[0].frame;
  const auto& l = ps[0].legend;
  EXPECT_FALSE(l.x + l.w > f.x + 0.6 * f.w && l.y < f.y + 0.4 * f.h) << "legend over the point cloud";
}

TEST(Svg, NanMakesAGap) {
  auto v = sine(0, 100);
  v[50].second = std::nan("");
  SvgPlot p("t", "x", "y");
  p.line(v, series_style(0), "with gap");
  EXPECT_EQ(panels(p.render())[0].polylines, 2);
  SvgPlot q("t", "x", "y");
  q.line(sine(0, 100), series_style(0), "no gap");
  EXPECT_EQ(panels(q.render())[0].polylines, 1);
}

TEST(Svg, LogTicksAreOneTwoFive) {
  SvgPlot p("t", "f [Hz]", "y");
  std::vector<Point2> v;
  for (int i = 0; i <= 60; ++i) v.emplace_back(0.1 * std::pow(1000.0, i / 60.0), i);
  p.log_x().line(v, series_style(0), "");
  const auto labels = tick_labels(p.render(), "middle");
  const std::vector<std::string> want{"0.1", "0.2", "0.5", "1", "2", "5", "10", "20", "50", "100"};
  EXPECT_EQ(labels, want);
}

TEST(Svg, LinearTickLabelsAreShort) {
  SvgPlot p("t", "x", "y");
  p.line({{0.1, 0.3}, {0.7, 0.9}}, series_style(0), "");
  for (const auto& l : tick_labels(p.render(), "end")) EXPECT_LE(l.size(), 5u) << l;
  for (const auto& l : tick_labels(p.render(), "middle")) EXPECT_LE(l.size(), 5u) << l;
}

TEST(Svg, StackedPanelsWithTheSameXLabelShareTheRange) {
  SvgPlot a("a", "t [s]", "y"), b("b", "t [s]", "z"), c("c", "other", "w");
  a.line({{0, 0}, {1, 1}}, series_style(0), "");
  b.line({{-2, 0}, {0.5, 1}}, series_style(1), "");
  c.line({{5, 0}, {6, 1}}, series_style(2), "");
  const std::string svg = svg_document({a, b, c});
  const auto panels_x = [&](const std::string& part) { return tick_labels(part, "middle"); };
  const auto pa = svg.find("<g class=\"panel\""), pb = svg.find("<g class=\"panel\"", pa + 1),
             pc = svg.find("<g class=\"panel\"", pb + 1);
  const auto ta = panels_x(svg.substr(pa, pb - pa)), tb = panels_x(svg.substr(pb, pc - pb)),
             tc = panels_x(svg.substr(pc));
  EXPECT_EQ(ta, tb);
  EXPECT_NE(ta, tc);
  EXPECT_EQ(ta.front(), "-2.0");  // 0.5 steps: one decimal
}

TEST(Svg, XMarkersAndReferenceLinesAreDrawnAndListed) {
  SvgPlot p("t", "dh [m]", "A [m]");
  p.line({{-0.1, std::nan("")}, {0, 0.01}, {0.1, 0.02}}, series_style(0), "A(dh)");
  p.x_markers({-0.1}, series_style(4), "no command");
  p.hline(0.015, series_style(2), "limit").vline(0.05, series_style(3), "edge");
  p.caption({"k = 1 +- 0.1 N/m"});
  const std::string svg = p.render();
  const auto ps = panels(svg);
  EXPECT_EQ(ps[0].entries.size(), 4u);
  ASSERT_TRUE(ps[0].has_caption);
  // Inside the frame or below it, hiding nothing either way.
  EXPECT_EQ(svgcheck::paper_checks(svg), std::vector<std::string>{});
  const auto& c = ps[0].caption;
  const auto& l = ps[0].legend;
  const bool overlap = c.x < l.x + l.w && l.x < c.x + c.w && c.y < l.y + l.h && l.y < c.y + c.h;
  EXPECT_FALSE(overlap)
      << "caption over the legend";
}

TEST(Svg, OverlappingFillsAreOpaqueTintsLargestFirstUnderEveryOutline) {
  // A small square inside a big one, the small one added first: the fills layer draws the big one first,
  // both as opaque colours (the tint of the colour at its opacity over white), and both outlines come later
  // without a fill, so the overlap shows the small one's tint, not a mix.
  SvgPlot p("t", "x", "y");
  const std::vector<Point2> small{{0.4, 0.4}, {0.6, 0.4}, {0.6, 0.6}, {0.4, 0.6}};
  const std::vector<Point2> big{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  p.polygon(small, "#0072b2", 0.2, "small").polygon(big, "#d55e00", 0.2, "big");
  const std::string svg = p.render(400, 300);
  const size_t layer = svg.find("<g class=\"fills\">");
  ASSERT_NE(layer, std::string::npos);
  const std::string fills = svg.substr(layer, svg.find("</g>", layer) - layer);
  // 0.2 of #d55e00 over white: 255 - 0.2 (255 - c) per channel = #f7dfcc; of #0072b2: #cce3f0.
  const size_t big_fill = fills.find("fill=\"#f7dfcc\""), small_fill = fills.find("fill=\"#cce3f0\"");
  ASSERT_NE(big_fill, std::string::npos) << fills;
  ASSERT_NE(small_fill, std::string::npos) << fills;
  EXPECT_LT(big_fill, small_fill);
  EXPECT_EQ(svg.find("fill-opacity=\"0.2\""), std::string::npos);  // nothing translucent is stacked
  EXPECT_GT(svg.find("stroke=\"#0072b2\""), layer);                  // outlines after the fills
  EXPECT_GT(svg.find("stroke=\"#d55e00\""), layer);
}

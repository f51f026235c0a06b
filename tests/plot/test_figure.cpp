// Figures on paper: the size in inches with text sizes in points, the rules of paper_checks on plots the
// layer draws, and the PDF and PNG renderings of librsvg and cairo.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "seahop/plot/svg.h"
#include "svg_check.h"

using namespace seahop;

namespace {

std::vector<Point2> parabola(double lo, double hi, int n = 60) {
  std::vector<Point2> v;
  for (int i = 0; i <= n; ++i) {
    const double x = lo + (hi - lo) * i / n;
    v.emplace_back(x, 3 + x * x);
  }
  return v;
}

SvgPlot sample_plot() {
  SvgPlot p("A title long enough to need two lines at a journal column's width, as the commands' titles do",
            "x [m]", "a y label [m/s]");
  p.line(parabola(-1, 2), series_style(0), "y = 3 + x^2");
  p.points(parabola(-1, 2, 12), series_style(1, 2.0), "samples");
  p.hline(3.5, series_style(2, 0.8), "a limit");
  return p;
}

// The pixel width of a PNG: bytes 16-19 of its IHDR chunk, big-endian.
uint32_t png_width(const std::string& png) {
  uint32_t w = 0;
  for (int i = 16; i < 20; ++i) w = (w << 8) | static_cast<unsigned char>(png[i]);
  return w;
}

}  // namespace

TEST(Figure, SizeIsInInchesAndTextInPointsAtAnyWidth) {
  for (double width : {2.0, 3.5, 7.0}) {
    FigureOptions f;
    f.width_in = width;
    const std::string svg = svg_document({sample_plot(), sample_plot()}, f);
    const svgcheck::Page pg = svgcheck::page(svg);
    EXPECT_NEAR(pg.width_in, width, 1e-9);
    EXPECT_NEAR(pg.view_w, 72 * width, 0.05);             // one user unit a point
    EXPECT_NEAR(pg.height_in * 72, pg.view_h, 0.05);      // the height in the same unit
    const auto sizes = svgcheck::text_sizes(svg);
    ASSERT_FALSE(sizes.empty());
    for (double s : sizes) {
      EXPECT_GE(s * pg.pt_per_unit(), 7.0) << "at " << width << " in";
      EXPECT_LE(s * pg.pt_per_unit(), 10.0) << "at " << width << " in";
    }
    EXPECT_EQ(svgcheck::paper_checks(svg), std::vector<std::string>{}) << "at " << width << " in";
  }
}

TEST(Figure, AxesRunToTheDataAndTheirDrawnLimits) {
  // Data y in [3, 4]. A limit just above it (4.2) is drawn and the axis runs to it; one far above (10) would
  // leave the data a strip of the frame: it is left out and its legend entry says where it is. Either way
  // the axis ends within 15 % of the span of what is drawn (paper_checks measures the drawn vertices).
  SvgPlot plain("t", "x", "y"), near("t", "x", "y"), far("t", "x", "y");
  plain.line(parabola(-1, 1), series_style(0), "data");
  near.line(parabola(-1, 1), series_style(0), "data").hline(4.2, series_style(1), "limit");
  far.line(parabola(-1, 1), series_style(0), "data").hline(10, series_style(1), "limit");
  for (const SvgPlot* p : {&plain, &near, &far}) EXPECT_EQ(svgcheck::paper_checks(p->render()), std::vector<std::string>{});
  const auto pn = svgcheck::panels(near.render()), pf = svgcheck::panels(far.render()), pp = svgcheck::panels(plain.render());
  ASSERT_EQ(pn[0].ref_y.size(), 1u);
  EXPECT_TRUE(pf[0].ref_y.empty());
  EXPECT_EQ(pf[0].entries, (std::vector<std::string>{"data", "limit (beyond the y axis)"}));
  // The curve's drawn height: the same with the far limit as without one, less with the near one.
  auto curve_height = [](const svgcheck::Panel& p) {
    double lo = 1e300, hi = -1e300;
    for (const auto& v : p.curves.at(0)) lo = std::min(lo, v.y), hi = std::max(hi, v.y);
    return hi - lo;
  };
  EXPECT_NEAR(curve_height(pf[0]), curve_height(pp[0]), 0.2);
  EXPECT_LT(curve_height(pn[0]), 0.9 * curve_height(pp[0]));
  // The checks see an axis stretched beyond the data: a fixed x range three times the data's.
  SvgPlot wide("t", "x", "y");
  wide.line(parabola(0, 1), series_style(0), "data").x_range(-1, 2);
  EXPECT_FALSE(svgcheck::paper_checks(wide.render()).empty());
}

TEST(Figure, LegendHidesNoCurveEvenBetweenItsVertices) {
  // Two long straight segments across the frame's corners: no vertex lies in a corner, the segments do.
  SvgPlot p("t", "x", "y");
  p.line({{0, 0}, {1, 1}}, series_style(0), "rising");
  p.line({{0, 1}, {1, 0}}, series_style(1), "falling");
  const std::string svg = p.render();
  const auto ps = svgcheck::panels(svg);
  ASSERT_TRUE(ps[0].has_legend);
  EXPECT_EQ(svgcheck::hidden_under(ps[0], ps[0].legend), 0);
  EXPECT_EQ(svgcheck::paper_checks(svg), std::vector<std::string>{});
}

TEST(Figure, PdfAndPngComeOutAtTheFigureSize) {
  FigureOptions f;
  f.width_in = 3.5;
  f.dpi = 200;
  f.formats = {FigureFormat::svg, FigureFormat::pdf, FigureFormat::png};
  const std::string svg = sample_plot().render(f);
  const auto files = figure_files("sample.svg", svg, f);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].first, "sample.svg");
  EXPECT_EQ(files[0].second, svg);
  EXPECT_EQ(files[1].first, "sample.pdf");
  EXPECT_EQ(files[1].second.rfind("%PDF-", 0), 0u);
  // The page is the figure's size in points: /MediaBox [0 0 252 189].
  EXPECT_NE(files[1].second.find("/MediaBox [ 0 0 252 189 ]"), std::string::npos);
  EXPECT_EQ(files[2].first, "sample.png");
  ASSERT_GT(files[2].second.size(), 24u);
  EXPECT_EQ(files[2].second.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png_width(files[2].second), uint32_t(std::lround(3.5 * 200)));
  EXPECT_EQ(png_width(svg_to_png(svg, 300)), 1050u);  // the default: 300 dpi
}

TEST(Figure, ExportOfATextThatIsNoSvgThrows) {
  EXPECT_THROW(svg_to_pdf("not an svg"), std::runtime_error);
  EXPECT_THROW(svg_to_png("<svg", 300), std::runtime_error);
}

TEST(Figure, FormatNames) {
  FigureFormat f;
  for (const char* name : {"svg", "pdf", "png"}) {
    ASSERT_TRUE(parse_figure_format(name, &f)) << name;
    EXPECT_STREQ(to_string(f), name);
  }
  EXPECT_FALSE(parse_figure_format("eps", &f));
  EXPECT_FALSE(parse_figure_format("SVG", &f));
}

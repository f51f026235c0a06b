#pragma once
// The one plotting layer of seahop: a small SVG plotter used by every figure the library, the command and
// the examples write, so no plotting program has to be installed to look at a result (PDF and PNG come
// from the SVG through librsvg and cairo: figure.h).
//
// What every figure gets from it:
// - a size on paper (figure.h): width and height in inches, a viewBox in points, text sizes in points;
// - a legend entry for each labelled series, in a boxed legend on a white background, placed inside the
//   frame where it hides nothing drawn, else below the panel (the box is sized from its text, so it never
//   clips; long labels wrap, many entries flow into columns); the axes never stretch for it;
// - series that differ in colour AND line style (series_style(i): a colour-blind-safe palette with one dash
//   pattern per colour), marker shapes for point series;
// - gaps: a non-finite point (NaN) ends a polyline and the next finite point starts a new one, so a curve
//   with no solution over an interval is not bridged by a straight line;
// - markers on the x axis for failed nodes (x_markers), horizontal/vertical reference lines across the
//   frame (hline/vline), a caption box of text lines (caption);
// - readable ticks: linear ticks at 1-2-5 steps with as many decimals as the step needs; logarithmic axes
//   with ticks at 1, 2 and 5 times a power of ten (only powers of ten over wide ranges);
// - stacked panels (svg_document) whose x-axis labels are the same share one x range, one left frame edge
//   and one x-axis label (under the lowest).
//
// The SVG carries classes a test can read: the frame is <rect class="frame">, the legend
// <g class="legend"> with a <rect class="legend-box"> and one <g class="legend-entry"> per labelled series.
//
// The layer is split by what each part holds: styles, markers and the palette (style.h), one panel
// (svg_plot.h) and stacked panels (svg_document.h); this header brings them all.
#include "seahop/plot/style.h"
#include "seahop/plot/svg_document.h"
#include "seahop/plot/svg_plot.h"

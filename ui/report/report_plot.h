#pragma once

#include <QColor>
#include <QPainter>
#include <QRectF>
#include <QString>

#include <vector>

namespace passo {

// A static x-y plot painted with QPainter, for the PDF report (Qt Charts needs Widgets; a report must
// print from the headless command line too): lines, mean +- SD bands, shaded x ranges, vertical markers.
struct PlotLine {
  std::vector<double> x;
  std::vector<double> y;
  QColor colour;
  QString name;
  bool dots = false;       // one marker a point (per-stride values) instead of a line
  bool triangles = false;  // with dots: triangles (the other foot's strides beside this foot's dots)
};

struct PlotBand {
  std::vector<double> x;
  std::vector<double> low;
  std::vector<double> high;
  QColor colour;
};

struct PlotMarker {
  double x = 0;
  QString label;  // e.g. "HS"
  QColor colour;
};

struct PlotSpan {
  double from = 0;
  double to = 0;
  QColor colour;
};

struct Plot {
  QString title;
  QString xLabel;
  QString yLabel;
  std::vector<PlotLine> lines;
  std::vector<PlotBand> bands;
  std::vector<PlotMarker> markers;
  std::vector<PlotSpan> spans;
  double xMargin = 0;  // room either side of the data, a fraction of its span (0: the data fills the width)
};

// Paints the plot into `area` (device units); `unit` is one millimetre in device units.
void paintPlot(QPainter& painter, const QRectF& area, const Plot& plot, double unit);

// Round tick positions covering [lo, hi], about `count` of them (1, 2, 5 times a power of ten).
std::vector<double> niceTicks(double lo, double hi, int count);

// The decimals a tick label needs at tick step `step`: 0 for 1 and above, 1 for 0.5, 2 for 0.05 (at most 4).
int decimalsForStep(double step);

// A foot path's floor grid, for the 3D view and the report's top view: 1 m squares, or the 1-2-5 step (in m)
// that keeps about 20 lines across the walk (a 680 m route in 1 m squares is a grey sheet with the path lost
// in it), over the walk's extent [xLo, xHi] x [yLo, yHi] and one square more on each side.
struct FloorGrid {
  double step_m = 1;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // the grid's edges
  std::vector<double> xs, ys;             // its lines, x = const and y = const, edges included
};
FloorGrid floorGrid(double xLo, double xHi, double yLo, double yHi);

}  // namespace passo

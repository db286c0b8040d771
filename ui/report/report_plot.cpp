#include "report_plot.h"

#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace passo {

std::vector<double> niceTicks(double lo, double hi, int count) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

FloorGrid floorGrid(double xLo, double xHi, double yLo, double yHi) {
  constexpr double kLinesAcross = 20;
  const double extent = std::max(xHi - xLo, yHi - yLo);
  FloorGrid g;
  for (double decade = 1.0; g.step_m * kLinesAcross < extent; decade *= 10) {
    for (double m : {1.0, 2.0, 5.0}) {
      g.step_m = m * decade;
      if (g.step_m * kLinesAcross >= extent) break;
    }
  }
  const double step = g.step_m;
  g.x0 = step * (std::floor(xLo / step) - 1);
  g.x1 = step * (std::ceil(xHi / step) + 1);
  g.y0 = step * (std::floor(yLo / step) - 1);
  g.y1 = step * (std::ceil(yHi / step) + 1);
  // Lines counted, not stepped by adding `step`: its sums drift off the grid over a long walk.
  const auto lines = [step](double from, double to) {
    std::vector<double> at;
    for (long i = 0; i <= std::lround((to - from) / step); ++i) at.push_back(from + static_cast<double>(i) * step);
    return at;
  };
  g.xs = lines(g.x0, g.x1);
  g.ys = lines(g.y0, g.y1);
  return g;
}

namespace {

struct Range {
  double lo = 1e300;
  double hi = -1e300;
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void pad() {
    if (lo > hi) {
      lo = 0;
      hi = 1;
    }
    if (hi - lo < 1e-12) {
      lo -= 0.5;
      hi += 0.5;
    }
  }
};

QString tickText(double v, double step) {
  return QString::number(v, 'f', decimalsForStep(step));
}

}  // namespace

int decimalsForStep(double step) {
  const int decimals = step >= 1 || step <= 0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return std::clamp(decimals, 0, 4);
}

void paintPlot(QPainter& p, const QRectF& area, const Plot& plot, double mm) {
  Range xr;
  Range yr;
  for (const PlotLine& l : plot.lines) {
    for (double v : l.x) xr.add(v);
    for (double v : l.y) yr.add(v);
  }
  for (const PlotBand& b : plot.bands) {
    for (double v : b.x) xr.add(v);
    for (double v : b.low) yr.add(v);
    for (double v : b.high) yr.add(v);
  }
  xr.pad();
  yr.pad();
  const double margin = 0.06 * (yr.hi - yr.lo);
  yr.lo -= margin;
  yr.hi += margin;

  p.save();
  QFont font = p.font();
  font.setBold(false);
  font.setPointSizeF(7.5);
  p.setFont(font);
  const QFontMetricsF fm(font, p.device());
  // The title ends before the legend (drawn last, top right): a long one (German's) is set smaller, down to
  // 6.5 pt; one still too long has the whole width, the legend a line of its own under it (the frame a line
  // lower); only a title too long for the whole width is cut with an ellipsis.
  double legendWidth = 0;
  for (const PlotLine& l : plot.lines) {
    if (!l.name.isEmpty()) legendWidth += fm.horizontalAdvance(l.name) + 8 * mm;
  }
  QFont titleFont = font;
  titleFont.setBold(true);
  auto titleWidth = [&](double points) {
    titleFont.setPointSizeF(points);
    return QFontMetricsF(titleFont, p.device()).horizontalAdvance(plot.title);
  };
  constexpr double kSmallestTitlePoints = 6.5;
  const double right = area.right() - 3 * mm;  // the frame's right edge
  const bool legendUnder =
      legendWidth > 0 && titleWidth(kSmallestTitlePoints) > right - legendWidth - 2 * mm - area.left();
  const double titleRoom = right - (legendUnder ? 0 : legendWidth + 2 * mm) - area.left();
  double titlePoints = 8.5;
  for (; titlePoints > kSmallestTitlePoints; titlePoints -= 0.25) {
    if (titleWidth(titlePoints) <= titleRoom) break;
  }
  titleFont.setPointSizeF(titlePoints);
  const double top = legendUnder ? 4 * mm : 0;  // the legend's own line
  const QRectF frame(area.left() + 13 * mm, area.top() + 6 * mm + top, area.width() - 16 * mm,
                     area.height() - 15 * mm - top);
  // Per-stride dots are drawn whole: the first and last strides' sit a marker's width inside the frame, not
  // cut in half by its edge.
  const bool dots = std::any_of(plot.lines.begin(), plot.lines.end(), [](const PlotLine& l) { return l.dots; });
  const double xMargin = std::max(plot.xMargin, dots ? 1.5 * mm / frame.width() : 0.0) * (xr.hi - xr.lo);
  xr.lo -= xMargin;
  xr.hi += xMargin;
  auto X = [&](double x) { return frame.left() + (x - xr.lo) / (xr.hi - xr.lo) * frame.width(); };
  auto Y = [&](double y) { return frame.bottom() - (y - yr.lo) / (yr.hi - yr.lo) * frame.height(); };
  p.setFont(titleFont);
  p.setPen(Qt::black);
  p.drawText(QRectF(area.left(), area.top(), titleRoom, 5 * mm), Qt::AlignLeft | Qt::AlignVCenter,
             QFontMetricsF(titleFont, p.device()).elidedText(plot.title, Qt::ElideRight, titleRoom));
  p.setFont(font);

  p.setClipRect(frame);
  for (const PlotSpan& s : plot.spans) {
    p.fillRect(QRectF(QPointF(X(s.from), frame.top()), QPointF(X(s.to), frame.bottom())), s.colour);
  }
  for (const PlotBand& b : plot.bands) {
    QPainterPath path;
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      const QPointF pt(X(b.x[i]), Y(b.high[i]));
      i == 0 ? path.moveTo(pt) : path.lineTo(pt);
    }
    for (std::size_t i = b.x.size(); i-- > 0;) path.lineTo(X(b.x[i]), Y(b.low[i]));
    path.closeSubpath();
    p.fillPath(path, b.colour);
  }
  p.setClipping(false);

  // Grid and ticks.
  const auto xt = niceTicks(xr.lo, xr.hi, 8);
  const auto yt = niceTicks(yr.lo, yr.hi, 5);
  const double xStep = xt.size() > 1 ? xt[1] - xt[0] : 1;
  const double yStep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  p.setPen(QPen(QColor(225, 228, 232), 0.15 * mm));
  for (double t : xt) p.drawLine(QPointF(X(t), frame.top()), QPointF(X(t), frame.bottom()));
  for (double t : yt) p.drawLine(QPointF(frame.left(), Y(t)), QPointF(frame.right(), Y(t)));
  p.setPen(QPen(Qt::black, 0.2 * mm));
  p.drawRect(frame);
  for (double t : xt) {
    p.drawText(QRectF(X(t) - 8 * mm, frame.bottom() + 0.8 * mm, 16 * mm, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
               tickText(t, xStep));
  }
  for (double t : yt) {
    p.drawText(QRectF(frame.left() - 12 * mm, Y(t) - fm.height() / 2, 11 * mm, fm.height()),
               Qt::AlignRight | Qt::AlignVCenter, tickText(t, yStep));
  }
  p.drawText(QRectF(frame.left(), frame.bottom() + 0.8 * mm + fm.height(), frame.width(), fm.height()),
             Qt::AlignHCenter | Qt::AlignTop, plot.xLabel);
  p.save();
  p.translate(area.left() + 0.5 * mm, frame.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-frame.height() / 2, 0, frame.height(), fm.height()), Qt::AlignHCenter | Qt::AlignTop, plot.yLabel);
  p.restore();

  p.setClipRect(frame);
  for (const PlotLine& l : plot.lines) {
    if (l.dots) {
      p.setPen(Qt::NoPen);
      p.setBrush(l.colour);
      for (std::size_t i = 0; i < l.x.size(); ++i) {
        if (!std::isfinite(l.y[i])) continue;
        const QPointF c(X(l.x[i]), Y(l.y[i]));
        if (l.triangles) {
          const double r = 0.8 * mm;
          const QPointF corners[3] = {c + QPointF(0, -r), c + QPointF(0.87 * r, 0.5 * r),
                                      c + QPointF(-0.87 * r, 0.5 * r)};
          p.drawPolygon(corners, 3);
        } else {
          p.drawEllipse(c, 0.6 * mm, 0.6 * mm);
        }
      }
      p.setBrush(Qt::NoBrush);
      continue;
    }
    QPainterPath path;
    bool pen = false;
    for (std::size_t i = 0; i < l.x.size(); ++i) {
      if (!std::isfinite(l.y[i])) {
        pen = false;
        continue;
      }
      const QPointF pt(X(l.x[i]), Y(l.y[i]));
      pen ? path.lineTo(pt) : path.moveTo(pt);
      pen = true;
    }
    p.strokePath(path, QPen(l.colour, 0.3 * mm));
  }
  for (const PlotMarker& m : plot.markers) {
    p.setPen(QPen(m.colour, 0.2 * mm, Qt::DashLine));
    p.drawLine(QPointF(X(m.x), frame.top()), QPointF(X(m.x), frame.bottom()));
    p.setPen(m.colour.darker(135));  // the label is read as text: darker than its line, for contrast on paper
    p.drawText(QRectF(X(m.x) - 5 * mm, frame.top() + 0.3 * mm, 10 * mm, fm.height()), Qt::AlignHCenter, m.label);
  }
  p.setClipping(false);

  // Legend: the named lines, top right above the frame.
  double x = frame.right();
  for (auto it = plot.lines.rbegin(); it != plot.lines.rend(); ++it) {
    if (it->name.isEmpty()) continue;
    const double w = fm.horizontalAdvance(it->name);
    x -= w;
    p.setPen(Qt::black);
    p.drawText(QPointF(x, frame.top() - 1.2 * mm), it->name);
    x -= 5 * mm;
    p.setPen(QPen(it->colour, 0.6 * mm));
    p.drawLine(QPointF(x, frame.top() - 2.2 * mm), QPointF(x + 4 * mm, frame.top() - 2.2 * mm));
    x -= 3 * mm;
  }
  p.restore();
}

}  // namespace passo

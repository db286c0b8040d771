#include "stride_trend_chart.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>

#include "axis_ticks.h"
#include "report_labels.h"

namespace passo {

StrideTrendChart::StrideTrendChart(QWidget* parent) : QChartView(parent) {
  setRenderHint(QPainter::Antialiasing);
  setRubberBand(QChartView::HorizontalRubberBand);
  setMinimumHeight(200);
  chart()->setTitle(tr("Stride parameters over the walk"));
  chart()->legend()->setAlignment(Qt::AlignTop);
  chart()->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);  // this foot's circles, the other's triangles
}

std::vector<StrideTrendChart::TrendPoint> StrideTrendChart::footPoints(const std::vector<StrideResult>& strides,
                                                                       double offset_s) {
  std::vector<TrendPoint> points;
  for (const StrideResult& s : strides)
    points.push_back({s.end_s + offset_s, s.length_m, s.speed_mps, s.duration_s, s.flags.any()});
  return points;
}

void StrideTrendChart::setAnalysis(const FootAnalysis& a) {
  m_points = footPoints(a.strides, 0);
  plot();
}

void StrideTrendChart::setSegmentAnalysis(const SegmentAnalysis& a) {
  m_points.clear();
  for (const SegmentStride& s : a.strides)
    m_points.push_back({s.end_s, s.length_m, s.speed_mps, s.duration_s, s.flags.any()});
  m_otherPoints.clear();
  plot();
}

void StrideTrendChart::setOtherFoot(const std::vector<StrideResult>& strides, double offset_s, const QString& name) {
  m_otherPoints = footPoints(strides, offset_s);
  m_otherName = name;
  plot();
}

void StrideTrendChart::clearOtherFoot() {
  if (m_otherPoints.empty()) return;
  m_otherPoints.clear();
  plot();
}

// A quantity over the walk: its name in the legend, its colour, where a stride keeps it.
struct StrideTrendChart::Channel {
  QString name;
  QColor colour;
  std::optional<double> TrendPoint::*value;
};

// One foot's values of one quantity, as `shape`s: filled where the stride is in the summary, hollow where
// it is flagged. Returns the largest value (0 for none).
double StrideTrendChart::addFoot(const std::vector<TrendPoint>& points, const Channel& ch,
                                 QScatterSeries::MarkerShape shape, const QString& name) {
  auto* used = new QScatterSeries;
  auto* flagged = new QScatterSeries;
  used->setName(name);
  used->setColor(ch.colour);
  flagged->setColor(Qt::white);
  double hi = 0;
  for (QScatterSeries* series : {used, flagged}) {
    series->setMarkerShape(shape);
    series->setMarkerSize(shape == QScatterSeries::MarkerShapeCircle ? 7 : 8);
    series->setBorderColor(ch.colour);
  }
  for (const TrendPoint& p : points) {
    if (const std::optional<double>& v = p.*ch.value) {
      (p.flagged ? flagged : used)->append(p.time_s, *v);
      hi = std::max(hi, *v);
    }
  }
  for (QScatterSeries* series : {used, flagged}) attach(series);
  return hi;
}

void StrideTrendChart::attach(QAbstractSeries* series) {
  chart()->addSeries(series);
  for (QAbstractAxis* axis : chart()->axes()) series->attachAxis(axis);
}

void StrideTrendChart::plot() {
  QChart* c = chart();
  c->removeAllSeries();
  for (QAbstractAxis* axis : c->axes()) c->removeAxis(axis);
  auto* x = new QValueAxis;
  x->setTitleText(tr("Time (s)"));
  // Round seconds on the ticks, a rubber-band zoom's too.
  connect(x, &QValueAxis::rangeChanged, x, [x](double from, double to) { followRoundTicks(x, from, to); });
  auto* y = new QValueAxis;
  y->setTitleText(tr("m, m/s, s"));
  c->addAxis(x, Qt::AlignBottom);
  c->addAxis(y, Qt::AlignLeft);
  const std::array<Channel, 3> channels{{
      {ReportLabels::withUnit("length_m", "m"), QColor(0x1f, 0x5f, 0x99), &TrendPoint::length_m},
      {ReportLabels::withUnit("speed_mps", "m/s"), QColor(0xd3, 0x54, 0x00), &TrendPoint::speed_mps},
      {ReportLabels::withUnit("duration_s", "s"), QColor(0x27, 0x7d, 0x3e), &TrendPoint::duration_s},
  }};
  double hi = 0.1;
  for (const Channel& ch : channels) {
    // A placement that cannot measure a quantity (no length without a leg length) has no series for it.
    if (std::none_of(m_points.begin(), m_points.end(), [&](const TrendPoint& p) { return (p.*ch.value).has_value(); }))
      continue;
    hi = std::max(hi, addFoot(m_points, ch, QScatterSeries::MarkerShapeCircle, ch.name));
    // The other foot: the same colours, as triangles; one legend entry below says what they are.
    if (!m_otherPoints.empty()) hi = std::max(hi, addFoot(m_otherPoints, ch, QScatterSeries::MarkerShapeTriangle, {}));
  }
  if (!m_otherPoints.empty()) {
    auto* key = new QScatterSeries;
    key->setName(m_otherName);
    key->setMarkerShape(QScatterSeries::MarkerShapeTriangle);
    key->setMarkerSize(8);
    key->setColor(Qt::gray);
    key->setBorderColor(Qt::gray);
    attach(key);
  }
  for (QLegendMarker* m : c->legend()->markers()) {
    if (m->label().isEmpty()) m->setVisible(false);
  }
  // The ring goes round the stride's first plotted value.
  m_marks.clear();
  for (const TrendPoint& p : m_points) {
    m_marks.emplace_back(p.time_s, p.length_m.value_or(p.speed_mps.value_or(p.duration_s.value_or(0))));
  }
  m_selected = new QScatterSeries;
  m_selected->setColor(Qt::transparent);
  m_selected->setBorderColor(QColor(0xff, 0xa0, 0x00));
  m_selected->setMarkerSize(16);
  attach(m_selected);
  if (!m_points.empty()) {
    double first = m_points.front().time_s, last = m_points.back().time_s;
    if (!m_otherPoints.empty()) {
      first = std::min(first, m_otherPoints.front().time_s);
      last = std::max(last, m_otherPoints.back().time_s);
    }
    x->setRange(first - 1, last + 1);
  }
  y->setRange(0, hi * 1.1);
  followRoundTicks(y, 0, hi * 1.1);
  for (QLegendMarker* m : c->legend()->markers(m_selected)) m->setVisible(false);
}

void StrideTrendChart::highlightStride(std::optional<std::size_t> stride) {
  if (!m_selected) return;
  m_selected->clear();
  if (stride && *stride < m_marks.size()) m_selected->append(m_marks[*stride]);
}

}  // namespace passo

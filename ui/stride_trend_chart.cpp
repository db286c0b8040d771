#include "stride_trend_chart.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>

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

void StrideTrendChart::plot() {
  const std::vector<TrendPoint>& points = m_points;
  QChart* c = chart();
  c->removeAllSeries();
  for (QAbstractAxis* axis : c->axes()) c->removeAxis(axis);
  auto* x = new QValueAxis;
  x->setTitleText(tr("Time (s)"));
  auto* y = new QValueAxis;
  y->setTitleText(tr("m, m/s, s"));
  c->addAxis(x, Qt::AlignBottom);
  c->addAxis(y, Qt::AlignLeft);
  struct Channel {
    QString name;
    QColor colour;
    std::optional<double> TrendPoint::*value;
  };
  const std::array<Channel, 3> channels{{
      {ReportLabels::withUnit("length_m", "m"), QColor(0x1f, 0x5f, 0x99), &TrendPoint::length_m},
      {ReportLabels::withUnit("speed_mps", "m/s"), QColor(0xd3, 0x54, 0x00), &TrendPoint::speed_mps},
      {ReportLabels::withUnit("duration_s", "s"), QColor(0x27, 0x7d, 0x3e), &TrendPoint::duration_s},
  }};
  double lo = 0;
  double hi = 0.1;
  for (const Channel& ch : channels) {
    // A placement that cannot measure a quantity (no length without a leg length) has no series for it.
    if (std::none_of(points.begin(), points.end(), [&](const TrendPoint& p) { return (p.*ch.value).has_value(); }))
      continue;
    auto* used = new QScatterSeries;
    used->setName(ch.name);
    used->setColor(ch.colour);
    used->setBorderColor(ch.colour);
    used->setMarkerSize(7);
    auto* flagged = new QScatterSeries;
    flagged->setColor(Qt::white);
    flagged->setBorderColor(ch.colour);
    flagged->setMarkerSize(7);
    for (const TrendPoint& p : points) {
      const std::optional<double>& v = p.*ch.value;
      if (!v) continue;
      (p.flagged ? flagged : used)->append(p.time_s, *v);
      hi = std::max(hi, *v);
    }
    for (QScatterSeries* s : {used, flagged}) {
      c->addSeries(s);
      s->attachAxis(x);
      s->attachAxis(y);
    }
    // The other foot: the same colours, triangles; its strides in its own summary filled.
    if (m_otherPoints.empty()) continue;
    auto* other = new QScatterSeries;
    auto* otherFlagged = new QScatterSeries;
    for (QScatterSeries* s : {other, otherFlagged}) {
      s->setMarkerShape(QScatterSeries::MarkerShapeTriangle);
      s->setMarkerSize(8);
      s->setBorderColor(ch.colour);
    }
    other->setColor(ch.colour);
    otherFlagged->setColor(Qt::white);
    for (const TrendPoint& p : m_otherPoints) {
      if (const std::optional<double>& v = p.*ch.value) {
        (p.flagged ? otherFlagged : other)->append(p.time_s, *v);
        hi = std::max(hi, *v);
      }
    }
    for (QScatterSeries* s : {other, otherFlagged}) {
      c->addSeries(s);
      s->attachAxis(x);
      s->attachAxis(y);
    }
  }
  if (!m_otherPoints.empty()) {  // one legend entry says what the triangles are
    auto* key = new QScatterSeries;
    key->setName(m_otherName);
    key->setMarkerShape(QScatterSeries::MarkerShapeTriangle);
    key->setMarkerSize(8);
    key->setColor(Qt::gray);
    key->setBorderColor(Qt::gray);
    c->addSeries(key);
    key->attachAxis(x);
    key->attachAxis(y);
  }
  for (QLegendMarker* m : c->legend()->markers()) {
    if (m->label().isEmpty()) m->setVisible(false);
  }
  // The ring goes round the stride's first plotted value.
  m_marks.clear();
  for (const TrendPoint& p : points) {
    m_marks.emplace_back(p.time_s, p.length_m.value_or(p.speed_mps.value_or(p.duration_s.value_or(0))));
  }
  m_selected = new QScatterSeries;
  m_selected->setColor(Qt::transparent);
  m_selected->setBorderColor(QColor(0xff, 0xa0, 0x00));
  m_selected->setMarkerSize(16);
  c->addSeries(m_selected);
  m_selected->attachAxis(x);
  m_selected->attachAxis(y);
  if (!points.empty()) {
    double first = points.front().time_s, last = points.back().time_s;
    if (!m_otherPoints.empty()) {
      first = std::min(first, m_otherPoints.front().time_s);
      last = std::max(last, m_otherPoints.back().time_s);
    }
    x->setRange(first - 1, last + 1);
  }
  y->setRange(lo, hi * 1.1);
  for (QLegendMarker* m : c->legend()->markers(m_selected)) m->setVisible(false);
}

void StrideTrendChart::highlightStride(std::optional<std::size_t> stride) {
  if (!m_selected) return;
  m_selected->clear();
  if (stride && *stride < m_marks.size()) m_selected->append(m_marks[*stride]);
}

}  // namespace passo

#include "signal_chart.h"

#include <QChart>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>

#include "axis_ticks.h"
#include "estimation/decimation.h"

namespace passo {

namespace {
constexpr std::size_t kBucketsPerSeries = 1500;  // about one min/max pair per pixel on a wide screen
}

SignalChart::SignalChart(QWidget* parent) : QChartView(parent) {
  setRenderHint(QPainter::Antialiasing);
  setRubberBand(QChartView::HorizontalRubberBand);
  chart()->legend()->setAlignment(Qt::AlignTop);
  setMinimumHeight(220);
  // One pair of axes for every signal shown, so that a TimeScrollBar stays bound to the time axis.
  m_timeAxis = new QValueAxis;
  m_timeAxis->setTitleText(tr("Time (s)"));
  m_valueAxis = new QValueAxis;
  chart()->addAxis(m_timeAxis, Qt::AlignBottom);
  chart()->addAxis(m_valueAxis, Qt::AlignLeft);
  // A zoom (rubber band, zoomTo, a scroll) redraws the visible stretch from the full signal.
  connect(m_timeAxis, &QValueAxis::rangeChanged, this, &SignalChart::redraw);
  clear();
}

void SignalChart::clear() {
  chart()->removeAllSeries();
  m_series = {};
  m_events.clear();
  m_time.clear();
  for (auto& c : m_channels) c.clear();
  // No signal, no scale (the axes' default 0..1 would be labelled).
  m_timeAxis->setLabelsVisible(false);
  m_valueAxis->setLabelsVisible(false);
  emit extentChanged(0, 0);
}

void SignalChart::setSignal(const std::vector<double>& time_s, const std::vector<Eigen::Vector3d>& values,
                            const QString& title, const QString& unit) {
  QChart* c = chart();
  clear();
  c->setTitle(title);
  m_time = time_s;
  double lo = 0;
  double hi = 0;
  for (int axis = 0; axis < 3; ++axis) {
    auto& channel = m_channels[static_cast<std::size_t>(axis)];
    channel.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) channel[i] = values[i][axis];
    if (!channel.empty()) {
      const auto [mn, mx] = std::minmax_element(channel.begin(), channel.end());
      lo = std::min(lo, *mn);
      hi = std::max(hi, *mx);
    }
  }

  QValueAxis* valueAxis = m_valueAxis;
  valueAxis->setTitleText(unit);
  m_timeAxis->setLabelsVisible(true);
  valueAxis->setLabelsVisible(true);
  const std::array<QString, 3> names{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
  const std::array<QColor, 3> colours{QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0x1f, 0x77, 0xb4)};
  for (std::size_t axis = 0; axis < 3; ++axis) {
    auto* series = new QLineSeries;
    series->setName(names[axis]);
    series->setPen(QPen(colours[axis], 1.2));
    c->addSeries(series);
    series->attachAxis(m_timeAxis);
    series->attachAxis(valueAxis);
    m_series[axis] = series;
  }
  const double margin = 0.05 * std::max(1e-9, hi - lo);
  valueAxis->setRange(lo - margin, hi + margin);
  valueAxis->applyNiceNumbers();
  valueAxis->setLabelFormat(
      labelFormatForStep((valueAxis->max() - valueAxis->min()) / std::max(1, valueAxis->tickCount() - 1)));
  if (!m_time.empty()) {
    m_timeAxis->setRange(m_time.front(), m_time.back());
    emit extentChanged(m_time.front(), m_time.back());
    redraw(m_time.front(), m_time.back());
  }
}

void SignalChart::redraw(double from_s, double to_s) {
  followRoundTicks(m_timeAxis, from_s, to_s);
  if (m_time.empty() || !m_series[0]) return;
  const auto [first, last] = visibleSamples(m_time, from_s, to_s);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    QList<QPointF> points;
    const auto& channel = m_channels[axis];
    for (std::size_t i : minMaxDecimate(channel, first, last, kBucketsPerSeries))
      points.append({m_time[i], channel[i]});
    m_series[axis]->replace(points);
  }
}

void SignalChart::setEvents(const std::vector<EventMarks>& kinds) {
  for (QScatterSeries* old : m_events) {
    chart()->removeSeries(old);
    delete old;
  }
  m_events.clear();
  if (m_time.empty()) return;
  const double top = m_valueAxis->max();  // on the edge, where they never hide the signal's peaks
  for (const EventMarks& kind : kinds) {
    auto* series = new QScatterSeries;
    series->setName(kind.name);
    series->setMarkerShape(QScatterSeries::MarkerShapeTriangle);
    series->setMarkerSize(9);
    series->setColor(kind.colour);
    series->setBorderColor(kind.colour);
    for (double t : kind.times_s) series->append(t, top);
    chart()->addSeries(series);
    series->attachAxis(m_timeAxis);
    series->attachAxis(m_valueAxis);
    m_events.push_back(series);
  }
}

int SignalChart::eventMarkerCount() const {
  int count = 0;
  for (const QScatterSeries* series : m_events) count += static_cast<int>(series->count());
  return count;
}

std::pair<double, double> SignalChart::visibleRange_s() const {
  return m_time.empty() ? std::pair{0.0, 0.0} : std::pair{m_timeAxis->min(), m_timeAxis->max()};
}

void SignalChart::zoomTo(double from_s, double to_s) {
  m_timeAxis->setRange(from_s, to_s);
}

int SignalChart::seriesPointCount() const {
  int count = 0;
  for (QAbstractSeries* series : chart()->series()) {
    if (auto* line = qobject_cast<QLineSeries*>(series)) count += static_cast<int>(line->count());
  }
  return count;
}

}  // namespace passo

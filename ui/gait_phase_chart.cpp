#include "gait_phase_chart.h"

#include <QAreaSeries>
#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <numbers>

#include "axis_ticks.h"
#include "chart_text_fit.h"
#include "estimation/decimation.h"
#include "event_colours.h"

namespace passo {

namespace {
constexpr std::size_t kBuckets = 2000;
constexpr double kDeg = 180.0 / std::numbers::pi;
// The plot opens at the walking, not at the standing before and after it (the demo's strides took 19 of
// its 50 s across), and a walk of more strides than kWholeWalkStrides at its first kOpeningStrides: a
// dozen or two strides with their four events each keep their markers apart across the half-width pane
// (about 450 px).
constexpr std::size_t kWholeWalkStrides = 20;
constexpr std::size_t kOpeningStrides = 12;
// The foot's events: heel strike, foot-flat, heel-off, toe-off; a shape each as well as a colour, so that
// they are told apart without colour too.
const std::array<QColor, 4> kEventColours{event_colours::kHeelStrike, event_colours::kFootFlat, event_colours::kHeelOff,
                                          event_colours::kToeOff};
const std::array<QScatterSeries::MarkerShape, 4> kEventShapes{
    QScatterSeries::MarkerShapeCircle, QScatterSeries::MarkerShapeRectangle,
    QScatterSeries::MarkerShapeRotatedRectangle, QScatterSeries::MarkerShapeTriangle};
using event_colours::kLeftContact;
using event_colours::kRightContact;
using event_colours::kUnknownSideContact;

void colour(QScatterSeries* s, const QColor& c) {
  s->setColor(c);
  s->setBorderColor(c);
}
}  // namespace

GaitPhaseChart::GaitPhaseChart(QWidget* parent) : QChartView(parent) {
  setRenderHint(QPainter::Antialiasing);
  setRubberBand(QChartView::HorizontalRubberBand);
  setMinimumHeight(220);
  QChart* c = chart();
  c->setTitle(tr("Gait phases: foot pitch rate, stance shaded"));
  c->legend()->setAlignment(Qt::AlignTop);
  c->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);  // the events' shapes, not squares
  m_legendFont = c->legend()->font();
  m_titleFont = c->titleFont();
  c->setMargins(QMargins(4, 4, 4, 4));

  m_time = new QValueAxis;
  m_time->setTitleText(tr("Time (s)"));
  m_value = new QValueAxis;
  m_value->setTitleText(tr("deg/s"));
  m_value->setLabelFormat(QStringLiteral("%.0f"));
  c->addAxis(m_time, Qt::AlignBottom);
  c->addAxis(m_value, Qt::AlignLeft);
  connect(m_time, &QValueAxis::rangeChanged, this, &GaitPhaseChart::redraw);

  auto attach = [&](QAbstractSeries* s) {
    c->addSeries(s);
    s->attachAxis(m_time);
    s->attachAxis(m_value);
  };
  m_stance = new QAreaSeries(new QLineSeries(this), new QLineSeries(this));
  m_stance->setName(tr("stance"));
  m_stance->setColor(QColor(0x1f, 0x77, 0xb4, 45));
  m_stance->setBorderColor(Qt::transparent);
  attach(m_stance);
  m_highlight = new QAreaSeries(new QLineSeries(this), new QLineSeries(this));
  m_highlight->setName(tr("selected stride"));
  m_highlight->setColor(QColor(0xff, 0xc1, 0x07, 70));
  m_highlight->setBorderColor(QColor(0xff, 0xa0, 0x00));
  attach(m_highlight);
  m_rate = new QLineSeries;
  m_rate->setName(tr("pitch rate"));
  m_rate->setPen(QPen(QColor(0x20, 0x24, 0x2a), 1.2));
  attach(m_rate);
  for (std::size_t i = 0; i < 4; ++i) {
    m_events[i] = new QScatterSeries;
    m_events[i]->setMarkerSize(8);
    m_events[i]->setMarkerShape(kEventShapes[i]);
    attach(m_events[i]);
  }
  nameSeries(true, false);
  // The legend names the events; the shading and the line explain themselves in the title.
  for (QAbstractSeries* s : std::initializer_list<QAbstractSeries*>{m_stance, m_highlight, m_rate}) {
    for (QLegendMarker* m : c->legend()->markers(s)) m->setVisible(false);
  }
  m_time->setLabelsVisible(false);  // until there is a signal (clear)
  m_value->setLabelsVisible(false);
}

// The visible stretch of the pitch rate from the full signal: an hour zoomed to a stride shows every sample.
void GaitPhaseChart::redraw(double from_s, double to_s) {
  followRoundTicks(m_time, from_s, to_s);
  if (m_t.empty()) return;
  const auto [first, last] = visibleSamples(m_t, from_s, to_s);
  QList<QPointF> points;
  for (std::size_t i : minMaxDecimate(m_values, first, last, kBuckets)) points.append(QPointF(m_t[i], m_values[i]));
  m_rate->replace(points);
}

int GaitPhaseChart::ratePointCount() const {
  return static_cast<int>(m_rate->count());
}

void GaitPhaseChart::clear() {
  m_t.clear();
  m_values.clear();
  m_rate->clear();
  m_stance->upperSeries()->clear();
  m_stance->lowerSeries()->clear();
  m_highlight->upperSeries()->clear();
  m_highlight->lowerSeries()->clear();
  for (QScatterSeries* s : m_events) s->clear();
  m_strideSpans.clear();
  emit extentChanged(0, 0);
  // No signal, no scale: the axes' default 0..1 in whole numbers read "0 0 1 1 1".
  m_time->setLabelsVisible(false);
  m_value->setLabelsVisible(false);
}

// The plotted signal, and the value axis around it with 0 in view (the events sit on either side).
void GaitPhaseChart::setSignal(std::vector<double> time_s, std::vector<double> values) {
  m_t = std::move(time_s);
  m_values = std::move(values);
  m_time->setLabelsVisible(true);
  m_value->setLabelsVisible(true);
  const auto [mn, mx] = std::minmax_element(m_values.begin(), m_values.end());
  m_lo = std::min(0.0, *mn);
  m_hi = std::max(0.0, *mx);
  const double margin = 0.08 * std::max(1.0, m_hi - m_lo);
  m_lo -= margin;
  m_hi += margin;
  m_value->setRange(m_lo, m_hi);
  m_value->applyNiceNumbers();  // the shading spans the axis exactly
  m_lo = m_value->min();
  m_hi = m_value->max();
}

// The foot's four events, or a segment's initial contacts (left and right when the sides are known) and
// final contacts: names, colours and legend follow.
void GaitPhaseChart::nameSeries(bool foot, bool sides) {
  for (std::size_t i = 0; i < 4; ++i) colour(m_events[i], kEventColours[i]);
  if (foot) {
    m_events[0]->setName(tr("heel strike"));
    m_events[1]->setName(tr("foot-flat"));
    m_events[2]->setName(tr("heel-off"));
    m_events[3]->setName(tr("toe-off"));
  } else {
    m_events[0]->setName(sides ? tr("initial contact, left") : tr("initial contact"));
    m_events[1]->setName(tr("initial contact, right"));
    m_events[2]->setName(tr("initial contact, side unknown"));
    m_events[3]->setName(tr("final contact"));
    if (sides) {
      colour(m_events[0], kLeftContact);
      colour(m_events[1], kRightContact);
      colour(m_events[2], kUnknownSideContact);
    }
  }
  const std::array<bool, 4> shown{true, foot || sides, foot, true};
  for (std::size_t i = 0; i < 4; ++i) showEvents(i, shown[i]);
  fitLegend();
}

void GaitPhaseChart::resizeEvent(QResizeEvent* event) {
  QChartView::resizeEvent(event);
  fitLegend();
}

void GaitPhaseChart::fitLegend() {
  QString names;  // the visible markers' labels, with room for each marker and the gaps
  for (QLegendMarker* m : chart()->legend()->markers()) {
    if (m->isVisible()) names += m->label() + QStringLiteral("      ");
  }
  chart()->legend()->setFont(fontThatFits(m_legendFont, names, width() - 40));
  chart()->setTitleFont(fontThatFits(m_titleFont, chart()->title(), width() - 40));
}

void GaitPhaseChart::showEvents(std::size_t series, bool shown) {
  m_events[series]->setVisible(shown);
  for (QLegendMarker* m : chart()->legend()->markers(m_events[series])) m->setVisible(shown);
}

void GaitPhaseChart::setAnalysis(const FootAnalysis& a) {
  clear();
  const auto& t = a.navigation.time_s;
  if (t.empty() || a.pitchRate_radps.size() != t.size()) return;
  std::vector<double> rateDeg(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) rateDeg[i] = a.pitchRate_radps[i] * kDeg;
  setSignal(t, std::move(rateDeg));
  nameSeries(true, false);
  chart()->setTitle(tr("Gait phases: foot pitch rate, stance shaded"));
  fitLegend();
  m_rate->setName(tr("pitch rate"));
  m_value->setTitleText(tr("deg/s"));
  const std::vector<double>& rate = m_values;

  // Stance, heel strike to toe-off (foot-flat to heel-off where an event is missing), as a step function.
  QList<QPointF> upper;
  std::array<QList<QPointF>, 4> markers;
  auto at = [&](double time) {
    return rate[std::min(t.size() - 1,
                         static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), time) - t.begin()))];
  };
  for (const StanceEvents& e : a.events) {
    const double from = e.heelStrike_s.value_or(e.footFlat_s);
    const double to = e.toeOff_s.value_or(e.heelOff_s);
    upper << QPointF(from, m_lo) << QPointF(from, m_hi) << QPointF(to, m_hi) << QPointF(to, m_lo);
    if (e.heelStrike_s) markers[0].append(QPointF(*e.heelStrike_s, at(*e.heelStrike_s)));
    markers[1].append(QPointF(e.footFlat_s, at(e.footFlat_s)));
    markers[2].append(QPointF(e.heelOff_s, at(e.heelOff_s)));
    if (e.toeOff_s) markers[3].append(QPointF(*e.toeOff_s, at(*e.toeOff_s)));
  }
  m_stance->upperSeries()->replace(upper);
  m_stance->lowerSeries()->replace({QPointF(t.front(), m_lo), QPointF(t.back(), m_lo)});
  for (std::size_t i = 0; i < 4; ++i) m_events[i]->replace(markers[i]);
  for (const StrideResult& s : a.strides) m_strideSpans.emplace_back(s.start_s, s.end_s);
  showOpening(t.front(), t.back());
}

void GaitPhaseChart::setSegmentAnalysis(const SegmentAnalysis& a) {
  clear();
  const auto& t = a.signalTime_s;
  if (t.empty() || a.signal.size() != t.size()) return;
  // The legs' signal is an angular rate (rad/s, shown in deg/s), the lower back's an acceleration.
  const bool trunk = a.placement == "waist";
  std::vector<double> values = a.signal;
  if (!trunk) {
    for (double& v : values) v *= kDeg;
  }
  setSignal(t, std::move(values));
  const bool sides = std::any_of(a.initialContactSides.begin(), a.initialContactSides.end(),
                                 [](Side s) { return s != Side::Unknown; });
  nameSeries(false, sides);
  const bool stance = !a.finalContacts_s.empty();
  chart()->setTitle(trunk    ? tr("Gait events: vertical acceleration of the lower back")
                    : stance ? tr("Gait events: sagittal angular rate of the shank, stance shaded")
                             : tr("Gait events: sagittal angular rate of the thigh"));
  fitLegend();
  m_value->setTitleText(trunk ? tr("m/s²") : tr("deg/s"));
  auto at = [&](double time) {
    return m_values[std::min(t.size() - 1,
                             static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), time) - t.begin()))];
  };
  QList<QPointF> left, right, unknown, final, upper;  // without any side every initial contact goes in `left`
  for (std::size_t i = 0; i < a.initialContacts_s.size(); ++i) {
    const double c = a.initialContacts_s[i];
    const Side side = i < a.initialContactSides.size() ? a.initialContactSides[i] : Side::Unknown;
    (!sides || side == Side::Left ? left : side == Side::Right ? right : unknown).append(QPointF(c, at(c)));
  }
  for (double c : a.finalContacts_s) final.append(QPointF(c, at(c)));
  for (const SegmentStride& s : a.strides) {
    m_strideSpans.emplace_back(s.start_s, s.end_s);
    // The shank's stance: from the stride's first initial contact to its final contact.
    if (s.toeOff_s)
      upper << QPointF(s.start_s, m_lo) << QPointF(s.start_s, m_hi) << QPointF(*s.toeOff_s, m_hi)
            << QPointF(*s.toeOff_s, m_lo);
  }
  m_events[0]->replace(left);
  m_events[1]->replace(right);
  m_events[2]->replace(unknown);
  m_events[3]->replace(final);
  // A leg's sensor sees one side: only the series that have contacts are named.
  for (std::size_t i = 0; i < 4; ++i) showEvents(i, m_events[i]->count() > 0);
  m_stance->upperSeries()->replace(upper);
  m_stance->lowerSeries()->replace({QPointF(t.front(), m_lo), QPointF(t.back(), m_lo)});
  showOpening(t.front(), t.back());
}

void GaitPhaseChart::showOpening(double from_s, double to_s) {
  m_time->setRange(from_s, to_s);
  emit extentChanged(m_time->min(), m_time->max());
  if (!m_strideSpans.empty()) {
    // From a little before the first stride to the end of the last one in view, with the same margin. A
    // partial stride (the first, from standing; the last, into standing) spans the standing too: it counts
    // for a typical stride's duration at most.
    const std::size_t shown = m_strideSpans.size() > kWholeWalkStrides ? kOpeningStrides : m_strideSpans.size();
    std::vector<double> durations;
    for (const auto& [from, to] : m_strideSpans) durations.push_back(to - from);
    std::nth_element(durations.begin(), durations.begin() + durations.size() / 2, durations.end());
    const double typical = durations[durations.size() / 2];
    const double first = std::max(m_strideSpans.front().first, m_strideSpans.front().second - typical);
    const double last = std::min(m_strideSpans[shown - 1].second, m_strideSpans[shown - 1].first + typical);
    const double margin = 0.05 * (last - first);
    m_time->setRange(std::max(m_time->min(), first - margin), std::min(m_time->max(), last + margin));
  }
  redraw(m_time->min(), m_time->max());
}

void GaitPhaseChart::highlightStride(std::optional<std::size_t> stride) {
  m_highlight->upperSeries()->clear();
  m_highlight->lowerSeries()->clear();
  if (!stride || *stride >= m_strideSpans.size()) return;
  const auto [from, to] = m_strideSpans[*stride];
  m_highlight->upperSeries()->replace({QPointF(from, m_hi), QPointF(to, m_hi)});
  m_highlight->lowerSeries()->replace({QPointF(from, m_lo), QPointF(to, m_lo)});
  const double pad = 0.6 * (to - from);
  m_time->setRange(from - pad, to + pad);
}

std::pair<double, double> GaitPhaseChart::visibleTimeRange() const {
  return {m_time->min(), m_time->max()};
}

int GaitPhaseChart::eventMarkerCount() const {
  int n = 0;
  for (QScatterSeries* s : m_events) n += static_cast<int>(s->count());
  return n;
}

}  // namespace passo

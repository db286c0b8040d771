#include "live_chart.h"

#include <QChart>
#include <QLineSeries>
#include <QValueAxis>

#include <algorithm>
#include <vector>

#include "axis_ticks.h"
#include "estimation/decimation.h"

namespace passo {

namespace {
constexpr double kWindowS = 10;
constexpr std::size_t kBuckets = 800;
}  // namespace

LiveChart::LiveChart(const QString& title, const QString& unit, double range, QWidget* parent)
    : QChartView(parent), m_range(range) {
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(160);
  chart()->setTitle(title);
  chart()->legend()->setAlignment(Qt::AlignRight);
  chart()->setMargins(QMargins(2, 2, 2, 2));
  m_time = new QValueAxis;
  m_time->setTitleText(tr("Device time (s)"));
  m_time->setRange(0, kWindowS);
  m_value = new QValueAxis;
  m_value->setTitleText(unit);
  m_value->setRange(-range, range);
  followRoundTicks(m_time, 0, kWindowS);
  followRoundTicks(m_value, -range, range);
  chart()->addAxis(m_time, Qt::AlignBottom);
  chart()->addAxis(m_value, Qt::AlignLeft);
  const std::array<QColor, 3> colours{QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0x1f, 0x77, 0xb4)};
  const std::array<QString, 3> names{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
  for (std::size_t a = 0; a < 3; ++a) {
    m_series[a] = new QLineSeries;
    m_series[a]->setName(names[a]);
    m_series[a]->setPen(QPen(colours[a], 1.2));
    chart()->addSeries(m_series[a]);
    m_series[a]->attachAxis(m_time);
    m_series[a]->attachAxis(m_value);
  }
}

void LiveChart::append(double time_s, const Eigen::Vector3d& value) {
  m_samples.emplace_back(time_s, value);
  while (m_samples.back().first - m_samples.front().first > kWindowS) m_samples.pop_front();
  m_dirty = true;
}

void LiveChart::clear() {
  m_samples.clear();
  for (QLineSeries* s : m_series) s->clear();
  m_dirty = false;
}

bool LiveChart::redraw() {
  if (!m_dirty || m_samples.empty()) return false;
  m_dirty = false;
  double peak = m_range;
  for (std::size_t a = 0; a < 3; ++a) {
    std::vector<double> channel(m_samples.size());
    for (std::size_t i = 0; i < m_samples.size(); ++i) channel[i] = m_samples[i].second[static_cast<int>(a)];
    QList<QPointF> points;
    for (std::size_t i : minMaxDecimate(channel, kBuckets)) {
      points.append(QPointF(m_samples[i].first, channel[i]));
      peak = std::max(peak, std::abs(channel[i]));
    }
    m_series[a]->replace(points);
  }
  const double end = m_samples.back().first;
  m_time->setRange(std::max(0.0, end - kWindowS), std::max(kWindowS, end));
  m_value->setRange(-peak, peak);                          // grows for a stronger signal, never jitters smaller
  followRoundTicks(m_time, m_time->min(), m_time->max());  // whole seconds that scroll with the signal
  followRoundTicks(m_value, -peak, peak);
  m_range = peak;
  return true;
}

int LiveChart::pointCount() const {
  int n = 0;
  for (QLineSeries* s : m_series) n += static_cast<int>(s->count());
  return n;
}

}  // namespace passo

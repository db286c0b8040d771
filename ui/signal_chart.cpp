#include "signal_chart.h"

#include <QChart>
#include <QLineSeries>
#include <QValueAxis>

#include <algorithm>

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
}

void SignalChart::clear() {
  chart()->removeAllSeries();
}

void SignalChart::setSignal(const std::vector<double>& time_s, const std::vector<Eigen::Vector3d>& values,
                            const QString& title, const QString& unit) {
  QChart* c = chart();
  c->removeAllSeries();
  for (QAbstractAxis* axis : c->axes()) c->removeAxis(axis);
  c->setTitle(title);

  auto* timeAxis = new QValueAxis;
  timeAxis->setTitleText(tr("Time (s)"));
  auto* valueAxis = new QValueAxis;
  valueAxis->setTitleText(unit);
  c->addAxis(timeAxis, Qt::AlignBottom);
  c->addAxis(valueAxis, Qt::AlignLeft);

  const std::array<QString, 3> names{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
  const std::array<QColor, 3> colours{QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0x1f, 0x77, 0xb4)};
  double lo = 0;
  double hi = 0;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> channel(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) channel[i] = values[i][axis];
    QList<QPointF> points;
    for (std::size_t i : minMaxDecimate(channel, kBucketsPerSeries)) {
      points.append(QPointF(time_s[i], channel[i]));
      lo = std::min(lo, channel[i]);
      hi = std::max(hi, channel[i]);
    }
    auto* series = new QLineSeries;
    series->setName(names[static_cast<std::size_t>(axis)]);
    series->setPen(QPen(colours[static_cast<std::size_t>(axis)], 1.2));
    series->replace(points);
    c->addSeries(series);
    series->attachAxis(timeAxis);
    series->attachAxis(valueAxis);
  }
  if (!time_s.empty()) timeAxis->setRange(time_s.front(), time_s.back());
  const double margin = 0.05 * std::max(1e-9, hi - lo);
  valueAxis->setRange(lo - margin, hi + margin);
  valueAxis->applyNiceNumbers();
}

int SignalChart::seriesPointCount() const {
  int count = 0;
  for (QAbstractSeries* series : chart()->series()) {
    if (auto* line = qobject_cast<QLineSeries*>(series)) count += static_cast<int>(line->count());
  }
  return count;
}

}  // namespace passo

#include "visits_view.h"

#include <QChart>
#include <QChartView>
#include <QDateTime>
#include <QDateTimeAxis>
#include <QHeaderView>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>

#include <functional>

#include "estimation/report_values.h"
#include "report_labels.h"

namespace passo {

namespace {

struct TrendKey {
  const char* key;
  const char* unit;
  int decimals;
  QColor colour;
  bool rightAxis;
};

const std::array<TrendKey, 4> kKeys{{
    {"speed_mps", "m/s", 2, QColor(0xd3, 0x54, 0x00), false},
    {"stride_length_m", "m", 2, QColor(0x1f, 0x5f, 0x99), false},
    {"stride_time_s", "s", 2, QColor(0x27, 0x7d, 0x3e), false},
    {"cadence_strides_per_min", "strides/min", 1, QColor(0x8e, 0x44, 0xad), true},
}};

// Left / right over the visits (a rehabilitation's asymmetry): the symmetry index of these, where measured.
const std::array<const char*, 2> kSymmetryKeys{"stride_length_m", "step_time_s"};

// A visit's date as the chart's x (ms since the epoch); none when the stored date is not ISO 8601.
std::optional<double> visitTime(const Visit& visit) {
  const QDateTime date = QDateTime::fromString(QString::fromStdString(visit.session.date), Qt::ISODate);
  if (!date.isValid()) return std::nullopt;
  return static_cast<double>(date.toMSecsSinceEpoch());
}

// The dates' axis: a week either side of the visits.
QDateTimeAxis* visitAxis(const std::vector<Visit>& visits) {
  auto* time = new QDateTimeAxis;
  time->setFormat(QStringLiteral("yyyy-MM-dd"));
  time->setTitleText(VisitsView::tr("Visit"));
  time->setTickCount(std::clamp(static_cast<int>(visits.size()) + 1, 2, 6));
  std::optional<double> first;
  std::optional<double> last;
  for (const Visit& v : visits) {
    const auto t = visitTime(v);
    if (!t) continue;
    first = first ? std::min(*first, *t) : *t;
    last = last ? std::max(*last, *t) : *t;
  }
  if (first) {
    time->setRange(QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(*first)).addDays(-7),
                   QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(*last)).addDays(7));
  }
  return time;
}

// One quantity over the visits: a point at each dated visit that has it.
QLineSeries* visitSeries(const std::vector<Visit>& visits, const QString& name, const QColor& colour,
                         const std::function<std::optional<double>(const Visit&)>& value) {
  auto* series = new QLineSeries;
  series->setName(name);
  series->setPen(QPen(colour, 2));
  series->setPointsVisible(true);
  for (const Visit& visit : visits) {
    const std::optional<double> v = value(visit);
    const auto t = visitTime(visit);
    if (v && t) series->append(*t, *v);
  }
  return series;
}

void clearChart(QChart* c) {
  c->removeAllSeries();
  for (QAbstractAxis* axis : c->axes()) c->removeAxis(axis);
}

int pointCount(const QChartView* view) {
  int n = 0;
  for (QAbstractSeries* s : view->chart()->series()) {
    if (auto* line = qobject_cast<QLineSeries*>(s); line && line->pointsVisible()) n += static_cast<int>(line->count());
  }
  return n;
}

}  // namespace

VisitsView::VisitsView(QWidget* parent) : QWidget(parent) {
  m_table = new QTableWidget;
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->verticalHeader()->setVisible(false);
  m_chart = new QChartView;
  m_chart->setRenderHint(QPainter::Antialiasing);
  m_chart->chart()->setTitle(tr("Key parameters over the visits"));
  m_symmetryChart = new QChartView;
  m_symmetryChart->setRenderHint(QPainter::Antialiasing);
  m_symmetryChart->chart()->setTitle(
      tr("Left / right symmetry index over the visits (%: + the left greater, 0 symmetric)"));
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(m_chart);
  split->addWidget(m_symmetryChart);
  split->addWidget(m_table);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->setStretchFactor(2, 1);
  split->setSizes({400, 260, 160});  // in proportion: the table scrolls, the plots need the height
  // Small enough for Review to fit a 1366 x 768 laptop's screen (at 260 and 220 this tab set its height).
  m_chart->setMinimumHeight(200);
  m_symmetryChart->setMinimumHeight(170);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split);
}

int VisitsView::visitCount() const {
  return m_table->rowCount();
}

int VisitsView::trendPointCount() const {
  return pointCount(m_chart);
}

int VisitsView::symmetryPointCount() const {
  return m_symmetryChart->isHidden() ? 0 : pointCount(m_symmetryChart);
}

void VisitsView::setVisits(const std::vector<Visit>& visits) {
  fillTrendChart(visits);
  fillSymmetryChart(visits);
  fillTable(visits);
}

void VisitsView::fillTrendChart(const std::vector<Visit>& visits) {
  QChart* c = m_chart->chart();
  clearChart(c);
  auto* time = visitAxis(visits);
  auto* left = new QValueAxis;
  left->setTitleText(tr("m, m/s, s"));
  auto* right = new QValueAxis;
  right->setTitleText(ReportLabels::unit("strides/min"));
  c->addAxis(time, Qt::AlignBottom);
  c->addAxis(left, Qt::AlignLeft);
  c->addAxis(right, Qt::AlignRight);
  double leftHi = 0.1;
  double rightHi = 1;
  for (const TrendKey& k : kKeys) {
    QLineSeries* series = visitSeries(visits, ReportLabels::parameter(k.key), k.colour,
                                      [&](const Visit& v) { return visitValue(v, k.key); });
    double& hi = k.rightAxis ? rightHi : leftHi;
    for (const QPointF& point : series->points()) hi = std::max(hi, point.y());
    c->addSeries(series);
    series->attachAxis(time);
    series->attachAxis(k.rightAxis ? right : left);
  }
  left->setRange(0, leftHi * 1.15);
  right->setRange(0, rightHi * 1.15);
}

// The symmetry index (Robinson et al. 1987: 100 (L - R) / mean) of each visit where it was measured, about
// a zero line, on a range symmetric about it so that a side's excess reads the same either way. Hidden when
// no visit measured one (a single sensor on one foot, a leg segment).
void VisitsView::fillSymmetryChart(const std::vector<Visit>& visits) {
  QChart* c = m_symmetryChart->chart();
  clearChart(c);
  auto* time = visitAxis(visits);
  auto* index = new QValueAxis;
  index->setTitleText(tr("SI (%)"));
  index->setTickCount(5);
  index->setLabelFormat(QStringLiteral("%.0f"));
  c->addAxis(time, Qt::AlignBottom);
  c->addAxis(index, Qt::AlignLeft);
  double largest = 0;
  bool measured = false;
  for (std::size_t k = 0; k < kSymmetryKeys.size(); ++k) {
    // Stride length's colour, then stride time's for step time.
    QLineSeries* series = visitSeries(visits, ReportLabels::parameter(kSymmetryKeys[k]), kKeys[k + 1].colour,
                                      [&](const Visit& v) { return visitSymmetryIndex(v, kSymmetryKeys[k]); });
    for (const QPointF& point : series->points()) largest = std::max(largest, std::abs(point.y()));
    measured = measured || series->count() > 0;
    c->addSeries(series);
    series->attachAxis(time);
    series->attachAxis(index);
  }
  const double range = std::max(10.0, std::ceil(largest * 1.2 / 10) * 10);  // ticks at round tens
  index->setRange(-range, range);
  auto* zero = new QLineSeries;
  zero->setName(tr("symmetric"));
  zero->setPen(QPen(Qt::gray, 1, Qt::DashLine));
  zero->append(static_cast<double>(time->min().toMSecsSinceEpoch()), 0);
  zero->append(static_cast<double>(time->max().toMSecsSinceEpoch()), 0);
  c->addSeries(zero);
  zero->attachAxis(time);
  zero->attachAxis(index);
  for (QLegendMarker* marker : c->legend()->markers(zero)) marker->setVisible(false);
  m_symmetryChart->setVisible(measured);
}

void VisitsView::fillTable(const std::vector<Visit>& visits) {
  QStringList header{tr("Date"), tr("Protocol")};
  for (const TrendKey& k : kKeys) header << ReportLabels::withUnit(k.key, k.unit);
  for (const char* key : kSymmetryKeys) header << tr("%1, left / right (SI %)").arg(ReportLabels::parameter(key));
  header << tr("Algorithm");
  m_table->clear();
  m_table->setColumnCount(static_cast<int>(header.size()));
  m_table->setHorizontalHeaderLabels(header);
  m_table->setRowCount(static_cast<int>(visits.size()));
  for (std::size_t row = 0; row < visits.size(); ++row) {
    const Visit& v = visits[row];
    const int r = static_cast<int>(row);
    m_table->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(v.session.date)));
    m_table->setItem(r, 1, new QTableWidgetItem(ReportLabels::protocol(v.session.protocol)));
    for (std::size_t k = 0; k < kKeys.size(); ++k) {
      const QString text = v.summary
                               ? QString::fromStdString(formatValue(visitValue(v, kKeys[k].key), kKeys[k].decimals))
                               : tr("not analysed");
      m_table->setItem(r, static_cast<int>(k) + 2, new QTableWidgetItem(text));
    }
    for (std::size_t k = 0; k < kSymmetryKeys.size(); ++k) {
      const std::optional<double> index = visitSymmetryIndex(v, kSymmetryKeys[k]);
      m_table->setItem(r, static_cast<int>(kKeys.size() + k) + 2,
                       new QTableWidgetItem(index ? QString::number(*index, 'f', 1) : QStringLiteral("—")));
    }
    m_table->setItem(r, static_cast<int>(kKeys.size() + kSymmetryKeys.size()) + 2,
                     new QTableWidgetItem(QString::fromStdString(v.algorithmVersion)));
  }
  m_table->resizeColumnsToContents();
}

}  // namespace passo

#include "visits_view.h"

#include <QChart>
#include <QChartView>
#include <QDateTime>
#include <QDateTimeAxis>
#include <QHeaderView>
#include <QLineSeries>
#include <QScatterSeries>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>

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

}  // namespace

VisitsView::VisitsView(QWidget* parent) : QWidget(parent) {
  m_table = new QTableWidget;
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->verticalHeader()->setVisible(false);
  m_chart = new QChartView;
  m_chart->setRenderHint(QPainter::Antialiasing);
  m_chart->chart()->setTitle(tr("Key parameters over the visits"));
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(m_chart);
  split->addWidget(m_table);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 1);
  m_chart->setMinimumHeight(260);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split);
}

int VisitsView::visitCount() const {
  return m_table->rowCount();
}

int VisitsView::trendPointCount() const {
  int n = 0;
  for (QAbstractSeries* s : m_chart->chart()->series()) {
    if (auto* line = qobject_cast<QLineSeries*>(s)) n += static_cast<int>(line->count());
  }
  return n;
}

void VisitsView::setVisits(const std::vector<Visit>& visits) {
  QStringList header{tr("Date"), tr("Protocol")};
  for (const TrendKey& k : kKeys) header << ReportLabels::withUnit(k.key, k.unit);
  for (const char* key : kSymmetryKeys) header << tr("%1, left / right (SI %)").arg(ReportLabels::parameter(key));
  header << tr("Algorithm");
  m_table->clear();
  m_table->setColumnCount(static_cast<int>(header.size()));
  m_table->setHorizontalHeaderLabels(header);
  m_table->setRowCount(static_cast<int>(visits.size()));

  QChart* c = m_chart->chart();
  c->removeAllSeries();
  for (QAbstractAxis* axis : c->axes()) c->removeAxis(axis);
  auto* time = new QDateTimeAxis;
  time->setFormat(QStringLiteral("yyyy-MM-dd"));
  time->setTitleText(tr("Visit"));
  time->setTickCount(std::clamp(static_cast<int>(visits.size()) + 1, 2, 6));
  auto* left = new QValueAxis;
  left->setTitleText(tr("m, m/s, s"));
  auto* right = new QValueAxis;
  right->setTitleText(ReportLabels::unit("strides/min"));
  c->addAxis(time, Qt::AlignBottom);
  c->addAxis(left, Qt::AlignLeft);
  c->addAxis(right, Qt::AlignRight);

  double leftHi = 0.1;
  double rightHi = 1;
  QDateTime first;
  QDateTime last;
  for (const TrendKey& k : kKeys) {
    auto* series = new QLineSeries;
    series->setName(ReportLabels::parameter(k.key));
    series->setPen(QPen(k.colour, 2));
    series->setPointsVisible(true);
    for (std::size_t row = 0; row < visits.size(); ++row) {
      const QDateTime date = QDateTime::fromString(QString::fromStdString(visits[row].session.date), Qt::ISODate);
      const std::optional<double> v = visitValue(visits[row], k.key);
      if (!v || !date.isValid()) continue;
      series->append(static_cast<double>(date.toMSecsSinceEpoch()), *v);
      (k.rightAxis ? rightHi : leftHi) = std::max(k.rightAxis ? rightHi : leftHi, *v);
      if (!first.isValid() || date < first) first = date;
      if (!last.isValid() || date > last) last = date;
    }
    c->addSeries(series);
    series->attachAxis(time);
    series->attachAxis(k.rightAxis ? right : left);
  }
  left->setRange(0, leftHi * 1.15);
  right->setRange(0, rightHi * 1.15);
  if (first.isValid()) time->setRange(first.addDays(-7), last.addDays(7));

  for (std::size_t row = 0; row < visits.size(); ++row) {
    const Visit& v = visits[row];
    const int r = static_cast<int>(row);
    m_table->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(v.session.date)));
    m_table->setItem(r, 1, new QTableWidgetItem(QString::fromStdString(v.session.protocol)));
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

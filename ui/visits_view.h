#pragma once

#include <QWidget>

#include <vector>

#include "io/visit_history.h"

class QChartView;
class QTableWidget;

namespace passo {

// A patient's visits: one row per session (date, protocol, key parameters of its latest analysis) and
// trend plots of speed, stride length and cadence over the dates.
class VisitsView : public QWidget {
  Q_OBJECT

 public:
  explicit VisitsView(QWidget* parent = nullptr);

  void setVisits(const std::vector<Visit>& visits);
  [[nodiscard]] int visitCount() const;
  [[nodiscard]] int trendPointCount() const;
  [[nodiscard]] const QTableWidget* table() const { return m_table; }

 private:
  QTableWidget* m_table = nullptr;
  QChartView* m_chart = nullptr;
};

}  // namespace passo

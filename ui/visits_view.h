#pragma once

#include <QWidget>

#include <vector>

#include "io/visit_history.h"

class QChartView;
class QTableWidget;

namespace passo {

// A patient's visits: one row per session (date, protocol, key parameters of its latest analysis), trend
// plots of speed, stride length, stride time and cadence over the dates, and of the left / right symmetry
// indices where the sessions measured them (both feet, or the lower back's steps by side).
class VisitsView : public QWidget {
  Q_OBJECT

 public:
  explicit VisitsView(QWidget* parent = nullptr);

  void setVisits(const std::vector<Visit>& visits);
  [[nodiscard]] int visitCount() const;
  [[nodiscard]] int trendPointCount() const;
  [[nodiscard]] int symmetryPointCount() const;  // 0 while the symmetry chart is hidden
  [[nodiscard]] const QTableWidget* table() const { return m_table; }

 private:
  void fillTrendChart(const std::vector<Visit>& visits);
  void fillSymmetryChart(const std::vector<Visit>& visits);
  void fillTable(const std::vector<Visit>& visits);

  QTableWidget* m_table = nullptr;
  QChartView* m_chart = nullptr;
  QChartView* m_symmetryChart = nullptr;
};

}  // namespace passo

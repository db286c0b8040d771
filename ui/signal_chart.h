#pragma once

#include <QChartView>
#include <QString>

#include <Eigen/Core>
#include <vector>

namespace passo {

// A three-axis signal over time (x, y, z in three colours), min/max-decimated so that an hour of data
// stays fluid. Rubber-band zoom with the mouse; right click zooms out.
class SignalChart : public QChartView {
  Q_OBJECT

 public:
  explicit SignalChart(QWidget* parent = nullptr);

  void setSignal(const std::vector<double>& time_s, const std::vector<Eigen::Vector3d>& values, const QString& title,
                 const QString& unit);
  void clear();
  [[nodiscard]] int seriesPointCount() const;
};

}  // namespace passo

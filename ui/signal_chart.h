#pragma once

#include <QChartView>
#include <QColor>
#include <QString>

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace passo {

// A three-axis signal over time (x, y, z in three colours), min/max-decimated to the visible time range
// so that an hour stays fluid and a zoom shows every sample. Rubber-band zoom with the mouse; right click
// zooms out; a TimeScrollBar on timeAxis() pans a zoom along the recording.
class SignalChart : public QChartView {
  Q_OBJECT

 public:
  explicit SignalChart(QWidget* parent = nullptr);

  void setSignal(const std::vector<double>& time_s, const std::vector<Eigen::Vector3d>& values, const QString& title,
                 const QString& unit);
  void clear();
  // Gait events along the top edge of the plot (times from the first sample, as the signal's), one
  // marker series a kind: initial contacts, final contacts. Replaces the events set before.
  struct EventMarks {
    QString name;
    QColor colour;
    std::vector<double> times_s;
  };
  void setEvents(const std::vector<EventMarks>& kinds);
  [[nodiscard]] int eventMarkerCount() const;
  void zoomTo(double from_s, double to_s);
  [[nodiscard]] int seriesPointCount() const;
  [[nodiscard]] std::pair<double, double> visibleRange_s() const;  // the time axis's, {0, 0} when empty
  [[nodiscard]] QValueAxis* timeAxis() const { return m_timeAxis; }

 signals:
  // The time span of the signal set (nothing: from = to).
  void extentChanged(double from_s, double to_s);

 private:
  void redraw(double from_s, double to_s);

  std::vector<double> m_time;
  std::array<std::vector<double>, 3> m_channels;
  std::array<QLineSeries*, 3> m_series{};
  std::vector<QScatterSeries*> m_events;
  QValueAxis* m_timeAxis = nullptr;
  QValueAxis* m_valueAxis = nullptr;
};

}  // namespace passo

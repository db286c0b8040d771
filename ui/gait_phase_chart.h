#pragma once

#include <QChartView>
#include <QFont>

#include <optional>

#include "estimation/foot_analysis.h"
#include "estimation/segment_analysis.h"

class QAreaSeries;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace passo {

// The foot's pitch rate with the gait events (HS, FF, HO, TO) as markers and stance shaded, or a shank's,
// thigh's or lower back's event signal with its contacts; a selected stride is highlighted and zoomed to.
// Min/max-decimated: an hour stays fluid. Rubber-band zoom with the mouse, right click zooms out. It opens
// at the strides, a long walk at its first ones (timeAxis() with a TimeScrollBar pans over the rest): five
// hundred strides across the plot's width had drawn one solid block of signal and markers.
class GaitPhaseChart : public QChartView {
  Q_OBJECT

 public:
  explicit GaitPhaseChart(QWidget* parent = nullptr);

  void setAnalysis(const FootAnalysis& analysis);
  // A shank, thigh or lower-back analysis: the signal its events came from, with the initial contacts
  // (and the shank's final contacts and stance) marked.
  void setSegmentAnalysis(const SegmentAnalysis& analysis);
  void clear();
  void highlightStride(std::optional<std::size_t> stride);
  [[nodiscard]] std::pair<double, double> visibleTimeRange() const;
  [[nodiscard]] QValueAxis* timeAxis() const { return m_time; }
  [[nodiscard]] int eventMarkerCount() const;
  [[nodiscard]] int ratePointCount() const;

 signals:
  // The time span of the signal set (nothing: from = to), emitted before the opening view is shown.
  void extentChanged(double from_s, double to_s);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  // The legend's and the title's type, smaller (to 70 %) while they do not fit the chart's width: Italian
  // and German event names ("sollevamento del tallone") had been cut with an ellipsis in Review's
  // half-width pane.
  void fitLegend();
  void redraw(double from_s, double to_s);
  void setSignal(std::vector<double> time_s, std::vector<double> values);
  void nameSeries(bool foot, bool sides);
  void showEvents(std::size_t series, bool shown);
  // The whole signal is the scroll extent; the view opens at its strides, the first dozen of a long walk.
  void showOpening(double from_s, double to_s);

  std::vector<double> m_t;
  std::vector<double> m_values;  // as plotted: deg/s, or m/s^2 for the lower back
  QLineSeries* m_rate = nullptr;
  QAreaSeries* m_stance = nullptr;
  QAreaSeries* m_highlight = nullptr;
  std::array<QScatterSeries*, 4> m_events{};
  QValueAxis* m_time = nullptr;
  QValueAxis* m_value = nullptr;
  std::vector<std::pair<double, double>> m_strideSpans;
  double m_lo = -1;
  double m_hi = 1;
  QFont m_legendFont;  // as the style gives them
  QFont m_titleFont;
};

}  // namespace passo

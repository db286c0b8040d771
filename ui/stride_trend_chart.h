#pragma once

#include <QChartView>
#include <QScatterSeries>

#include <optional>

#include "estimation/foot_analysis.h"
#include "estimation/segment_analysis.h"

namespace passo {

// Stride length, speed and stride time, one point per stride over the walk (strides in the summary
// filled, the others hollow); the selected stride is ringed. With the other foot of the walk on the same
// clock, its strides too, as triangles.
class StrideTrendChart : public QChartView {
  Q_OBJECT

 public:
  explicit StrideTrendChart(QWidget* parent = nullptr);

  void setAnalysis(const FootAnalysis& analysis);
  void setSegmentAnalysis(const SegmentAnalysis& analysis);  // shank, thigh, lower back
  // The other foot's strides beside this foot's (setAnalysis), `offset_s` its first sample on this
  // recording's clock; `name` says which foot it is. Cleared by clearOtherFoot() and setSegmentAnalysis().
  void setOtherFoot(const std::vector<StrideResult>& strides, double offset_s, const QString& name);
  void clearOtherFoot();
  void highlightStride(std::optional<std::size_t> stride);

 private:
  struct TrendPoint {
    double time_s = 0;  // the stride's end
    std::optional<double> length_m, speed_mps, duration_s;
    bool flagged = false;
  };
  struct Channel;  // a quantity over the walk (the .cpp)
  static std::vector<TrendPoint> footPoints(const std::vector<StrideResult>& strides, double offset_s);
  double addFoot(const std::vector<TrendPoint>& points, const Channel& ch, QScatterSeries::MarkerShape shape,
                 const QString& name);
  void attach(QAbstractSeries* series);
  void plot();

  std::vector<TrendPoint> m_points;
  std::vector<TrendPoint> m_otherPoints;
  QString m_otherName;
  std::vector<QPointF> m_marks;  // where the selection ring goes, per stride
  QScatterSeries* m_selected = nullptr;
};

}  // namespace passo

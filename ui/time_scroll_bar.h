#pragma once

#include <QScrollBar>

class QValueAxis;

namespace passo {

// A horizontal scroll bar that pans a chart's time axis over the whole recording: its handle is the
// visible stretch, its groove the recording. Shown only while part of the recording is out of view (a
// long walk opened at its first strides, a zoom, a selected stride), so a short walk seen whole has none.
class TimeScrollBar : public QScrollBar {
  Q_OBJECT

 public:
  explicit TimeScrollBar(QValueAxis* axis, QWidget* parent = nullptr);

  // The recording's time span; the axis's range is kept within it while scrolling.
  void setExtent(double from_s, double to_s);

 private:
  void follow(double from_s, double to_s);  // the axis moved (zoom, selection, code)
  void pan(int value_ms);                   // the user moved the handle

  QValueAxis* m_axis;
  double m_from_s = 0;
  double m_to_s = 0;
  bool m_following = false;  // the bar is being set from the axis: its valueChanged is not a pan
};

// A chart with `bar` under it, as one widget for a splitter or a tab.
QWidget* withScrollBarBelow(QWidget* chart, TimeScrollBar* bar);

}  // namespace passo

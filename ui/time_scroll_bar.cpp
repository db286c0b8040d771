#include "time_scroll_bar.h"

#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace passo {

namespace {
// The bar counts in milliseconds: an hour is 3.6 million, well within an int.
int ms(double s) {
  return static_cast<int>(std::lround(1000 * s));
}
}  // namespace

TimeScrollBar::TimeScrollBar(QValueAxis* axis, QWidget* parent) : QScrollBar(Qt::Horizontal, parent), m_axis(axis) {
  setVisible(false);
  connect(m_axis, &QValueAxis::rangeChanged, this, &TimeScrollBar::follow);
  connect(this, &QScrollBar::valueChanged, this, &TimeScrollBar::pan);
}

void TimeScrollBar::setExtent(double from_s, double to_s) {
  m_from_s = from_s;
  m_to_s = to_s;
  follow(m_axis->min(), m_axis->max());
}

void TimeScrollBar::follow(double from_s, double to_s) {
  const double span = to_s - from_s;
  const double whole = m_to_s - m_from_s;
  // A zoom out past the recording (a right click) shows it whole too: nothing to scroll to.
  const bool partial = whole > 0 && span > 0 && span < whole * 0.999;
  m_following = true;
  if (partial) {
    setRange(0, ms(whole - span));
    setPageStep(std::max(1, ms(span)));
    setSingleStep(std::max(1, ms(span / 10)));
    setValue(std::clamp(ms(from_s - m_from_s), 0, maximum()));
  }
  m_following = false;
  setVisible(partial);
}

void TimeScrollBar::pan(int value_ms) {
  if (m_following) return;
  const double span = m_axis->max() - m_axis->min();
  const double from = m_from_s + value_ms / 1000.0;
  m_axis->setRange(from, from + span);
}

QWidget* withScrollBarBelow(QWidget* chart, TimeScrollBar* bar) {
  auto* box = new QWidget;
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(chart, 1);
  layout->addWidget(bar);
  return box;
}

}  // namespace passo

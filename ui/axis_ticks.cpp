#include "axis_ticks.h"

#include <QValueAxis>

#include <algorithm>
#include <vector>

#include "report_plot.h"

namespace passo {

QString labelFormatForStep(double step) {
  return QStringLiteral("%.%1f").arg(decimalsForStep(step));
}

void followRoundTicks(QValueAxis* axis, double from, double to) {
  const std::vector<double> ticks = niceTicks(from, to, 8);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : std::max(1e-3, to - from);
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setTickAnchor(0);
  axis->setTickInterval(step);
  axis->setLabelFormat(labelFormatForStep(step));
}

}  // namespace passo

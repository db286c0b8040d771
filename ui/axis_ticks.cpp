#include "axis_ticks.h"

#include <QValueAxis>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "report_plot.h"

namespace passo {

const char* labelFormatForStep(double step) {
  static constexpr std::array<const char*, 4> kFormats{"%.0f", "%.1f", "%.2f", "%.3f"};
  const int decimals = step > 0 ? static_cast<int>(std::ceil(-std::log10(step) - 1e-9)) : 0;
  return kFormats[static_cast<std::size_t>(std::clamp(decimals, 0, 3))];
}

void followRoundTicks(QValueAxis* axis, double from, double to) {
  const std::vector<double> ticks = niceTicks(from, to, 8);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : std::max(1e-3, to - from);
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setTickAnchor(0);
  axis->setTickInterval(step);
  axis->setLabelFormat(QString::fromLatin1(labelFormatForStep(step)));
}

}  // namespace passo

#include "chart_text_fit.h"

#include <QAbstractAxis>
#include <QChart>
#include <QFontMetricsF>

namespace passo {

QFont fontThatFits(const QFont& base, const QString& text, double width) {
  QFont font = base;
  const double full = base.pointSizeF();
  for (double points = full; points >= 0.7 * full; points -= 0.5) {
    font.setPointSizeF(points);
    if (QFontMetricsF(font).horizontalAdvance(text) <= width) break;
  }
  return font;
}

void fitChartTitles(QChart& chart, const QFont& titleBase, const QFont& axisTitleBase, double width) {
  chart.setTitleFont(fontThatFits(titleBase, chart.title(), width));
  // An axis title has the plot area's width, once the chart has been laid out.
  const double axisWidth = chart.plotArea().width() > 0 ? chart.plotArea().width() : width;
  for (QAbstractAxis* axis : chart.axes(Qt::Horizontal)) {
    axis->setTitleFont(fontThatFits(axisTitleBase, axis->titleText(), axisWidth));
  }
}

}  // namespace passo

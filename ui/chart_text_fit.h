#pragma once

#include <QFont>
#include <QString>

class QChart;

namespace passo {

// `base` at the largest size, down to 70 % of it, at which `text` fits `width` px on one line (the smallest
// when even that does not): a chart's title or legend in a narrow pane, in a long language ("Beccheggio
// del piede: media ± DS di 7 cicli"), read whole rather than cut with an ellipsis.
QFont fontThatFits(const QFont& base, const QString& text, double width);

// A chart's title fitted to `width` so, and its horizontal axis's title to the plot area's width (the fonts
// as the style first gave them: `titleBase`, `axisTitleBase`).
void fitChartTitles(QChart& chart, const QFont& titleBase, const QFont& axisTitleBase, double width);

}  // namespace passo

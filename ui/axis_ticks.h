#pragma once

#include <QString>

class QValueAxis;

namespace passo {

// A chart axis's ticks at a round step (1, 2 or 5 times a power of ten) for the range [from, to] in view,
// four to nine of them, labelled with as many decimals as the step needs; called on every zoom or scroll.
// The axis's own "nice numbers" widen the range to fit their ticks (a 27 s walk opened as 0-40 s), and a
// fixed tick count labels them where they fall (6, 11, 17 s; 47.77, 48.31, 48.87 s; +-347.2 deg/s).
void followRoundTicks(QValueAxis* axis, double from, double to);

// "%.Nf" with the decimals a tick step of `step` needs (decimalsForStep, as the report's plots label theirs).
QString labelFormatForStep(double step);

}  // namespace passo

#pragma once
// The colours of gait events wherever they are drawn (Review's charts and the PDF reports), so that a heel
// strike is the same colour on the screen and on paper. From Okabe and Ito's palette ("Color universal
// design", 2008): told apart by colour-blind readers, where the red heel strike and orange toe-off before
// were one colour to about 1 man in 12.
#include <QColor>

namespace passo::event_colours {

inline const QColor kHeelStrike(0xd5, 0x5e, 0x00);  // vermillion
inline const QColor kFootFlat(0x00, 0x9e, 0x73);    // bluish green
inline const QColor kHeelOff(0xcc, 0x79, 0xa7);     // reddish purple
inline const QColor kToeOff(0xe6, 0x9f, 0x00);      // orange
// A segment's initial contacts by side; its final contacts take the toe-off's colour.
inline const QColor kLeftContact(0xd5, 0x5e, 0x00);
inline const QColor kRightContact(0x00, 0x72, 0xb2);  // blue
inline const QColor kUnknownSideContact(0x7f, 0x8c, 0x8d);

}  // namespace passo::event_colours

#include "core_text.h"

#include <QRegularExpression>

#include <vector>

namespace passo {

namespace {

// A sentence's English form as the core writes it (foot_analysis.cpp, segment_analysis.cpp,
// leg_segment_analysis.cpp, waist_analysis.cpp, placement_analysis.cpp, recording.cpp, recording_csv.cpp,
// vendor_export.cpp, the calibrations), '#' for a number, and the template its translation fills: with
// `counted`, %n is the first number and %1, %2 ... the next; else %1, %2 ... in order.
struct KnownSentence {
  const char* pattern;
  const char* text;
  bool counted;
};

constexpr const char* kNumber = R"((-?[0-9]+(?:\.[0-9]+)?(?:e[-+]?[0-9]+)?))";

const KnownSentence kKnown[] = {
    {R"(the swings do not rotate mostly about one axis: is the sensor firmly on the foot\?)",
     QT_TRANSLATE_NOOP("CoreText", "the swings do not rotate mostly about one axis: is the sensor firmly on the foot?"),
     false},
    {R"((\d+) gap\(s\) over # s in the recording: no stride is measured across a gap; # m of the distance walked is their time at the walk's mean speed)",
     QT_TRANSLATE_N_NOOP("CoreText",
                         "%n gap(s) over %1 s in the recording: no stride is measured across a gap; %2 m of the "
                         "distance walked is their time at the walk's mean speed"),
     true},
    {R"((\d+) gap\(s\) over # s in the recording: no stride is measured across a gap)",
     QT_TRANSLATE_N_NOOP("CoreText", "%n gap(s) over %1 s in the recording: no stride is measured across a gap"), true},
    {R"((\d+) short hole\(s\) in the recording \(under # s: lost samples\) integrated across)",
     QT_TRANSLATE_N_NOOP("CoreText", "%n short hole(s) in the recording (under %1 s: lost samples) integrated across"),
     true},
    {R"((\d+) stride\(s\) lost samples for over # s: left out of the summary \(their lengths are off by centimetres\))",
     QT_TRANSLATE_N_NOOP("CoreText",
                         "%n stride(s) lost samples for over %1 s: left out of the summary (their lengths are off by "
                         "centimetres)"),
     true},
    {R"((\d+) short hole\(s\) in the recording \(under # s: lost samples\) bridged)",
     QT_TRANSLATE_N_NOOP("CoreText", "%n short hole(s) in the recording (under %1 s: lost samples) bridged"), true},
    {R"(gap of # s at # s: walking bouts end there)",
     QT_TRANSLATE_NOOP("CoreText", "gap of %1 s at %2 s: walking bouts end there"), false},
    {R"(the accelerometer reads # g at rest, not 1 g: its calibration is off \(stride lengths may be off by as much\): calibrate the unit)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the accelerometer reads %1 g at rest, not 1 g: its calibration is off (stride lengths may be "
                       "off by as much): calibrate the unit"),
     false},
    {R"((\d+) strides with a sensor axis at its limit \(saturated\): left out of the summary; this walk needs a sensor with a wider range)",
     QT_TRANSLATE_N_NOOP("CoreText",
                         "%n stride(s) with a sensor axis at its limit (saturated): left out of the summary; this walk "
                         "needs a sensor with a wider range"),
     true},
    {R"(no stride qualifies for the summary \(all are partial, turns or low quality\))",
     QT_TRANSLATE_NOOP("CoreText", "no stride qualifies for the summary (all are partial, turns or low quality)"),
     false},
    {R"(the magnetometer has no calibration \(its nominal gain only, no hard- and soft-iron correction\): heading from the gyro only; calibrate it \(the magnetometer rotation\) to have the heading from it)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the magnetometer has no calibration (its nominal gain only, no hard- and soft-iron "
                       "correction): heading from the gyro only; calibrate it (the magnetometer rotation) to have "
                       "the heading from it"),
     false},
    {R"(the magnetic field was disturbed at most stances: heading from the gyro only)",
     QT_TRANSLATE_NOOP("CoreText", "the magnetic field was disturbed at most stances: heading from the gyro only"),
     false},
    {R"(stride length from the general constant K = 1, not validated for a shank alone \(13 % long on the simulated leg\): fit the patient's K on a walk of known distance, or add the thigh sensor)",
     QT_TRANSLATE_NOOP("CoreText",
                       "stride length from the general constant K = 1, not validated for a shank alone (13 % long on "
                       "the simulated leg): fit the patient's K on a walk of known distance, or add the thigh sensor"),
     false},
    {R"(no stride length: the pendulum model needs the leg length \(or the body height\))",
     QT_TRANSLATE_NOOP("CoreText", "no stride length: the pendulum model needs the leg length (or the body height)"),
     false},
    {R"(the sensor stands still for (\d+) % of each gait cycle, as a foot does through its foot-flat, where a shank turns through its stance: is the sensor on the foot \(analyse it as foot_(left|right)\)\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the sensor stands still for %1 % of each gait cycle, as a foot does through its foot-flat, "
                       "where a shank turns through its stance: is the sensor on the foot (analyse it as foot_%2)?"),
     false},
    {R"(the sensor stands still for (\d+) % of each gait cycle, as a foot does through its foot-flat, where a thigh turns through its stance: is the sensor on the foot \(analyse it as foot_(left|right)\)\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the sensor stands still for %1 % of each gait cycle, as a foot does through its foot-flat, "
                       "where a thigh turns through its stance: is the sensor on the foot (analyse it as foot_%2)?"),
     false},
    {R"(no stride length: the inverted pendulum needs the sensor's height \(leg length\))",
     QT_TRANSLATE_NOOP("CoreText", "no stride length: the inverted pendulum needs the sensor's height (leg length)"),
     false},
    {R"(no stride length: the peak-to-peak model needs the person's constant K)",
     QT_TRANSLATE_NOOP("CoreText", "no stride length: the peak-to-peak model needs the person's constant K"), false},
    {R"((.+):(\d+): the last line is incomplete \(file cut off\?\) and was ignored)",
     QT_TRANSLATE_NOOP("CoreText", "%1:%2: the last line is incomplete (file cut off?) and was ignored"), false},
    {R"((\d+) samples of '(.+)' with empty or NaN cells left out \(lost samples: holes in the timing\))",
     QT_TRANSLATE_N_NOOP("CoreText",
                         "%n sample(s) of '%1' with empty or NaN cells left out (lost samples: holes in the timing)"),
     true},
    // Why a recording has no analysis (the refusals a clinician meets: the units, the wrong placement, no
    // walking).
    {R"(the gyroscope reads up to (\d+) deg/s, beyond what any gyroscope measures \(4000 deg/s\): are its units right \(deg/s written as rad/s\)\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the gyroscope reads up to %1 deg/s, beyond what any gyroscope measures (4000 deg/s): are its "
                       "units right (deg/s written as rad/s)?"),
     false},
    {R"(the header declares # Hz but the timestamps are # s apart \(# Hz\): is time_s in milliseconds or microseconds\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the header declares %1 Hz but the timestamps are %2 s apart (%3 Hz): is time_s in milliseconds "
                       "or microseconds?"),
     false},
    {R"(the header declares # Hz but the timestamps are # s apart \(# Hz\): is the header's sample rate right\?)",
     QT_TRANSLATE_NOOP(
         "CoreText",
         "the header declares %1 Hz but the timestamps are %2 s apart (%3 Hz): is the header's sample rate "
         "right?"),
     false},
    {R"(the samples are # s apart \(# Hz\): gait analysis needs 10 Hz at least \(is time_s in milliseconds or microseconds\?\))",
     QT_TRANSLATE_NOOP("CoreText",
                       "the samples are %1 s apart (%2 Hz): gait analysis needs 10 Hz at least (is time_s in "
                       "milliseconds or microseconds?)"),
     false},
    {R"(the recording is too short to analyse: # s \(at least # s\))",
     QT_TRANSLATE_NOOP("CoreText", "the recording is too short to analyse: %1 s (at least %2 s)"), false},
    {R"(too short to analyse: # s \(at least 3 s of walking\))",
     QT_TRANSLATE_NOOP("CoreText", "too short to analyse: %1 s (at least 3 s of walking)"), false},
    {R"(no walking found: the foot never left the ground \(only standing\?\))",
     QT_TRANSLATE_NOOP("CoreText", "no walking found: the foot never left the ground (only standing?)"), false},
    {R"(no walking found: the foot never left the ground, and the gyroscope never turns faster than # deg/s while the accelerometer shows movement: are its units right \(rad/s written as deg/s\)\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "no walking found: the foot never left the ground, and the gyroscope never turns faster than %1 "
                       "deg/s while the accelerometer shows movement: are its units right (rad/s written as deg/s)?"),
     false},
    {R"(the sensor stands still for only (\d+) % of each gait cycle, where a foot stands still through its foot-flat \(20-30 %\): is the sensor on the thigh or the shank \(analyse it with that placement\), or has this gait no foot-flat to measure strides from\?)",
     QT_TRANSLATE_NOOP(
         "CoreText",
         "the sensor stands still for only %1 % of each gait cycle, where a foot stands still through its "
         "foot-flat (20-30 %): is the sensor on the thigh or the shank (analyse it with that placement), "
         "or has this gait no foot-flat to measure strides from?"),
     false},
    {R"(no valid stride: a sensor axis was at its limit \(saturated\) in (\d+) of (\d+) swings, so they cannot be tracked: this walk needs a sensor with a wider range)",
     QT_TRANSLATE_NOOP("CoreText",
                       "no valid stride: a sensor axis was at its limit (saturated) in %1 of %2 swings, so they cannot "
                       "be tracked: this walk needs a sensor with a wider range"),
     false},
    {R"(no valid stride found in (\d+) stance-to-stance movements: is the sensor on a foot, and did the patient walk\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "no valid stride found in %1 stance-to-stance movements: is the sensor on a foot, and did the "
                       "patient walk?"),
     false},
    {R"(no valid stride found in (\d+) stance-to-stance movements, and the gyroscope never turns faster than # deg/s while the accelerometer shows movement: are its units right \(rad/s written as deg/s\)\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "no valid stride found in %1 stance-to-stance movements, and the gyroscope never turns faster "
                       "than %2 deg/s while the accelerometer shows movement: are its units right (rad/s written as "
                       "deg/s)?"),
     false},
    {R"(no valid stride found in (\d+) stance-to-stance movements: the gyroscope's axes do not seem to be the accelerometer's: read as (\([-xyz, ]+\)), the movements come to rest at the next stance \(# m/s left, # m/s as recorded\): check how the device or its export maps the gyroscope's axes)",
     QT_TRANSLATE_NOOP("CoreText",
                       "no valid stride found in %1 stance-to-stance movements: the gyroscope's axes do not seem to be "
                       "the accelerometer's: read as %2, the movements come to rest at the next stance (%3 m/s left, "
                       "%4 m/s as recorded): check how the device or its export maps the gyroscope's axes"),
     false},
    {R"(the movements between the still moments do not rotate about one axis as a foot's swings do \((\d+) % about the main axis\): is the sensor on a foot\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the movements between the still moments do not rotate about one axis as a foot's swings do (%1 "
                       "% about the main axis): is the sensor on a foot?"),
     false},
    {R"(the foot never stands still: the gyroscope never reads under (\d+) deg/s, where a sensor at rest reads about 0: are the columns right \(the accelerometer's in the gyroscope's\?\), or its bias\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the foot never stands still: the gyroscope never reads under %1 deg/s, where a sensor at rest "
                       "reads about 0: are the columns right (the accelerometer's in the gyroscope's?), or its bias?"),
     false},
    {R"(the foot never stands still: no zero-velocity period \(is the sensor on a foot\?\))",
     QT_TRANSLATE_NOOP("CoreText", "the foot never stands still: no zero-velocity period (is the sensor on a foot?)"),
     false},
    {R"(the accelerometer reads # g \(# m/s\^2\) while the gyroscope shows the sensor at rest, where it must read 1 g: are the recording's units or its calibration right\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the accelerometer reads %1 g (%2 m/s^2) while the gyroscope shows the sensor at rest, where it "
                       "must read 1 g: are the recording's units or its calibration right?"),
     false},
    {R"(does not move like a lower back: its angular rate reaches (\d+) deg/s \(99th percentile; a trunk turns below (\d+) deg/s\): is the sensor on a foot or a leg\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "does not move like a lower back: its angular rate reaches %1 deg/s (99th percentile; a trunk "
                       "turns below %2 deg/s): is the sensor on a foot or a leg?"),
     false},
    {R"(no walking found: no (\d+) steps in a row \(a lower-back sensor shows a loading peak at each heel strike\))",
     QT_TRANSLATE_NOOP("CoreText",
                       "no walking found: no %1 steps in a row (a lower-back sensor shows a loading peak at each heel "
                       "strike)"),
     false},
    {R"(does not move like a shank: (\d+) % of its rotation is about the vertical, as a trunk turns \(a leg swings about a horizontal axis\): is the sensor on the lower back\?)",
     QT_TRANSLATE_NOOP(
         "CoreText",
         "does not move like a shank: %1 % of its rotation is about the vertical, as a trunk turns (a leg "
         "swings about a horizontal axis): is the sensor on the lower back?"),
     false},
    {R"(does not move like a thigh: (\d+) % of its rotation is about the vertical, as a trunk turns \(a leg swings about a horizontal axis\): is the sensor on the lower back\?)",
     QT_TRANSLATE_NOOP(
         "CoreText",
         "does not move like a thigh: %1 % of its rotation is about the vertical, as a trunk turns (a leg "
         "swings about a horizontal axis): is the sensor on the lower back?"),
     false},
    {R"(does not move like a shank: only (\d+) % of its rotation is about one axis \(a leg's swing is\): is the sensor on the leg\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "does not move like a shank: only %1 % of its rotation is about one axis (a leg's swing is): is "
                       "the sensor on the leg?"),
     false},
    {R"(does not move like a thigh: only (\d+) % of its rotation is about one axis \(a leg's swing is\): is the sensor on the leg\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "does not move like a thigh: only %1 % of its rotation is about one axis (a leg's swing is): is "
                       "the sensor on the leg?"),
     false},
    {R"(no walking found: fewer than three swings in a row \(a sensor on the shank shows one fast sagittal rotation at each swing\))",
     QT_TRANSLATE_NOOP("CoreText",
                       "no walking found: fewer than three swings in a row (a sensor on the shank shows one fast "
                       "sagittal rotation at each swing)"),
     false},
    {R"(no walking found: fewer than three swings in a row \(a sensor on the thigh shows one fast sagittal rotation at each swing\))",
     QT_TRANSLATE_NOOP("CoreText",
                       "no walking found: fewer than three swings in a row (a sensor on the thigh shows one fast "
                       "sagittal rotation at each swing)"),
     false},
    // The calibrations' (accel_calibration.cpp, gyro_calibration.cpp, mag_calibration.cpp).
    {R"(the pose at # s does not fit the calibration \(\|f\| - g = # m/s\^2\): was the sensor still\?)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the pose at %1 s does not fit the calibration (|f| - g = %2 m/s^2): was the sensor still?"),
     false},
    {R"(the gyro bias changed by # deg/s during the session: let the sensor warm up and calibrate again)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the gyro bias changed by %1 deg/s during the session: let the sensor warm up and calibrate "
                       "again"),
     false},
    {R"(turns were found about some axes only: gain left at the nominal value)",
     QT_TRANSLATE_NOOP("CoreText", "turns were found about some axes only: gain left at the nominal value"), false},
    {R"(the magnetometer could not be aligned with the accelerometer \(too few slow moments\): headings may be off by the axes' misalignment)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the magnetometer could not be aligned with the accelerometer (too few slow moments): headings "
                       "may be off by the axes' misalignment"),
     false},
    {R"((\d+) samples were rejected as disturbed \(most between # and # s\): calibrate away from metal and electronics)",
     QT_TRANSLATE_N_NOOP("CoreText",
                         "%n sample(s) were rejected as disturbed (most between %1 and %2 s): calibrate away from "
                         "metal and electronics"),
     true},
    {R"(not enough static poses: no pose with the (.+) axis along gravity, and fewer than (\d+) distinct poses for a free-hand calibration \(looked at # s, found (\d+) static poses of at least # s\))",
     QT_TRANSLATE_NOOP("CoreText",
                       "not enough static poses: no pose with the %1 axis along gravity, and fewer than %2 distinct "
                       "poses for a free-hand calibration (looked at %3 s, found %4 static poses of at least %5 s)"),
     false},
    {R"(free-hand calibration needs at least 9 static poses, found (\d+))",
     QT_TRANSLATE_NOOP("CoreText", "free-hand calibration needs at least 9 static poses, found %1"), false},
    {R"(the gyro was never still long enough: # s of rest found in # s, at least # s needed)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the gyro was never still long enough: %1 s of rest found in %2 s, at least %3 s needed"),
     false},
    {R"(the session has no magnetometer columns \(mag_x, mag_y, mag_z\))",
     QT_TRANSLATE_NOOP("CoreText", "the session has no magnetometer columns (mag_x, mag_y, mag_z)"), false},
    {R"(too few magnetometer samples for a calibration: (\d+), at least (\d+) needed)",
     QT_TRANSLATE_NOOP("CoreText", "too few magnetometer samples for a calibration: %1, at least %2 needed"), false},
    {R"(the rotation covered only # % of the sphere \(at least # % needed, (\d+) samples over # s\): turn the sensor through every orientation and calibrate again)",
     QT_TRANSLATE_NOOP(
         "CoreText",
         "the rotation covered only %1 % of the sphere (at least %2 % needed, %3 samples over %4 s): turn "
         "the sensor through every orientation and calibrate again"),
     false},
    {R"(the rotation stayed mostly in one plane \(# s looked at\): tilt the sensor through every orientation, not only about one axis)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the rotation stayed mostly in one plane (%1 s looked at): tilt the sensor through every "
                       "orientation, not only about one axis"),
     false},
    {R"(the magnetometer never changed: no rotation in the session)",
     QT_TRANSLATE_NOOP("CoreText", "the magnetometer never changed: no rotation in the session"), false},
    {R"(the magnetometer samples do not lie on an ellipsoid)",
     QT_TRANSLATE_NOOP("CoreText", "the magnetometer samples do not lie on an ellipsoid"), false},
    {R"(the moves between the poses do not turn the sensor about every axis \(turn it over different edges between the poses\))",
     QT_TRANSLATE_NOOP("CoreText",
                       "the moves between the poses do not turn the sensor about every axis (turn it over different "
                       "edges between the poses)"),
     false},
    {R"(the gyro's turns and the accelerometer's gravity disagree by # deg RMS over the (\d+) moves between the poses \(at most #\): a pose not still, or an accelerometer calibrated from too few poses)",
     QT_TRANSLATE_NOOP("CoreText",
                       "the gyro's turns and the accelerometer's gravity disagree by %1 deg RMS over the %2 moves "
                       "between the poses (at most %3): a pose not still, or an accelerometer calibrated from too few "
                       "poses"),
     false},
    {R"((\d+) moves between still poses turned the sensor by 20 deg or more; (\d+) are needed \(six faces alone give five: add the edges\))",
     QT_TRANSLATE_NOOP("CoreText",
                       "%1 moves between still poses turned the sensor by 20 deg or more; %2 are needed (six faces "
                       "alone give five: add the edges)"),
     false},
    // The methods, models and signals of the shank, thigh and lower back.
    {R"(sagittal angular rate: mid-swing peaks, contacts at the minima around them \(Aminian et al\. 2002; Salarian et al\. 2004\))",
     QT_TRANSLATE_NOOP("CoreText",
                       "sagittal angular rate: mid-swing peaks, contacts at the minima around them (Aminian et al. "
                       "2002; Salarian et al. 2004)"),
     false},
    {R"(vertical acceleration loading peaks \(Zijlstra and Hof 2003; McCamley et al\. 2012\), turning the lateral weight transfers \(Hof et al\. 2005\))",
     QT_TRANSLATE_NOOP("CoreText",
                       "vertical acceleration loading peaks (Zijlstra and Hof 2003; McCamley et al. 2012), turning the "
                       "lateral weight transfers (Hof et al. 2005)"),
     false},
    {R"(sagittal angular rate \(rad/s\))", QT_TRANSLATE_NOOP("CoreText", "sagittal angular rate (rad/s)"), false},
    {R"(vertical acceleration \(m/s\^2\))", QT_TRANSLATE_NOOP("CoreText", "vertical acceleration (m/s^2)"), false},
    {R"(thigh pendulum \(Miyazaki 1997\), L = # m, K = #)",
     QT_TRANSLATE_NOOP("CoreText", "thigh pendulum (Miyazaki 1997), L = %1 m, K = %2"), false},
    {R"(leg pendulum over stance from the shank's excursion, L = # m, K = #)",
     QT_TRANSLATE_NOOP("CoreText", "leg pendulum over stance from the shank's excursion, L = %1 m, K = %2"), false},
    {R"(thigh and shank double segment \(Aminian et al\. 2002\), thigh # m, shank # m, K = #)",
     QT_TRANSLATE_NOOP("CoreText",
                       "thigh and shank double segment (Aminian et al. 2002), thigh %1 m, shank %2 m, K = %3"),
     false},
    {R"(inverted pendulum \(Zijlstra and Hof 2003\), l = # m, K = #)",
     QT_TRANSLATE_NOOP("CoreText", "inverted pendulum (Zijlstra and Hof 2003), l = %1 m, K = %2"), false},
    {R"(peak-to-peak vertical acceleration \(Fang et al\. 2005\), K = #)",
     QT_TRANSLATE_NOOP("CoreText", "peak-to-peak vertical acceleration (Fang et al. 2005), K = %1"), false},
    {R"(personal speed regression L = # V \+ # m \(the seed's walking-speed calibration\), from each stride's time)",
     QT_TRANSLATE_NOOP("CoreText",
                       "personal speed regression L = %1 V + %2 m (the seed's walking-speed calibration), from each "
                       "stride's time"),
     false},
};

// The pattern with each '#' a captured number, matched whole.
QRegularExpression compiled(const char* pattern) {
  QString p;
  for (const char* c = pattern; *c; ++c) p += *c == '#' ? QString::fromLatin1(kNumber) : QString(QChar::fromLatin1(*c));
  return QRegularExpression(QRegularExpression::anchoredPattern(p));
}

}  // namespace

QString CoreText::of(const std::string& sentence) {
  static const std::vector<QRegularExpression> patterns = [] {
    std::vector<QRegularExpression> out;
    for (const KnownSentence& k : kKnown) out.push_back(compiled(k.pattern));
    return out;
  }();
  const QString english = QString::fromStdString(sentence);
  for (std::size_t i = 0; i < patterns.size(); ++i) {
    const QRegularExpressionMatch m = patterns[i].match(english);
    if (!m.hasMatch()) continue;
    const KnownSentence& k = kKnown[i];
    const int n = k.counted ? m.captured(1).toInt() : -1;
    QString text = QCoreApplication::translate("CoreText", k.text, nullptr, n);
    // Untranslated (English): the core's own words, not the template's "(s)".
    if (text == QString::fromUtf8(k.text).replace(QStringLiteral("%n"), QString::number(n))) return english;
    for (int g = k.counted ? 2 : 1; g <= m.lastCapturedIndex(); ++g) text = text.arg(m.captured(g));
    return text;
  }
  return english;
}

}  // namespace passo

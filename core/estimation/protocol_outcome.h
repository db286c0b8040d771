#pragma once

#include <optional>
#include <string>
#include <vector>

#include "estimation/error.h"
#include "estimation/foot_analysis.h"
#include "estimation/gait_result.h"
#include "estimation/segment_analysis.h"

namespace passo {

// How far the walker had come, and when: the strides' lengths added up at each stride's end, from the
// first stride's start; linear within a stride (the body moves on steadily while the foot swings and
// stands). `start_s` and `end_s` are the recording's: a timed test runs from the recording's start.
struct WalkProgress {
  double start_s = 0;
  double end_s = 0;
  std::vector<double> time_s;       // increasing
  std::vector<double> distance_m;   // from 0, one per time
  std::vector<double> waypoints_s;  // the clinician's way-points on the same clock, in order
  // When walking started (a foot's first toe-off, a lower back's first initial contact) and the walker's
  // turns of kTugTurnDeg or more (a foot's from its strides, a lower back's from the trunk's yaw). A shank
  // or thigh swinging about one axis knows neither.
  std::optional<double> walkStart_s;
  std::optional<double> walkEnd_s;  // a foot's last foot-flat, a lower back's last initial contact
  std::vector<WalkTurn> turns;

  [[nodiscard]] double distanceAt(double time_s) const;
  // When the walker reached `distance_m`; none when the walk is shorter.
  [[nodiscard]] std::optional<double> timeAt(double distance_m) const;
  [[nodiscard]] double total_m() const { return distance_m.empty() ? 0 : distance_m.back(); }
};

// A foot's strides (every stride, flagged or not: each moved the walker on).
WalkProgress progressOf(const std::vector<StrideResult>& strides, double start_s, double end_s);
// A shank's, thigh's or lower back's strides with a length; the lower back's two legs overlap, so one
// leg's (the one with more strides) are counted. Empty without lengths (no leg length).
WalkProgress progressOf(const std::vector<SegmentStride>& strides, double start_s, double end_s);
// An analysis's strides over its recording's time.
WalkProgress progressOf(const FootAnalysis& analysis);
WalkProgress progressOf(const SegmentAnalysis& analysis);

// A turn this large is a turn of the walk (Timed Up and Go's 180 degrees), not a bend in the path.
inline constexpr double kTugTurnDeg = 90;

// One named phase of a timed test: "rise", "walk_out", "turn", "walk_back", "turn_and_sit".
struct TimedPhase {
  std::string name;
  double seconds = 0;
};

// Timed Up and Go's named phases, and the size of its turn (left positive).
struct TugBreakdown {
  std::vector<TimedPhase> phases;
  double turnDeg = 0;
};

// The test protocol's own result, as a clinic reports it:
// - "10 m walk": speed over the middle 10 m of a 14 m walk, 2 m left out at each end to speed up and
//   slow down (Bohannon 1997; the walkway the Recording page's instructions set out);
// - "2-minute walk", "6-minute walk": the distance walked in the test's time from the recording's start
//   (ATS 2002; the Recording page sets the recording's duration to the test's);
// - "Timed Up and Go": the time from the first way-point to the last (Podsiadlo and Richardson 1991): the
//   sensors see the walk but not the rise and the sit, the clinician marks them.
// Other protocols have no outcome of their own (nullopt). A walk that cannot give it (shorter than
// 12 m, a recording shorter than the test, no stride lengths, fewer than two way-points) is an error
// saying why.
struct ProtocolOutcome {
  std::string protocol;
  std::string quantity;  // "speed over the middle 10 m", "distance in 6 minutes"
  double value = 0;
  std::string unit;                       // "m/s", "m", "s"
  double seconds = 0;                     // the time it was measured over: the middle 10 m's, the test's
  double walked_m = 0;                    // the whole walk
  std::string detail;                     // the figures behind it, short: "10 m in 8.20 s; 26.6 m walked"
  std::optional<TugBreakdown> breakdown;  // Timed Up and Go from a foot or the lower back: see tugPhases
};
Result<std::optional<ProtocolOutcome>> protocolOutcome(const std::string& protocol, const WalkProgress& walk);

// Timed Up and Go's phases, the times between consecutive way-points: "1.2 / 3.1 / 1.5 / 3.0 / 2.0".
std::string timedUpAndGoPhases(const WalkProgress& walk);

// Timed Up and Go's phases as an instrumented TUG names them (Salarian et al. 2010, "iTUG, a sensitive and
// reliable measure of mobility", IEEE TNSRE 18(3)), between the first and last way-points: rise (to the
// walk's start), walk out (to the first turn), turn, walk back (to the next turn, or the walk's last
// foot-flat or contact), turn and sit (to the last way-point). A foot sees its own first step: when the
// other foot steps first, that step is in the rise; a lower back's rise ends at the first heel strike.
// None when the walk does not show them (no turn of kTugTurnDeg, or the events out of order).
std::optional<TugBreakdown> tugPhases(const WalkProgress& walk);

// A foot's turns of kTugTurnDeg or more.
std::vector<WalkTurn> walkTurns(const std::vector<StrideResult>& strides);

}  // namespace passo

#include "estimation/protocol_outcome.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "estimation/report_values.h"

namespace passo {

namespace {

constexpr double kTenMetreLeadIn_m = 2;  // speeding up, left out; as much again to slow down
constexpr double kTenMetreTimed_m = 10;

// Progression from strides as (start, end, length), in time order.
struct Leg {
  double start_s;
  double end_s;
  double length_m;
};

WalkProgress progressOfLegs(std::vector<Leg> legs, double start_s, double end_s) {
  WalkProgress p;
  p.start_s = start_s;
  p.end_s = end_s;
  if (legs.empty()) return p;
  std::sort(legs.begin(), legs.end(), [](const Leg& a, const Leg& b) { return a.end_s < b.end_s; });
  p.time_s.push_back(legs.front().start_s);
  p.distance_m.push_back(0);
  for (const Leg& leg : legs) {
    if (leg.end_s <= p.time_s.back()) continue;  // overlapping or out of order: not a step forward in time
    p.time_s.push_back(leg.end_s);
    p.distance_m.push_back(p.distance_m.back() + leg.length_m);
  }
  return p;
}

Result<ProtocolOutcome> tenMetreWalk(const WalkProgress& walk) {
  const double needed = kTenMetreTimed_m + 2 * kTenMetreLeadIn_m;
  if (walk.total_m() < kTenMetreTimed_m + kTenMetreLeadIn_m) {
    return fail("the walk covered " + formatValue(walk.total_m(), 1) +
                " m: the 10 m walk is timed over the middle 10 m of " + formatValue(needed, 0) + " m");
  }
  const double from = *walk.timeAt(kTenMetreLeadIn_m);
  const double to = *walk.timeAt(kTenMetreLeadIn_m + kTenMetreTimed_m);
  const double speed = kTenMetreTimed_m / (to - from);
  return ProtocolOutcome{"10 m walk",
                         "speed over the middle 10 m",
                         speed,
                         std::string("m/s"),
                         to - from,
                         walk.total_m(),
                         "10 m in " + formatValue(to - from, 2) + " s; " + formatValue(walk.total_m(), 1) + " m walked",
                         std::nullopt};
}

// Timed Up and Go (Podsiadlo and Richardson 1991): from "go" to seated again. A foot or leg sensor sees the
// walk, not the rise and the sit, so the test is timed between the clinician's way-points (the Recording
// page asks for one at each phase): the first and the last.
Result<ProtocolOutcome> timedUpAndGo(const WalkProgress& walk) {
  const std::size_t marked = walk.waypoints_s.size();
  if (marked < 2) {
    return fail(
        "Timed Up and Go is timed from the first way-point to the last (W when the patient starts to rise, "
        "W when seated again); " +
        std::to_string(marked) + " marked");
  }
  const double seconds = walk.waypoints_s.back() - walk.waypoints_s.front();
  std::string detail = std::to_string(marked) + " way-points";
  if (marked > 2) detail += " (phases " + timedUpAndGoPhases(walk) + " s)";
  if (walk.total_m() > 0) detail += "; " + formatValue(walk.total_m(), 1) + " m walked";
  std::optional<TugBreakdown> breakdown = tugPhases(walk);
  if (breakdown) {
    for (const TimedPhase& p : breakdown->phases) detail += "; " + p.name + " " + formatValue(p.seconds, 1) + " s";
    detail += " (" + formatValue(std::abs(breakdown->turnDeg), 0) + " deg)";
  }
  return ProtocolOutcome{"Timed Up and Go",
                         "time from the first way-point to the last",
                         seconds,
                         std::string("s"),
                         seconds,
                         walk.total_m(),
                         detail,
                         std::move(breakdown)};
}

Result<ProtocolOutcome> timedWalk(const WalkProgress& walk, int minutes) {
  const double testS = 60.0 * minutes;
  const double recordedS = walk.end_s - walk.start_s;
  if (recordedS < testS - 1) {
    return fail("the recording lasted " + formatValue(recordedS, 0) + " s: the " + std::to_string(minutes) +
                "-minute walk is " + formatValue(testS, 0) + " s, so its distance would be short");
  }
  const double distance = walk.distanceAt(walk.start_s + testS);
  const std::string name = std::to_string(minutes) + "-minute walk";
  return ProtocolOutcome{name,
                         "distance in " + std::to_string(minutes) + " minutes",
                         distance,
                         std::string("m"),
                         testS,
                         walk.total_m(),
                         "from the recording's start; " + formatValue(distance / testS, 2) + " m/s on average",
                         std::nullopt};
}

}  // namespace

double WalkProgress::distanceAt(double t) const {
  if (time_s.empty() || t <= time_s.front()) return 0;
  if (t >= time_s.back()) return distance_m.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(time_s.begin(), time_s.end(), t) - time_s.begin());
  const double share = (t - time_s[k - 1]) / (time_s[k] - time_s[k - 1]);
  return distance_m[k - 1] + share * (distance_m[k] - distance_m[k - 1]);
}

std::optional<double> WalkProgress::timeAt(double d) const {
  if (distance_m.empty() || d > distance_m.back()) return std::nullopt;
  if (d <= 0) return time_s.front();
  const auto k =
      static_cast<std::size_t>(std::lower_bound(distance_m.begin(), distance_m.end(), d) - distance_m.begin());
  const double share = (d - distance_m[k - 1]) / (distance_m[k] - distance_m[k - 1]);
  return time_s[k - 1] + share * (time_s[k] - time_s[k - 1]);
}

std::string timedUpAndGoPhases(const WalkProgress& walk) {
  std::string phases;
  for (std::size_t k = 1; k < walk.waypoints_s.size(); ++k) {
    if (k > 1) phases += " / ";
    phases += formatValue(walk.waypoints_s[k] - walk.waypoints_s[k - 1], 1);
  }
  return phases;
}

std::optional<TugBreakdown> tugPhases(const WalkProgress& walk) {
  if (walk.waypoints_s.size() < 2 || !walk.walkStart_s || !walk.walkEnd_s) return std::nullopt;
  const double go = walk.waypoints_s.front();
  const double seated = walk.waypoints_s.back();
  std::vector<WalkTurn> turns;
  for (const WalkTurn& t : walk.turns) {
    if (t.start_s > go && t.end_s < seated) turns.push_back(t);
  }
  if (turns.empty()) return std::nullopt;
  // A walk back without a turn of its own ends at the walk's end.
  const double sitFrom = turns.size() > 1 ? turns[1].start_s : *walk.walkEnd_s;
  const std::vector<double> marks{go, *walk.walkStart_s, turns[0].start_s, turns[0].end_s, sitFrom, seated};
  if (std::adjacent_find(marks.begin(), marks.end(), std::greater_equal<>()) != marks.end()) return std::nullopt;
  const char* names[] = {"rise", "walk_out", "turn", "walk_back", "turn_and_sit"};
  TugBreakdown b;
  for (std::size_t k = 0; k + 1 < marks.size(); ++k) b.phases.push_back({names[k], marks[k + 1] - marks[k]});
  b.turnDeg = turns[0].deg;
  return b;
}

std::vector<WalkTurn> walkTurns(const std::vector<StrideResult>& strides) {
  std::vector<WalkTurn> turns;
  std::optional<WalkTurn> current;
  auto close = [&] {
    if (current && std::abs(current->deg) >= kTugTurnDeg) turns.push_back(*current);
    current.reset();
  };
  for (std::size_t k = 0; k < strides.size(); ++k) {
    const StrideResult& s = strides[k];
    // A turn starts with a stride turning kTurnDeg or more; a stride turning half that the same way keeps
    // it going (on the spot, the other foot may take most of one step's turn). One stride that turns less,
    // between two that keep the turn going, is a pause in it, not its end: a 180 deg turn on the spot as 100,
    // 5 and 75 deg strides is one turn, not two.
    const auto keepsGoing = [&](const StrideResult& t) {
      return current && (current->deg > 0) == (t.turnDeg > 0) && std::abs(t.turnDeg) >= kTurnDeg / 2;
    };
    const bool sameWay = current && (current->deg > 0) == (s.turnDeg > 0);
    const bool paused = current && !keepsGoing(s) && k + 1 < strides.size() && keepsGoing(strides[k + 1]);
    const bool turning = paused || std::abs(s.turnDeg) >= (sameWay ? kTurnDeg / 2 : kTurnDeg);
    if (!turning || (current && !sameWay && !paused)) close();
    if (!turning) continue;
    if (!current) current = WalkTurn{s.toeOff_s.value_or(s.start_s), s.end_s, 0};
    current->end_s = s.end_s;
    current->deg += s.turnDeg;
  }
  close();
  return turns;
}

WalkProgress progressOf(const std::vector<StrideResult>& strides, double start_s, double end_s) {
  std::vector<Leg> legs;
  for (const StrideResult& s : strides) legs.push_back({s.start_s, s.end_s, s.length_m});
  return progressOfLegs(std::move(legs), start_s, end_s);
}

WalkProgress progressOf(const std::vector<SegmentStride>& strides, double start_s, double end_s) {
  std::map<Side, int> perSide;
  for (const SegmentStride& s : strides) perSide[s.side] += s.length_m.has_value();
  if (perSide.empty()) return progressOfLegs({}, start_s, end_s);
  const Side side = std::max_element(perSide.begin(), perSide.end(), [](const auto& a, const auto& b) {
                      return a.second < b.second;
                    })->first;
  std::vector<Leg> legs;
  for (const SegmentStride& s : strides) {
    if (s.side == side && s.length_m) legs.push_back({s.start_s, s.end_s, *s.length_m});
  }
  return progressOfLegs(std::move(legs), start_s, end_s);
}

WalkProgress progressOf(const FootAnalysis& a) {
  WalkProgress p = progressOf(a.strides, a.start_s, a.start_s + a.duration_s);
  p.waypoints_s = a.waypoints_s;
  if (!a.strides.empty()) {
    p.walkStart_s = a.strides.front().toeOff_s;
    p.walkEnd_s = a.strides.back().end_s;
  }
  p.turns = walkTurns(a.strides);
  return p;
}

WalkProgress progressOf(const SegmentAnalysis& a) {
  const double start = a.signalTime_s.empty() ? 0 : a.signalTime_s.front();
  WalkProgress p = progressOf(a.strides, start, a.signalTime_s.empty() ? a.duration_s : a.signalTime_s.back());
  p.waypoints_s = a.waypoints_s;
  if (a.turnsFlagged) {  // the lower back: its turns, and its contacts for the walk's start and end
    for (const WalkTurn& t : a.turns) {
      if (std::abs(t.deg) >= kTugTurnDeg) p.turns.push_back(t);
    }
    if (!a.initialContacts_s.empty()) {
      p.walkStart_s = a.initialContacts_s.front();
      p.walkEnd_s = a.initialContacts_s.back();
    }
  }
  return p;
}

Result<std::optional<ProtocolOutcome>> protocolOutcome(const std::string& protocol, const WalkProgress& walk) {
  int minutes = 0;
  if (protocol == "2-minute walk") minutes = 2;
  if (protocol == "6-minute walk") minutes = 6;
  if (protocol == "Timed Up and Go") {
    auto outcome = timedUpAndGo(walk);
    if (!outcome) return tl::unexpected(outcome.error());
    return std::optional<ProtocolOutcome>(std::move(*outcome));
  }
  if (protocol != "10 m walk" && minutes == 0) return std::optional<ProtocolOutcome>();
  if (walk.time_s.size() < 2) {
    return fail("the " + protocol +
                "'s result needs stride lengths (a shank, thigh or lower back: the patient's leg length or height)");
  }
  auto outcome = minutes > 0 ? timedWalk(walk, minutes) : tenMetreWalk(walk);
  if (!outcome) return tl::unexpected(outcome.error());
  return std::optional<ProtocolOutcome>(std::move(*outcome));
}

}  // namespace passo

#include "estimation/segment_analysis.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "estimation/stride_parameters.h"

namespace passo {

const char* sideName(Side side) {
  switch (side) {
    case Side::Left: return "left";
    case Side::Right: return "right";
    case Side::Unknown: return "unknown";
  }
  return "unknown";
}

void timesFromFirstSample(SegmentAnalysis& a, double t0) {
  for (double& t : a.initialContacts_s) t -= t0;
  for (double& t : a.finalContacts_s) t -= t0;
  for (double& t : a.signalTime_s) t -= t0;
  for (double& t : a.waypoints_s) t -= t0;
  for (WalkTurn& turn : a.turns) {
    turn.start_s -= t0;
    turn.end_s -= t0;
  }
  for (WalkingBout& b : a.bouts) {
    b.start_s -= t0;
    b.end_s -= t0;
  }
  for (SegmentStride& s : a.strides) {
    s.start_s -= t0;
    s.end_s -= t0;
    if (s.toeOff_s) *s.toeOff_s -= t0;
  }
}

std::optional<Error> tooShortForASegment(std::size_t samples, double duration_s) {
  if (samples >= 10 && duration_s >= 3) return std::nullopt;
  std::ostringstream why;
  why << std::fixed << std::setprecision(2) << "too short to analyse: " << duration_s << " s (at least 3 s of walking)";
  return Error{why.str()};
}

void addGapWarnings(SegmentAnalysis& a, const std::vector<double>& time_s) {
  std::size_t holed = 0;
  auto sample = [&](double t) {
    return static_cast<std::size_t>(std::lower_bound(time_s.begin(), time_s.end(), t) - time_s.begin());
  };
  for (SegmentStride& stride : a.strides) {
    const bool hole =
        holeBetween(a.timing, sample(stride.start_s), sample(stride.end_s), kMaxStrideHoleS, kMaxBridgedGapS);
    if (hole && !stride.flags.lowQuality) ++holed;
    stride.flags.lowQuality = stride.flags.lowQuality || hole;
  }
  if (holed > 0) a.warnings.push_back(lostSamplesWarning(holed, kMaxStrideHoleS));
  const std::size_t bridged = a.timing.gaps.size() - gapsLongerThan(a.timing, kMaxBridgedGapS);
  for (const Gap& g : a.timing.gaps) {
    if (g.duration_s <= kMaxBridgedGapS) continue;
    std::ostringstream why;
    why << "gap of " << g.duration_s << " s at " << g.start_s << " s: walking bouts end there";
    a.warnings.push_back(why.str());
  }
  if (bridged > 0) {
    std::ostringstream why;
    why << bridged << " short hole(s) in the recording (under " << kMaxBridgedGapS << " s: lost samples) bridged";
    a.warnings.push_back(why.str());
  }
}

std::vector<WalkingBout> walkingBouts(const std::vector<std::size_t>& contacts, const std::vector<double>& time_s,
                                      const TimingReport& timing, double maxIntervalS, std::size_t minContacts) {
  std::vector<WalkingBout> bouts;
  std::size_t first = 0;
  for (std::size_t k = 1; k <= contacts.size(); ++k) {
    if (k < contacts.size()) {
      const bool tooLong = time_s[contacts[k]] - time_s[contacts[k - 1]] > maxIntervalS;
      const bool acrossGap = std::any_of(timing.gaps.begin(), timing.gaps.end(), [&](const Gap& g) {
        return g.duration_s > kMaxBridgedGapS && g.beforeIndex >= contacts[k - 1] && g.beforeIndex < contacts[k];
      });
      if (!tooLong && !acrossGap) continue;
    }
    if (k - first >= minContacts) bouts.push_back({time_s[contacts[first]], time_s[contacts[k - 1]], k - first});
    first = k;
  }
  return bouts;
}

std::vector<std::size_t> contactsInBouts(const std::vector<std::size_t>& contacts, const std::vector<double>& time_s,
                                         const std::vector<WalkingBout>& bouts) {
  std::vector<std::size_t> kept;
  for (std::size_t c : contacts) {
    const double t = time_s[c];
    if (std::any_of(bouts.begin(), bouts.end(), [t](const WalkingBout& b) { return t >= b.start_s && t <= b.end_s; })) {
      kept.push_back(c);
    }
  }
  return kept;
}

std::vector<SegmentStride> stridesFromContacts(const std::vector<double>& contacts, const std::vector<Side>& sides,
                                               const std::vector<WalkingBout>& bouts) {
  std::vector<SegmentStride> strides;
  std::size_t k = 0;
  for (const WalkingBout& bout : bouts) {
    while (k < contacts.size() && contacts[k] < bout.start_s) ++k;
    const std::size_t first = k;
    for (; k < contacts.size() && contacts[k] <= bout.end_s; ++k) {
      if (k < first + 2) continue;
      SegmentStride s;
      s.index = strides.size();
      s.side = k < sides.size() ? sides[k] : Side::Unknown;
      s.start_s = contacts[k - 2];
      s.end_s = contacts[k];
      s.duration_s = s.end_s - s.start_s;
      // Gait initiation and termination, as the foot's first and last strides: the bout's first stride
      // starts from standing (its first step is often a hesitation), its last ends in a stop.
      const bool last = k + 1 >= contacts.size() || contacts[k + 1] > bout.end_s;
      s.flags.partial = k == first + 2 || last;
      strides.push_back(s);
    }
  }
  return strides;
}

SegmentSummary summarizeSegment(const std::vector<SegmentStride>& strides, const std::vector<WalkingBout>& bouts,
                                double stepsPerInterval) {
  SegmentSummary summary;
  summary.stridesFound = strides.size();
  std::vector<double> times, lengths, speeds, stance, swing;
  double distance = 0;
  bool anyLength = false;
  for (const SegmentStride& s : strides) {
    if (s.length_m) {
      distance += *s.length_m;
      anyLength = true;
    }
    if (s.flags.any()) continue;
    ++summary.strides;
    times.push_back(s.duration_s);
    if (s.length_m) lengths.push_back(*s.length_m);
    if (s.speed_mps) speeds.push_back(*s.speed_mps);
    if (s.stancePct) stance.push_back(*s.stancePct);
    if (s.swingPct) swing.push_back(*s.swingPct);
  }
  if (anyLength) summary.distance_m = distance;
  summary.strideTime_s = statistic(times);
  summary.strideLength_m = statistic(lengths);
  summary.speed_mps = statistic(speeds);
  summary.stancePct = statistic(stance);
  summary.swingPct = statistic(swing);

  // Cadence as the foot's (stride_parameters.cpp): from the summary's strides, each two steps, so that it
  // agrees with the stride time beside it. A bout's first and last contacts are its least sure (a
  // recording started or stopped mid-walk cuts their swing: 100.6 steps/min for a 1.20 s stride time);
  // only without a stride in the summary, every contact interval of every bout: steps over their time.
  double walking = 0;
  std::size_t intervals = 0;
  for (const WalkingBout& b : bouts) {
    walking += b.end_s - b.start_s;
    intervals += b.steps - 1;
  }
  summary.duration_s = walking;
  if (summary.strideTime_s.n > 0 && summary.strideTime_s.mean > 0) {
    summary.cadenceStepsPerMin = 120 / summary.strideTime_s.mean;
  } else if (walking > 0 && intervals > 0) {
    summary.cadenceStepsPerMin = 60.0 * stepsPerInterval * static_cast<double>(intervals) / walking;
  }
  if (summary.cadenceStepsPerMin) summary.cadenceStridesPerMin = *summary.cadenceStepsPerMin / 2;
  return summary;
}

}  // namespace passo

#pragma once

#include <optional>
#include <string>
#include <vector>

#include "estimation/error.h"
#include "estimation/gait_result.h"
#include "estimation/recording.h"

namespace passo {

// The result for a sensor on a body segment that cannot integrate a foot's path (shank, thigh, lower
// back): gait events from the segment's signal, stride length from a pendulum model. Everything a
// placement cannot measure is absent (std::nullopt), never zero (interfaces.md: "fields that a placement
// cannot measure are absent").

enum class Side { Unknown, Left, Right };
const char* sideName(Side side);  // "left", "right", "unknown"

// A stride of one leg: from one initial contact of that leg to its next.
struct SegmentStride {
  std::size_t index = 0;
  Side side = Side::Unknown;
  double start_s = 0;  // the previous initial contact of the same leg
  double end_s = 0;    // this stride's initial contact
  double duration_s = 0;
  std::optional<double> toeOff_s;  // shank: the final contact inside the stride
  std::optional<double> length_m;  // from the placement's model, when the leg length is known
  std::optional<double> speed_mps;
  std::optional<double> stancePct;
  std::optional<double> swingPct;
  StrideFlags flags;  // lowQuality: implausible time or length (gait initiation is kept: short clinic walks)
};

// A stretch of continuous walking: at least kMinBoutSteps initial contacts no further apart than a step
// can take (after Mobilise-D's walking-bout definition: breaks longer than maxStepS end a bout).
struct WalkingBout {
  double start_s = 0;  // first initial contact
  double end_s = 0;    // last initial contact
  std::size_t steps = 0;
};

struct SegmentSummary {
  std::size_t strides = 0;       // strides used (no flag)
  std::size_t stridesFound = 0;  // all strides
  double duration_s = 0;         // walking time: the bouts' durations added
  std::optional<double> distance_m;
  std::optional<double> cadenceStridesPerMin;
  std::optional<double> cadenceStepsPerMin;
  Statistic strideTime_s;
  Statistic strideLength_m;  // n = 0: no model, or no leg length
  Statistic speed_mps;
  Statistic stancePct;  // shank only
  Statistic swingPct;
};

struct SegmentAnalysis {
  std::string placement;
  std::size_t samples = 0;
  double sampleRateHz = 0;
  double duration_s = 0;
  TimingReport timing;
  std::string eventMethod;  // which published method found the events
  std::string lengthModel;  // which stride-length model, with its constant; empty when none applied
  std::vector<double> initialContacts_s;
  std::vector<Side> initialContactSides;
  std::vector<double> finalContacts_s;  // shank only
  std::vector<WalkingBout> bouts;
  std::vector<SegmentStride> strides;
  SegmentSummary summary;
  std::vector<double> signal;        // the signal the events were found in (for plots), one per sample
  std::vector<double> signalTime_s;  // the samples' times, the contacts' time base
  std::string signalName;            // e.g. "vertical acceleration (m/s^2)"
  // Whether strides can be flagged as turns: the lower back knows its heading change (the yaw about the
  // vertical from gravity); a shank or thigh swinging about one axis does not.
  bool turnsFlagged = false;
  std::vector<WalkTurn> turns;  // the lower back's turns of kTrunkTurnDeg or more (waist_analysis.h)
  std::vector<std::string> warnings;
  std::vector<double> waypoints_s;  // the clinician's way-points (Recording page, W), from the first sample
};

// The summary over the strides with no flag, the bouts' walking time and the cadence (two steps a summary
// stride; without one, from every contact interval: `stepsPerInterval` is 1 when the contacts are both
// feet's (lower back), 2 when they are one leg's (shank, thigh: an interval is a stride)).
SegmentSummary summarizeSegment(const std::vector<SegmentStride>& strides, const std::vector<WalkingBout>& bouts,
                                double stepsPerInterval);

// Every time of the analysis (contacts, bouts, strides, the signal's times) made seconds
// from the recording's first sample `t0`, as interfaces.md has them: the analyses work in the recording's
// own times, which need not start at 0.
void timesFromFirstSample(SegmentAnalysis& a, double t0);

// The refusal of a recording too short for a segment's analysis: under 10 samples or 3 s, `duration_s` said
// to the hundredth (a vendor export's sample file of three samples lasts 0.015625 s).
std::optional<Error> tooShortForASegment(std::size_t samples, double duration_s);

// The recording's gaps as warnings: each one that ends a walking bout, and how many short holes were bridged;
// a stride with a hole over kMaxStrideHoleS in it is low quality (said once). `time_s`: the recording's
// sample times, in which the strides still are.
void addGapWarnings(SegmentAnalysis& a, const std::vector<double>& time_s);

// Walking bouts from initial contacts (sample indices into `time_s`): consecutive contacts at most
// `maxIntervalS` apart with no gap longer than kMaxBridgedGapS in the recording between them, at least
// `minContacts` of them.
inline constexpr std::size_t kMinBoutSteps = 4;
// A hole of a few samples (a dropped radio packet) does not end a walking bout: the contacts keep their
// timestamps and the models integrate over the samples' own intervals (the foot's navigation integrates
// across the same, navigation_filter.h). A longer gap does: what happened in it is unknown.
inline constexpr double kMaxBridgedGapS = 0.1;
std::vector<WalkingBout> walkingBouts(const std::vector<std::size_t>& contacts, const std::vector<double>& time_s,
                                      const TimingReport& timing, double maxIntervalS, std::size_t minContacts);

// The contacts (sample indices) that lie inside the bouts.
std::vector<std::size_t> contactsInBouts(const std::vector<std::size_t>& contacts, const std::vector<double>& time_s,
                                         const std::vector<WalkingBout>& bouts);

// Strides from initial contacts with alternating sides inside each bout: stride i ends at contact k and
// starts at contact k - 2 (the same leg's previous one). Lengths, speeds and phases are the caller's.
std::vector<SegmentStride> stridesFromContacts(const std::vector<double>& contacts_s, const std::vector<Side>& sides,
                                               const std::vector<WalkingBout>& bouts);

}  // namespace passo

#include "estimation/leg_segment_analysis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Eigenvalues>

#include "estimation/signal_filters.h"
#include "estimation/stride_models.h"
#include "estimation/zero_velocity.h"

namespace passo {

namespace {

enum class Segment { Shank, Thigh };

// A length or constant as people read it: three decimals.
std::string fixed3(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

// How the sensor turns over the whole recording: the gyro's principal axis and its share of the
// rotation (the scatter of the angular rate), and the share about the mean gravity direction.
struct RotationShape {
  Eigen::Vector3d axis;
  double principalShare = 0;
  double verticalShare = 0;
};

RotationShape rotationShape(const Recording& si) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  Eigen::Vector3d meanAcc = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < si.size(); ++k) {
    scatter += si.gyr[k] * si.gyr[k].transpose();
    meanAcc += si.acc[k];
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  RotationShape shape;
  shape.axis = eig.eigenvectors().col(2);
  const double total = scatter.trace();
  if (total > 0) {
    shape.principalShare = eig.eigenvalues()(2) / total;
    const Eigen::Vector3d up = meanAcc.normalized();
    shape.verticalShare = up.dot(scatter * up) / total;
  }
  return shape;
}

std::string percent(double share) {
  return std::to_string(static_cast<int>(std::lround(100 * share))) + " %";
}

// A leg swings about one horizontal (medio-lateral) axis; a trunk turns about the vertical with every
// step (the pelvis's rotation) and every turn, and about all three axes in between. Measured: a lower-back
// sensor (mobgap's straight walks and daily activities) has 35-79 % of its rotation about the vertical and
// 41-79 % about its main axis; a foot in loops with turns 4-9 % and 84-91 % (x-io's walks, eGait's shoes).
// The limits leave a leg's turning steps room.
constexpr double kMaxLegVerticalShare = 0.3;
constexpr double kMinLegPrincipalShare = 0.6;

Result<void> checkTurnsLikeALeg(const RotationShape& shape, const char* segment) {
  if (shape.verticalShare > kMaxLegVerticalShare) {
    return fail(std::string("does not move like a ") + segment + ": " + percent(shape.verticalShare) +
                " of its rotation is about the vertical, as a trunk turns (a leg swings about a horizontal "
                "axis): is the sensor on the lower back?");
  }
  if (shape.principalShare < kMinLegPrincipalShare) {
    return fail(std::string("does not move like a ") + segment + ": only " + percent(shape.principalShare) +
                " of its rotation is about one axis (a leg's swing is): is the sensor on the leg?");
  }
  return {};
}

// The sagittal angular rate: the gyro's principal axis (the leg turns mostly about its medio-lateral
// axis), signed so that the largest excursion, the swing, is positive.
std::vector<double> sagittalRate(const Recording& si, const Eigen::Vector3d& axis) {
  std::vector<double> rate(si.size());
  double hi = 0, lo = 0;
  for (std::size_t k = 0; k < si.size(); ++k) {
    rate[k] = si.gyr[k].dot(axis);
    hi = std::max(hi, rate[k]);
    lo = std::min(lo, rate[k]);
  }
  if (-lo > hi) {
    for (double& r : rate) r = -r;
  }
  return rate;
}

// The initial contact after a mid-swing peak at `from`: the leg's forward swing ends (the rate crosses
// zero) and the contact stops the shank's fall into stance: the first local minimum, or an inflection
// where the fall slows without turning (a soft landing shows no minimum), whichever comes first.
std::size_t firstMinimumAfter(const std::vector<double>& x, std::size_t from, std::size_t window) {
  const std::size_t to = std::min(x.size() - 3, from + window);
  std::size_t k = from + 1;
  while (k <= to && x[k] > 0) ++k;  // the end of the swing
  for (; k <= to; ++k) {
    if (x[k] <= x[k - 1] && x[k] < x[k + 1]) return k;
    const double before = x[k] - x[k - 2], here = x[k + 1] - x[k - 1], after = x[k + 2] - x[k];
    if (here < 0 && here > before && here >= after) return k;
  }
  return argMin(x, from, to);
}

std::size_t lastMinimumBefore(const std::vector<double>& x, std::size_t to, std::size_t window) {
  const std::size_t from = to > window ? to - window : 1;
  for (std::size_t k = to - 1; k >= from && k > 0; --k) {
    if (x[k] < 0 && x[k] <= x[k - 1] && x[k] < x[k + 1]) return k;
  }
  return argMin(x, from, to);
}

// The segment's angle over [from, to]: the rate integrated over the samples' own intervals (a few
// samples lost inside the stride keep its duration), with the drift removed that would make the angle at
// the two initial contacts equal (one stride of steady walking returns the leg to its pose).
std::vector<double> strideAngle(const std::vector<double>& rate, const std::vector<double>& time_s, std::size_t from,
                                std::size_t to) {
  std::vector<double> angle(to - from + 1, 0.0);
  for (std::size_t k = from + 1; k <= to; ++k) {
    angle[k - from] = angle[k - from - 1] + rate[k] * (time_s[k] - time_s[k - 1]);
  }
  const double drift = angle.back() / (time_s[to] - time_s[from]);
  for (std::size_t i = 0; i < angle.size(); ++i) angle[i] -= drift * (time_s[from + i] - time_s[from]);
  return angle;
}

// A sensor that stands still for this share of each gait cycle does so like a foot through its foot-flat
// (medianStillShare: feet 20-27 %, a thigh 3-8 %, a shank 0). It is said, not refused: a very slow walker's
// shank may rest as long, and no real shank or thigh recording was at hand to set a refusal on.
constexpr double kFootLikeStillShare = 0.15;

// The shank alone with the model's general constant: on the simulated leg its strides are 13 % long
// (LegSegments.ShankFindsEveryStrideAndItsEvents), and no real walk here validates it.
constexpr const char* kGeneralShankKWarning =
    "stride length from the general constant K = 1, not validated for a shank alone (13 % long on the simulated "
    "leg): fit the patient's K on a walk of known distance, or add the thigh sensor";
constexpr const char* kNoLegLengthWarning =
    "no stride length: the pendulum model needs the leg length (or the body height)";

std::optional<std::string> footLikeWarning(const Recording& si, const char* segment, Side side) {
  const auto share = medianStillShare(si, stancesOf(detectZeroVelocity(si)));
  if (!share || *share < kFootLikeStillShare) return std::nullopt;
  return "the sensor stands still for " + std::to_string(std::lround(100 * *share)) +
         " % of each gait cycle, as a foot does through its foot-flat, where a " + segment +
         " turns through its stance: is the sensor on the foot (analyse it as foot_" + sideName(side) + ")?";
}

// Whether peak i of `peaks` keeps a walker's rhythm: it is one of four consecutive peaks (three strides) whose
// intervals are within a quarter of their median and no longer than a stride can be. A walker's stride times
// vary by a few percent (walk-frail's 4 %); a standing leg's small turns come when they come.
bool inRhythm(const std::vector<std::size_t>& peaks, std::size_t i, const std::vector<double>& time_s,
              double maxStrideS) {
  for (std::size_t first = i >= 3 ? i - 3 : 0; first <= i && first + 3 < peaks.size(); ++first) {
    std::array<double, 3> d{};
    for (std::size_t j = 0; j < 3; ++j) d[j] = time_s[peaks[first + j + 1]] - time_s[peaks[first + j]];
    std::array<double, 3> sorted = d;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[1];
    if (sorted[2] <= maxStrideS &&
        std::all_of(d.begin(), d.end(), [&](double x) { return std::abs(x - median) <= 0.25 * median; })) {
      return true;
    }
  }
  return false;
}

// The swings: the sagittal rate's dominant peaks over minSwingPeakRadps, or, when the walk's own swings are
// slower than twice that, over half of them (the 80th percentile of the peaks: the swings are the tallest)
// and in a walker's rhythm (inRhythm: a leg's small turns while standing are not). A frail walker's thigh
// swings at 0.7-1.0 rad/s (walk-frail, 0.2 m/s), on both sides of Salarian's 50 deg/s, which is a shank's: 6 of
// its 20 strides were found. Never under minSlowSwingPeakRadps (20 deg/s).
std::vector<std::size_t> swingPeaks(const std::vector<double>& rate, const std::vector<double>& time_s,
                                    std::size_t spacing, const LegSegmentSettings& s) {
  auto candidates = dominantPeaks(rate, spacing, s.minSlowSwingPeakRadps);
  if (candidates.empty()) return candidates;
  std::vector<double> heights;
  for (std::size_t p : candidates) heights.push_back(rate[p]);
  const auto fast = heights.begin() + static_cast<std::ptrdiff_t>(heights.size() * 4 / 5);
  std::nth_element(heights.begin(), fast, heights.end());
  const double threshold = std::clamp(0.5 * *fast, s.minSlowSwingPeakRadps, s.minSwingPeakRadps);
  std::erase_if(candidates, [&](std::size_t p) { return rate[p] < threshold; });
  std::vector<std::size_t> swings;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (rate[candidates[i]] >= s.minSwingPeakRadps || inRhythm(candidates, i, time_s, s.maxStrideS)) {
      swings.push_back(candidates[i]);
    }
  }
  return swings;
}

Result<SegmentAnalysis> analyzeLeg(const Recording& si, Side side, const LegSegmentSettings& s, Segment segment,
                                   bool unitK) {
  SegmentAnalysis a;
  a.placement = std::string(segment == Segment::Shank ? "shank_" : "thigh_") + sideName(side);
  a.samples = si.size();
  a.sampleRateHz = si.sampleRateHz();
  a.duration_s = si.durationS();
  a.timing = analyzeTiming(si.time_s);
  a.eventMethod =
      "sagittal angular rate: mid-swing peaks, contacts at the minima around them (Aminian et al. "
      "2002; Salarian et al. 2004)";
  a.signalName = "sagittal angular rate (rad/s)";
  if (auto ok = checkSampleTiming(si, a.timing); !ok) return tl::unexpected(ok.error());
  if (auto tooShort = tooShortForASegment(si.size(), a.duration_s)) return tl::unexpected(*tooShort);
  if (auto ok = checkAngularRateRange(si); !ok) return tl::unexpected(ok.error());
  const RotationShape shape = rotationShape(si);
  if (auto ok = checkTurnsLikeALeg(shape, segment == Segment::Shank ? "shank" : "thigh"); !ok) {
    return tl::unexpected(ok.error());
  }
  const double fs = a.sampleRateHz;
  const std::vector<double> rate = gaussianSmooth(sagittalRate(si, shape.axis), 0.01 * fs);
  a.signal = rate;
  a.signalTime_s = si.time_s;
  const auto peaks = swingPeaks(rate, si.time_s, static_cast<std::size_t>(s.minStrideS * fs / 2), s);
  // Contacts around each swing; a swing whose contact lies beyond a gap is dropped.
  const auto window = static_cast<std::size_t>(0.5 * fs);
  std::vector<std::size_t> ic, fc;
  for (std::size_t p : peaks) {
    if (p < 2 || p + 2 >= rate.size()) continue;
    ic.push_back(firstMinimumAfter(rate, p, window));
    fc.push_back(lastMinimumBefore(rate, p, window));
  }
  std::vector<double> contacts;
  for (std::size_t c : ic) contacts.push_back(si.time_s[c]);
  if (segment == Segment::Shank) {
    for (std::size_t c : fc) a.finalContacts_s.push_back(si.time_s[c]);
  }
  // Walking bouts: one leg's initial contacts at most maxStrideS apart (a bout's "steps" are its strides).
  const std::vector<WalkingBout> bouts = walkingBouts(ic, si.time_s, a.timing, s.maxStrideS, 3);
  if (bouts.empty()) {
    return fail("no walking found: fewer than three swings in a row (a sensor on the " +
                std::string(segment == Segment::Shank ? "shank" : "thigh") +
                " shows one fast sagittal rotation at each swing)");
  }
  a.bouts = bouts;
  const double k = unitK ? 1.0 : s.k.value_or(1.0);
  std::size_t c = 0;
  for (const WalkingBout& b : bouts) {
    while (c < contacts.size() && contacts[c] < b.start_s) ++c;
    const std::size_t start = c;
    for (; c < contacts.size() && contacts[c] <= b.end_s; ++c) {
      a.initialContacts_s.push_back(contacts[c]);
      a.initialContactSides.push_back(side);
      if (c == start) continue;
      SegmentStride stride;
      stride.index = a.strides.size();
      stride.side = side;
      stride.start_s = contacts[c - 1];
      stride.end_s = contacts[c];
      stride.duration_s = stride.end_s - stride.start_s;
      // This stride's final contact: the one before its swing (between the two initial contacts).
      const std::size_t to = fc[c];
      if (segment == Segment::Shank && to > ic[c - 1] && to < ic[c]) {  // the thigh's toe-off is not validated
        stride.toeOff_s = si.time_s[to];
        stride.stancePct = 100 * (*stride.toeOff_s - stride.start_s) / stride.duration_s;
        stride.swingPct = 100 - *stride.stancePct;
      }
      if (s.legLength_m) {
        const std::vector<double> angle = strideAngle(rate, si.time_s, ic[c - 1], ic[c]);
        double length = 0;
        if (segment == Segment::Thigh) {
          const auto [lo, hi] = std::minmax_element(angle.begin(), angle.end());
          length = k * miyazakiStrideLength(*s.legLength_m, *hi, *lo);
        } else if (stride.toeOff_s) {
          const double excursion = std::abs(angle[to - ic[c - 1]] - angle.front());
          length = k * miyazakiStrideLength(*s.legLength_m, excursion, 0.0);
        }
        if (length > 0) {
          stride.length_m = length;
          stride.speed_mps = length / stride.duration_s;
          if (length < 0.1 || length > 2.8) stride.flags.lowQuality = true;
        }
      }
      if (stride.duration_s < s.minStrideS || stride.duration_s > s.maxStrideS) stride.flags.lowQuality = true;
      // Gait termination: the last swing of a bout ends in a stop, not in a steady heel strike.
      if (c + 1 >= contacts.size() || contacts[c + 1] > b.end_s) stride.flags.partial = true;
      a.strides.push_back(stride);
    }
  }
  if (s.legLength_m && segment == Segment::Shank && !unitK && !s.k) a.warnings.emplace_back(kGeneralShankKWarning);
  if (s.legLength_m) {
    a.lengthModel = segment == Segment::Thigh
                        ? "thigh pendulum (Miyazaki 1997), L = " + fixed3(*s.legLength_m) + " m, K = " + fixed3(k)
                        : "leg pendulum over stance from the shank's excursion, L = " + fixed3(*s.legLength_m) +
                              " m, K = " + fixed3(k);
  } else {
    a.warnings.emplace_back(kNoLegLengthWarning);
  }
  if (auto footLike = footLikeWarning(si, segment == Segment::Shank ? "shank" : "thigh", side)) {
    a.warnings.push_back(*footLike);
  }
  addGapWarnings(a, si.time_s);
  a.summary = summarizeSegment(a.strides, a.bouts, 2.0);  // one leg's contacts: an interval is a stride
  return a;
}

// The analyses work in the recording's times; what they return counts from its first sample.
Result<SegmentAnalysis> fromFirstSample(Result<SegmentAnalysis> a, const Recording& si) {
  if (a) {
    a->waypoints_s = waypointTimes(si);
    timesFromFirstSample(*a, si.time_s.front());
  }
  return a;
}

}  // namespace

Result<SegmentAnalysis> analyzeShank(const Recording& si, Side side, const LegSegmentSettings& settings) {
  return fromFirstSample(analyzeLeg(si, side, settings, Segment::Shank, false), si);
}

Result<SegmentAnalysis> analyzeThigh(const Recording& si, Side side, const LegSegmentSettings& settings) {
  return fromFirstSample(analyzeLeg(si, side, settings, Segment::Thigh, false), si);
}

Result<SegmentAnalysis> analyzeShankWithThigh(const Recording& shank, const Recording& thigh, Side side,
                                              const LegSegmentSettings& settings) {
  if (!settings.thighLength_m || !settings.shankLength_m) {
    return fail("the double-segment model needs the thigh and shank lengths (or the leg length, or the height)");
  }
  LegSegmentSettings eventsOnly = settings;
  eventsOnly.legLength_m.reset();
  auto a = analyzeLeg(shank, side, eventsOnly, Segment::Shank, false);
  if (!a) return a;
  std::erase(a->warnings, std::string(kNoLegLengthWarning));  // the events-only pass had no length to give
  if (thigh.size() < 2) return fail("the thigh recording is empty");
  const double fsThigh = thigh.sampleRateHz();
  const std::vector<double> shankRate = a->signal;
  const RotationShape thighShape = rotationShape(thigh);
  if (auto ok = checkTurnsLikeALeg(thighShape, "thigh"); !ok) return fail("the thigh recording " + ok.error().message);
  const std::vector<double> thighRate = gaussianSmooth(sagittalRate(thigh, thighShape.axis), 0.01 * fsThigh);
  // The thigh's sample at a time of the shank's (the two share a time base: one device's two sensors, or
  // two devices aligned on host time).
  auto thighIndex = [&](double t) {
    const auto it = std::lower_bound(thigh.time_s.begin(), thigh.time_s.end(), t);
    return static_cast<std::size_t>(
        std::min<std::ptrdiff_t>(it - thigh.time_s.begin(), static_cast<std::ptrdiff_t>(thigh.size()) - 1));
  };
  auto shankIndex = [&](double t) {
    const auto it = std::lower_bound(shank.time_s.begin(), shank.time_s.end(), t);
    return static_cast<std::size_t>(it - shank.time_s.begin());
  };
  if (a->strides.front().start_s < thigh.time_s.front() || a->strides.back().end_s > thigh.time_s.back()) {
    return fail("the thigh recording does not cover the shank's strides: are they on one time base?");
  }
  const double k = settings.k.value_or(1.0);
  for (SegmentStride& stride : a->strides) {
    if (!stride.toeOff_s) continue;
    // The swing's excursions: each segment's angle from toe-off to the stride's initial contact.
    const std::size_t s0 = shankIndex(stride.start_s), s1 = shankIndex(stride.end_s),
                      sTo = shankIndex(*stride.toeOff_s);
    const std::size_t t0 = thighIndex(stride.start_s), t1 = thighIndex(stride.end_s),
                      tTo = thighIndex(*stride.toeOff_s);
    const std::vector<double> shankAngle = strideAngle(shankRate, shank.time_s, s0, s1);
    const std::vector<double> thighAngle = strideAngle(thighRate, thigh.time_s, t0, t1);
    const double shankSwing = std::abs(shankAngle.back() - shankAngle[sTo - s0]);
    const double thighSwing = std::abs(thighAngle.back() - thighAngle[tTo - t0]);
    const double length =
        k * aminianStrideLength(*settings.thighLength_m, *settings.shankLength_m, thighSwing, shankSwing);
    stride.length_m = length;
    stride.speed_mps = length / stride.duration_s;
    if (length < 0.1 || length > 2.8) stride.flags.lowQuality = true;
  }
  a->lengthModel = "thigh and shank double segment (Aminian et al. 2002), thigh " + fixed3(*settings.thighLength_m) +
                   " m, shank " + fixed3(*settings.shankLength_m) + " m, K = " + fixed3(k);
  a->summary = summarizeSegment(a->strides, a->bouts, 2.0);
  return fromFirstSample(std::move(a), shank);
}

Result<std::vector<double>> legUnitStrides(const Recording& si, const std::string& placement,
                                           LegSegmentSettings settings) {
  if (!settings.legLength_m) return fail("the pendulum model needs the leg length (or the body height)");
  const Segment segment = placement.rfind("thigh", 0) == 0 ? Segment::Thigh : Segment::Shank;
  auto a = analyzeLeg(si, Side::Unknown, settings, segment, true);
  if (!a) return tl::unexpected(a.error());
  std::vector<double> lengths;
  for (const SegmentStride& s : a->strides) {
    if (s.length_m) lengths.push_back(*s.length_m);
  }
  return lengths;
}

}  // namespace passo

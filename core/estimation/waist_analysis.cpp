#include "estimation/waist_analysis.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "estimation/signal_filters.h"
#include "estimation/stride_models.h"

namespace passo {

namespace {

// The signals the method works on, in the gravity frame of the moment.
struct VerticalSignals {
  std::vector<double> acc;      // vertical acceleration, gravity removed, up positive, m/s^2
  std::vector<double> yawRate;  // angular rate about the vertical, anticlockwise seen from above, rad/s
};

Result<VerticalSignals> verticalSignals(const Recording& si, double windowS) {
  const double fs = si.sampleRateHz();
  const auto half = static_cast<std::size_t>(std::max(1.0, std::round(windowS * fs / 2)));
  // The direction follows posture over `windowS`; the magnitude over five times longer, because a boxcar
  // of a few steps still passes some of the step-frequency acceleration it is meant to average out.
  const std::vector<Eigen::Vector3d> gravity = movingAverage(si.acc, half);
  const std::vector<Eigen::Vector3d> slowGravity = movingAverage(si.acc, 5 * half);
  VerticalSignals v;
  v.acc.resize(si.size());
  v.yawRate.resize(si.size());
  for (std::size_t k = 0; k < si.size(); ++k) {
    const double g = slowGravity[k].norm();
    if (g < 4.0) {
      return fail("the accelerometer does not show gravity around " + std::to_string(si.time_s[k]) + " s (mean |f| " +
                  std::to_string(g) + " m/s^2): are the units right?");
    }
    const Eigen::Vector3d up = gravity[k].normalized();  // specific force at rest points up
    v.acc[k] = si.acc[k].dot(up) - g;
    v.yawRate[k] = si.gyr[k].dot(up);
  }
  return v;
}

// How much of the bout's turning must agree with the alternation for the sides to be named.
constexpr double kSideAgreement = 0.3;

// Left/right of a bout's contacts: the pelvis turns clockwise (seen from above) after a right heel strike.
// The sides alternate, so the bout's phase is the one that agrees best with every step's mean yaw rate;
// a bout whose steps disagree among themselves stays unknown.
void assignSides(const std::vector<std::size_t>& contacts, std::size_t from, std::size_t to,
                 const std::vector<double>& yawRate, std::vector<Side>& sides) {
  double score = 0, total = 0;
  for (std::size_t k = from; k + 1 < to; ++k) {
    double sum = 0;
    for (std::size_t i = contacts[k]; i < contacts[k + 1]; ++i) sum += yawRate[i];
    const double mean = sum / static_cast<double>(contacts[k + 1] - contacts[k]);
    score += ((k - from) % 2 == 0 ? 1.0 : -1.0) * mean;
    total += std::abs(mean);
  }
  const bool consistent = total > 0 && std::abs(score) > kSideAgreement * total;
  for (std::size_t k = from; k < to; ++k) {
    const bool even = (k - from) % 2 == 0;
    const bool clockwiseAfterEven = score < 0;
    sides[k] = !consistent ? Side::Unknown : (even == clockwiseAfterEven) ? Side::Right : Side::Left;
  }
}

// The vertical excursion of the trunk over one step, peak to peak: the step's fundamental, one period of
// the vertical acceleration per step, integrated twice (a sinusoid's displacement is its acceleration over
// w^2). The centre of mass rises and falls close to a sinusoid at the step frequency (Gard, Miff and Kuo
// 2004, Hum Mov Sci 22(6)), and the inverted pendulum is that motion; what a daily activity adds at other
// frequencies (reaching, bending, shuffling) is left out. The double integration of the whole signal
// took those in: slow shuffling steps of 0.2 m came out with 4 cm of excursion, and mobgap's daily
// activities' stride lengths 41 % long (35 % now; the straight walks 4.6 -> 3.8 %). Each sample counts for
// its own interval, so a few samples lost inside the step keep the step's duration.
double verticalExcursion(const std::vector<double>& acc, const std::vector<double>& time_s, std::size_t from,
                         std::size_t to) {
  const double period = time_s[to] - time_s[from];  // one step: the next contact starts the next step
  const double w = 2 * std::numbers::pi / period;
  double inPhase = 0, quadrature = 0;
  for (std::size_t i = from; i < to; ++i) {
    const double t = time_s[i] - time_s[from];
    const double dt = time_s[i + 1] - time_s[i];
    inPhase += acc[i] * std::cos(w * t) * dt;
    quadrature += acc[i] * std::sin(w * t) * dt;
  }
  const double amplitude = 2 / period * std::hypot(inPhase, quadrature);  // of the acceleration, m/s^2
  return 2 * amplitude / (w * w);
}

std::string modelDescription(const WaistSettings& s, double k) {
  std::ostringstream out;
  if (s.model == WaistLengthModel::InvertedPendulum) {
    out << "inverted pendulum (Zijlstra and Hof 2003), l = " << *s.pendulumLength_m << " m, K = " << k;
  } else {
    out << "peak-to-peak vertical acceleration (Fang et al. 2005), K = " << k;
  }
  return out.str();
}

// Step lengths with the model's constant K, one per pair of consecutive contacts in a bout (0 between
// bouts). The seed's peak-to-peak model is written for a stride as two steps, s = s1 + s2: per step,
// 2 K sqrt(A_max - A_min) of the step.
std::vector<double> stepLengths(const SegmentAnalysis& a, const std::vector<double>& time_s,
                                const std::vector<std::size_t>& contacts, const std::vector<double>& acc,
                                const std::vector<double>& smoothAcc, const WaistSettings& s, double k) {
  std::vector<double> steps(contacts.size(), 0.0);
  std::size_t from = 0;
  for (const WalkingBout& bout : a.bouts) {
    for (std::size_t i = from; i + 1 < from + bout.steps; ++i) {
      const std::size_t i0 = contacts[i], i1 = contacts[i + 1];
      if (s.model == WaistLengthModel::InvertedPendulum) {
        steps[i] = zijlstraStepLength(*s.pendulumLength_m, verticalExcursion(acc, time_s, i0, i1), k);
      } else {
        const auto [lo, hi] = std::minmax_element(smoothAcc.begin() + static_cast<std::ptrdiff_t>(i0),
                                                  smoothAcc.begin() + static_cast<std::ptrdiff_t>(i1) + 1);
        steps[i] = fangStrideLength(*hi, *lo, k) / 2;
      }
    }
    from += bout.steps;
  }
  return steps;
}

void addLengths(SegmentAnalysis& a, const std::vector<double>& steps) {
  for (SegmentStride& stride : a.strides) {
    // The stride's last contact, found by time; its two steps precede it.
    const auto end = static_cast<std::size_t>(
        std::lower_bound(a.initialContacts_s.begin(), a.initialContacts_s.end(), stride.end_s) -
        a.initialContacts_s.begin());
    const double length = steps[end - 2] + steps[end - 1];
    stride.length_m = length;
    stride.speed_mps = length / stride.duration_s;
    if (length < 0.1 || length > 2.5) stride.flags.lowQuality = true;
  }
}

// A stride whose heading changes by more than kTurnDeg is a turn: the pelvis's rotation with each step
// cancels over a stride's two steps, a turn's does not. The inverted pendulum and the clinical summary are
// for straight walking, so turns are flagged and left out of the summary, as the foot's are. (On mobgap's
// straight walks, Test5, 3 of 51 strides turn more; on its daily activities, Test11, about half.)
void flagTurns(std::vector<SegmentStride>& strides, const std::vector<double>& time_s,
               const std::vector<double>& yawRate) {
  auto at = [&](double t) {
    return static_cast<std::size_t>(std::lower_bound(time_s.begin(), time_s.end(), t) - time_s.begin());
  };
  for (SegmentStride& stride : strides) {
    double heading = 0;
    for (std::size_t i = at(stride.start_s); i < at(stride.end_s); ++i)
      heading += yawRate[i] * (time_s[i + 1] - time_s[i]);
    if (std::abs(heading) > kTurnDeg * std::numbers::pi / 180) stride.flags.turn = true;
  }
}

// The trunk's turns: runs of the smoothed yaw rate above the edge threshold that peak above the peak
// threshold, one direction each, kept when they turn kTrunkTurnDeg or more.
std::vector<WalkTurn> trunkTurns(const std::vector<double>& yawRate, const std::vector<double>& time_s, double fs) {
  constexpr double deg = 180 / std::numbers::pi;
  const std::vector<double> rate = boxGaussianSmooth(yawRate, kTrunkTurnSmoothingS * fs);
  std::vector<WalkTurn> turns;
  std::size_t k = 0;
  while (k < rate.size()) {
    if (std::abs(rate[k]) * deg <= kTrunkTurnEdgeDegps) {
      ++k;
      continue;
    }
    const bool left = rate[k] > 0;
    const std::size_t from = k;
    double peak = 0, angle = 0;
    for (; k < rate.size() && (rate[k] > 0) == left && std::abs(rate[k]) * deg > kTrunkTurnEdgeDegps; ++k) {
      peak = std::max(peak, std::abs(rate[k]) * deg);
      if (k + 1 < rate.size()) angle += rate[k] * (time_s[k + 1] - time_s[k]) * deg;
    }
    if (peak > kTrunkTurnPeakDegps && std::abs(angle) >= kTrunkTurnDeg) {
      turns.push_back({time_s[from], time_s[k - 1], angle});
    }
  }
  return turns;
}

// The heel strike precedes the loading peak: it is where the acceleration rises fastest on the way up to
// it (the impact), searched over the `windowS` before the peak.
std::size_t steepestRise(const std::vector<double>& x, std::size_t peak, std::size_t window) {
  std::size_t best = peak;
  double slope = 0;
  for (std::size_t k = peak > window ? peak - window : 1; k <= peak && k + 1 < x.size(); ++k) {
    const double d = x[k + 1] - x[k - 1];
    if (d > slope) {
      slope = d;
      best = k;
    }
  }
  return best;
}

// The loading peaks that rise at least `minRise` from the trough before them (the single support's, since
// the previous peak, at most `window` back). The peaks' own threshold is against gravity, whose estimate is
// off where the posture changes within its window (the mean of two directions is shorter than either):
// mobgap's HA001 holds still for its first 4 s in a posture 12-20 deg from its walking's, the vertical
// signal flat at +0.5 m/s^2, and the bumps on it had been taken for 4 steps. A loading peak is a rise from the trough
// of the step before; on the reference's walking bouts this rule keeps every contact found (F1 unchanged).
std::vector<std::size_t> risingFromTheirTrough(const std::vector<double>& x, const std::vector<std::size_t>& peaks,
                                               double minRise, std::size_t window) {
  std::vector<std::size_t> kept;
  std::size_t previous = 0;
  for (std::size_t p : peaks) {
    const std::size_t from = std::max(previous, p > window ? p - window : 0);
    previous = p;
    const double trough = *std::min_element(x.begin() + static_cast<std::ptrdiff_t>(from),
                                            x.begin() + static_cast<std::ptrdiff_t>(p) + 1);
    if (x[p] - trough >= minRise) kept.push_back(p);
  }
  return kept;
}

struct Detection {
  SegmentAnalysis analysis;
  std::vector<std::size_t> contacts;  // sample indices
  VerticalSignals vertical;
  std::vector<double> smoothAcc;
};

Result<Detection> detect(const Recording& si, const WaistSettings& s) {
  Detection d;
  SegmentAnalysis& a = d.analysis;
  a.placement = "waist";
  a.samples = si.size();
  a.sampleRateHz = si.sampleRateHz();
  a.duration_s = si.durationS();
  a.timing = analyzeTiming(si.time_s);
  a.eventMethod = "vertical acceleration loading peaks (Zijlstra and Hof 2003; McCamley et al. 2012)";
  a.signalName = "vertical acceleration (m/s^2)";
  if (auto ok = checkSampleTiming(si, a.timing); !ok) return tl::unexpected(ok.error());
  if (si.size() < 10 || a.duration_s < 3) {
    return fail("too short to analyse: " + std::to_string(a.duration_s) + " s (at least 3 s of walking)");
  }
  if (auto ok = checkAngularRateRange(si); !ok) return tl::unexpected(ok.error());
  // The trunk turns slowly: a sensor whose angular rate often exceeds what a pelvis does in walking is on
  // a foot or a shank, and its loading peaks would be swings.
  const double p99 = angularRatePercentile(si, 0.99);
  if (p99 > s.maxTrunkRateRadps) {
    auto degrees = [](double radps) { return std::to_string(std::lround(radps * 180 / std::numbers::pi)); };
    return fail("does not move like a lower back: its angular rate reaches " + degrees(p99) +
                " deg/s (99th percentile; a trunk turns below " + degrees(s.maxTrunkRateRadps) +
                " deg/s): is the sensor on a foot or a leg?");
  }
  auto vertical = verticalSignals(si, s.verticalWindowS);
  if (!vertical) return tl::unexpected(vertical.error());
  d.vertical = std::move(*vertical);
  const double fs = a.sampleRateHz;
  d.smoothAcc = gaussianSmooth(d.vertical.acc, s.smoothingS * fs);
  auto peaks = dominantPeaks(d.smoothAcc, static_cast<std::size_t>(s.minStepS * fs), s.minPeakMps2);
  peaks = risingFromTheirTrough(d.smoothAcc, peaks, s.minPeakMps2, static_cast<std::size_t>(s.maxStepS * fs));
  for (std::size_t& p : peaks) p = steepestRise(d.smoothAcc, p, static_cast<std::size_t>(0.15 * fs));
  a.bouts = walkingBouts(peaks, si.time_s, a.timing, s.maxStepS, kMinBoutSteps);
  d.contacts = contactsInBouts(peaks, si.time_s, a.bouts);
  if (a.bouts.empty()) {
    return fail("no walking found: no " + std::to_string(kMinBoutSteps) +
                " steps in a row (a lower-back sensor shows a loading peak at each heel strike)");
  }
  for (std::size_t c : d.contacts) a.initialContacts_s.push_back(si.time_s[c]);
  a.initialContactSides.assign(d.contacts.size(), Side::Unknown);
  std::size_t from = 0;
  for (const WalkingBout& b : a.bouts) {
    assignSides(d.contacts, from, from + b.steps, d.vertical.yawRate, a.initialContactSides);
    from += b.steps;
  }
  a.strides = stridesFromContacts(a.initialContacts_s, a.initialContactSides, a.bouts);
  for (SegmentStride& stride : a.strides) {
    if (stride.duration_s > 2 * s.maxStepS) stride.flags.lowQuality = true;
  }
  flagTurns(a.strides, si.time_s, d.vertical.yawRate);
  a.turnsFlagged = true;
  a.turns = trunkTurns(d.vertical.yawRate, si.time_s, fs);
  a.signal = d.smoothAcc;
  a.signalTime_s = si.time_s;
  addGapWarnings(a, si.time_s);
  return d;
}

}  // namespace

TurnStatistics turnStatistics(const std::vector<WalkTurn>& turns) {
  TurnStatistics out;
  out.count = turns.size();
  if (turns.empty()) return out;
  for (const WalkTurn& t : turns) {
    out.meanDeg += std::abs(t.deg);
    out.meanDuration_s += t.end_s - t.start_s;
  }
  out.meanDeg /= static_cast<double>(turns.size());
  out.meanDuration_s /= static_cast<double>(turns.size());
  return out;
}

Result<SegmentAnalysis> analyzeWaist(const Recording& si, const WaistSettings& s) {
  auto d = detect(si, s);
  if (!d) return tl::unexpected(d.error());
  SegmentAnalysis& a = d->analysis;
  const bool pendulum = s.model == WaistLengthModel::InvertedPendulum;
  const bool canModel = pendulum ? s.pendulumLength_m.has_value() : s.k.has_value();
  if (canModel) {
    const double k = s.k.value_or(kGeneralPendulumK);
    addLengths(a, stepLengths(a, si.time_s, d->contacts, d->vertical.acc, d->smoothAcc, s, k));
    a.lengthModel = modelDescription(s, k);
  } else {
    a.warnings.emplace_back(pendulum ? "no stride length: the inverted pendulum needs the sensor's height (leg length)"
                                     : "no stride length: the peak-to-peak model needs the person's constant K");
  }
  a.summary = summarizeSegment(a.strides, a.bouts, 1.0);
  a.waypoints_s = waypointTimes(si);
  timesFromFirstSample(a, si.time_s.front());  // interfaces.md: seconds from the first sample
  return std::move(d->analysis);
}

Result<std::vector<double>> waistUnitSteps(const Recording& si, WaistSettings s) {
  if (s.model == WaistLengthModel::InvertedPendulum && !s.pendulumLength_m) {
    return fail("the inverted pendulum needs the sensor's height (leg length)");
  }
  auto d = detect(si, s);
  if (!d) return tl::unexpected(d.error());
  std::vector<double> steps = stepLengths(d->analysis, si.time_s, d->contacts, d->vertical.acc, d->smoothAcc, s, 1.0);
  std::erase(steps, 0.0);
  return steps;
}

}  // namespace passo

#include "estimation/waist_analysis.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "estimation/signal_filters.h"
#include "estimation/stride_models.h"

namespace passo {

namespace {

// The signals the method works on, in the gravity frame of the moment.
struct VerticalSignals {
  std::vector<double> acc;          // vertical acceleration, gravity removed, up positive, m/s^2
  std::vector<double> yawRate;      // angular rate about the vertical, anticlockwise seen from above, rad/s
  std::vector<Eigen::Vector3d> up;  // the vertical in the sensor's frame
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
  v.up.resize(si.size());
  for (std::size_t k = 0; k < si.size(); ++k) {
    const double g = slowGravity[k].norm();
    if (g < 4.0) {
      return fail("the accelerometer does not show gravity around " + std::to_string(si.time_s[k]) + " s (mean |f| " +
                  std::to_string(g) + " m/s^2): are the units right?");
    }
    const Eigen::Vector3d up = gravity[k].normalized();  // specific force at rest points up
    v.acc[k] = si.acc[k].dot(up) - g;
    v.yawRate[k] = si.gyr[k].dot(up);
    v.up[k] = up;
  }
  return v;
}

constexpr double kForwardLagS = 0.25;         // the walking direction's cross-covariance lags, either side
constexpr double kLateralSmoothingS = 0.12;   // sigma: the step frequency falls to 0.4, the stride's to 0.8
constexpr double kLateralBaselineS = 1.5;     // sigma of the sway's baseline: a few strides
constexpr double kDoubleSupportMiddle = 0.1;  // of the step, from the contact
constexpr double kTransferToContactS = 0.1;   // a loading contact this close to where a transfer puts its contact is it
constexpr double kSameStepS = 0.25;           // a transfer this close to a loading contact is that step's

// The walking direction in the sensor's frame, forwards: the horizontal direction whose acceleration leads
// the vertical one. The trunk is thrown forwards until a heel strikes and braked after it, and the vertical
// acceleration peaks after the strike, in the loading (Zijlstra and Hof 2003): the forward acceleration
// runs a fifth of a second ahead of the vertical, at the step frequency. The sway sideways comes once a
// stride, at half that frequency, and averages out of the cross-covariance with the vertical. So forwards
// is where the cross-covariance with the vertical later is positive and with the vertical earlier
// negative: its odd part over lags of up to a quarter of a second. (On mobgap's nine trials, straight and
// daily, the odd part has the same sign at every lag from 50 to 200 ms.) From `acc`, the specific force in
// the sensor's frame, over the `walking` samples only.
Eigen::Vector3d walkingDirection(const std::vector<Eigen::Vector3d>& acc, const VerticalSignals& v,
                                 const std::vector<bool>& walking, std::size_t maxLag) {
  std::vector<double> sum(v.acc.size() + 1, 0.0);  // sum[k]: the vertical's over samples 0..k-1
  for (std::size_t k = 0; k < v.acc.size(); ++k) sum[k + 1] = sum[k] + v.acc[k];
  Eigen::Vector3d odd = Eigen::Vector3d::Zero();
  for (std::size_t k = maxLag; k + maxLag < v.acc.size(); ++k) {
    if (!walking[k]) continue;
    // The vertical over the lags after k less the vertical over the lags before it.
    const double laterMinusEarlier = (sum[k + maxLag + 1] - sum[k + 1]) - (sum[k] - sum[k - maxLag]);
    const Eigen::Vector3d horizontal = acc[k] - acc[k].dot(v.up[k]) * v.up[k];
    odd += horizontal * laterMinusEarlier;
  }
  return odd.isZero() ? odd : odd.normalized();  // zero: no walking to tell it
}

// The samples of the loading contacts' walking bouts: where the trunk walks, and its forward acceleration
// is the walk's (not a sit-to-stand's or a bend's, which move it forwards and up together too).
std::vector<bool> whileLoading(const std::vector<std::size_t>& loadingContacts, const std::vector<double>& time_s,
                               const TimingReport& timing, double maxStepS) {
  std::vector<bool> walking(time_s.size(), false);
  for (const WalkingBout& bout : walkingBouts(loadingContacts, time_s, timing, maxStepS, kMinBoutSteps)) {
    const auto from = std::lower_bound(time_s.begin(), time_s.end(), bout.start_s) - time_s.begin();
    const auto to = std::upper_bound(time_s.begin(), time_s.end(), bout.end_s) - time_s.begin();
    std::fill(walking.begin() + from, walking.begin() + to, true);
  }
  return walking;
}

// The trunk's lateral acceleration (the specific force along up x forward), the sway of a stride: low-passed
// (kLateralSmoothingS) to keep the stride's fundamental, less its slow baseline (kLateralBaselineS), which a turn's
// centripetal acceleration and a lean of the posture put there.
std::vector<double> lateralSway(const std::vector<Eigen::Vector3d>& acc, const VerticalSignals& v,
                                const Eigen::Vector3d& forward, double fs) {
  std::vector<double> lateral(v.acc.size());
  for (std::size_t k = 0; k < lateral.size(); ++k) lateral[k] = acc[k].dot(v.up[k].cross(forward).normalized());
  std::vector<double> sway = gaussianSmooth(lateral, kLateralSmoothingS * fs);
  const std::vector<double> baseline = boxGaussianSmooth(lateral, kLateralBaselineS * fs);
  for (std::size_t k = 0; k < sway.size(); ++k) sway[k] -= baseline[k];
  return sway;
}

struct WeightTransfer {
  std::size_t sample;  // where the sway crosses zero
  int towards;         // the sign of the sway after it: +1 along the lateral axis
};

// The weight transfers: where the lateral sway changes sign, each counted once the sway has gone past
// `minSway` on the new side (a hysteresis: standing's small sway, and noise about zero, are no steps).
// In the frontal plane the trunk moves as an inverted pendulum over the stance foot: it accelerates away
// from that foot until the other foot lands and takes the weight, then away from the new one; the
// acceleration crosses zero in the double support, when the centre of mass passes between the feet
// (Hof, Gazendam and Sinke 2005, "The condition for dynamic stability", J Biomech 38(1)).
std::vector<WeightTransfer> weightTransfers(const std::vector<double>& sway, double minSway) {
  std::vector<WeightTransfer> transfers;
  int side = 0;  // the side the sway was last past minSway on: -1, +1, or 0 before it ever was
  std::size_t crossing = 0;
  for (std::size_t k = 1; k < sway.size(); ++k) {
    if ((sway[k - 1] > 0) != (sway[k] > 0)) crossing = k;
    const int now = sway[k] > minSway ? 1 : sway[k] < -minSway ? -1 : 0;
    if (now == 0 || now == side) continue;
    if (side != 0) transfers.push_back({crossing, now});
    side = now;
  }
  return transfers;
}

// Initial contacts with the direction of the weight transfer that goes with each.
struct SidedContacts {
  std::vector<std::size_t> contacts;  // sample indices, in time order
  std::vector<int> towards;           // each one's WeightTransfer::towards (0: no transfer's)
};

// Each weight transfer's initial contact: the loading contact (the vertical signal's heel strike) where the
// transfer puts one, else the transfer less the time from the contact to the double support's middle: a
// tenth of the step (a double support is about a fifth of it; Perry and Burnfield 2010).
SidedContacts contactsAtTransfers(const std::vector<WeightTransfer>& transfers,
                                  const std::vector<std::size_t>& loadingContacts, const std::vector<double>& time_s,
                                  double maxStepS) {
  SidedContacts out;
  for (std::size_t i = 0; i < transfers.size(); ++i) {
    const double at = time_s[transfers[i].sample];
    // The step: since the transfer before (the first: a typical half second).
    const double step = i > 0 ? std::min(at - time_s[transfers[i - 1].sample], maxStepS) : 0.5;
    const double expected = at - kDoubleSupportMiddle * step;
    auto index = static_cast<std::size_t>(std::lower_bound(time_s.begin(), time_s.end(), expected) - time_s.begin());
    // The loading contacts either side of the expected time, the nearer taken if close enough.
    const auto next = std::lower_bound(loadingContacts.begin(), loadingContacts.end(), index);
    double nearest = kTransferToContactS;
    for (auto c = next == loadingContacts.begin() ? next : next - 1; c != loadingContacts.end() && c <= next; ++c) {
      if (const double e = std::abs(time_s[*c] - expected); e <= nearest) {
        nearest = e;
        index = *c;
      }
    }
    if (out.contacts.empty() || index > out.contacts.back()) {
      out.contacts.push_back(index);
      out.towards.push_back(transfers[i].towards);
    }
  }
  return out;
}

// The steps: a step is a loading contact, a weight transfer's contact, or both when they lie within
// kSameStepS of each other. Its contact is the loading one while the trunk goes straight and the
// transfer's while it turns (the smoothed yaw rate at the loading contact over kTrunkTurnPeakDegps, a
// turn's peak): walking straight, the loading peak times each heel strike within a sample or two and is
// there even for a person who hardly sways (mobgap's HA002, whose sway at 0.1-0.3 m/s^2 misses every other
// step of its straight walks); turning and shuffling, it is out of step with the feet (half a step from
// the contacts, or two bumps in one step), while the weight still goes from foot to foot. A step with a
// loading contact alone counts straight, and turning only where the sway shows no steps at all; one with a
// transfer alone counts only turning. The side is the transfer's, when the step has one.
SidedContacts stepsByTurning(const SidedContacts& transfers, const std::vector<std::size_t>& loadingContacts,
                             const std::vector<double>& turningRate, const std::vector<double>& time_s,
                             double maxStepS) {
  const double peak = kTrunkTurnPeakDegps * std::numbers::pi / 180;
  auto turning = [&](std::size_t k) { return std::abs(turningRate[k]) > peak; };
  // Whether the sway shows steps around a loading contact: a transfer within the longest step either side.
  // Where it shows none (a sensor or a walker with no sway to read), the loading contacts are all there is.
  auto swaying = [&](std::size_t c) {
    const auto next = std::lower_bound(transfers.contacts.begin(), transfers.contacts.end(), c);
    const bool after = next != transfers.contacts.end() && time_s[*next] - time_s[c] <= maxStepS;
    const bool before = next != transfers.contacts.begin() && time_s[c] - time_s[*(next - 1)] <= maxStepS;
    return after || before;
  };
  SidedContacts steps;
  auto take = [&](std::size_t contact, int towards) {
    steps.contacts.push_back(contact);
    steps.towards.push_back(towards);
  };
  std::size_t t = 0;  // the first transfer not yet taken or passed
  for (std::size_t v = 0; v < loadingContacts.size(); ++v) {
    const std::size_t c = loadingContacts[v];
    // The transfers before this loading contact's step are steps of their own.
    for (; t < transfers.contacts.size() && time_s[transfers.contacts[t]] < time_s[c] - kSameStepS; ++t) {
      if (turning(transfers.contacts[t])) take(transfers.contacts[t], transfers.towards[t]);
    }
    // This step's transfer: the one within kSameStepS, nearer to it than to the next loading contact.
    const bool paired = t < transfers.contacts.size() && [&] {
      const double at = time_s[transfers.contacts[t]];
      return at <= time_s[c] + kSameStepS &&
             (v + 1 == loadingContacts.size() || at - time_s[c] <= time_s[loadingContacts[v + 1]] - at);
    }();
    if (!turning(c) || (!paired && !swaying(c))) {
      take(c, paired ? transfers.towards[t] : 0);
    } else if (paired) {
      take(transfers.contacts[t], transfers.towards[t]);
    }
    if (paired) ++t;
  }
  for (; t < transfers.contacts.size(); ++t) {
    if (turning(transfers.contacts[t])) take(transfers.contacts[t], transfers.towards[t]);
  }
  return steps;
}

// Left/right of the contacts: the side each weight transfer goes to. Along the lateral axis up x forward
// (the left), the sway turns from leftwards to rightwards at a left heel strike (the weight is on the left
// foot and the trunk accelerates away from it), and the other way at a right one.
std::vector<Side> contactSides(const std::vector<int>& towards) {
  std::vector<Side> sides;
  for (int t : towards) sides.push_back(t == 0 ? Side::Unknown : t < 0 ? Side::Left : Side::Right);
  return sides;
}

// How much of a bout's turning must agree with the alternation for the pelvis's yaw to name its sides.
constexpr double kYawSideAgreement = 0.3;

// The sides of a bout the sway names none of (no weight transfer read in it): the pelvis turns clockwise
// (seen from above) in the step after a right heel strike (McCamley et al. 2012), and the sides alternate,
// so the bout's phase is the one that agrees best with every step's mean yaw rate; a bout whose steps
// disagree among themselves stays unknown. A weaker cue than the sway (on mobgap it named a fifth of the
// contacts), for where the sway is silent.
void sidesFromYaw(const std::vector<std::size_t>& contacts, std::size_t from, std::size_t to,
                  const std::vector<double>& yawRate, std::vector<Side>& sides) {
  if (std::any_of(sides.begin() + static_cast<std::ptrdiff_t>(from), sides.begin() + static_cast<std::ptrdiff_t>(to),
                  [](Side s) { return s != Side::Unknown; })) {
    return;
  }
  double score = 0, total = 0;
  for (std::size_t k = from; k + 1 < to; ++k) {
    double sum = 0;
    for (std::size_t i = contacts[k]; i < contacts[k + 1]; ++i) sum += yawRate[i];
    const double mean = sum / static_cast<double>(contacts[k + 1] - contacts[k]);
    score += ((k - from) % 2 == 0 ? 1.0 : -1.0) * mean;
    total += std::abs(mean);
  }
  if (total <= 0 || std::abs(score) <= kYawSideAgreement * total) return;
  for (std::size_t k = from; k < to; ++k) {
    const bool even = (k - from) % 2 == 0;
    sides[k] = (even == (score < 0)) ? Side::Right : Side::Left;  // clockwise after the even ones: they are right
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

// The steps of the walk and their transfers' directions: the loading contacts (the vertical's peaks that rise
// from their trough, each at its steepest rise) and the weight transfers of the sway along the walking
// direction, taken by turning (stepsByTurning).
SidedContacts findSteps(const Recording& si, const Detection& d, const TimingReport& timing, const WaistSettings& s) {
  const double fs = si.sampleRateHz();
  auto peaks = dominantPeaks(d.smoothAcc, static_cast<std::size_t>(s.minStepS * fs), s.minPeakMps2);
  peaks = risingFromTheirTrough(d.smoothAcc, peaks, s.minPeakMps2, static_cast<std::size_t>(s.maxStepS * fs));
  for (std::size_t& p : peaks) p = steepestRise(d.smoothAcc, p, static_cast<std::size_t>(0.15 * fs));
  const Eigen::Vector3d forward =
      walkingDirection(si.acc, d.vertical, whileLoading(peaks, si.time_s, timing, s.maxStepS),
                       static_cast<std::size_t>(kForwardLagS * fs));
  const auto transfers = forward.isZero()
                             ? std::vector<WeightTransfer>{}
                             : weightTransfers(lateralSway(si.acc, d.vertical, forward, fs), s.minSwayMps2);
  const std::vector<double> turning = boxGaussianSmooth(d.vertical.yawRate, kTrunkTurnSmoothingS * fs);
  return stepsByTurning(contactsAtTransfers(transfers, peaks, si.time_s, s.maxStepS), peaks, turning, si.time_s,
                        s.maxStepS);
}

// The sides of the bouts' contacts: their transfers', else the pelvis's yaw's for a bout with none.
std::vector<Side> boutSides(const SidedContacts& steps, const std::vector<std::size_t>& contacts,
                            const std::vector<WalkingBout>& bouts, const std::vector<double>& yawRate) {
  std::vector<int> towards;
  for (std::size_t c : contacts) {
    const auto at = std::lower_bound(steps.contacts.begin(), steps.contacts.end(), c) - steps.contacts.begin();
    towards.push_back(steps.towards[static_cast<std::size_t>(at)]);
  }
  std::vector<Side> sides = contactSides(towards);
  std::size_t from = 0;
  for (const WalkingBout& b : bouts) {
    sidesFromYaw(contacts, from, from + b.steps, yawRate, sides);
    from += b.steps;
  }
  return sides;
}

Result<Detection> detect(const Recording& si, const WaistSettings& s) {
  Detection d;
  SegmentAnalysis& a = d.analysis;
  a.placement = "waist";
  a.samples = si.size();
  a.sampleRateHz = si.sampleRateHz();
  a.duration_s = si.durationS();
  a.timing = analyzeTiming(si.time_s);
  a.eventMethod =
      "vertical acceleration loading peaks (Zijlstra and Hof 2003; McCamley et al. 2012), turning the lateral weight "
      "transfers (Hof et al. 2005)";
  a.signalName = "vertical acceleration (m/s^2)";
  if (auto ok = checkSampleTiming(si, a.timing); !ok) return tl::unexpected(ok.error());
  if (auto tooShort = tooShortForASegment(si.size(), a.duration_s)) return tl::unexpected(*tooShort);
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
  const SidedContacts steps = findSteps(si, d, a.timing, s);
  a.bouts = walkingBouts(steps.contacts, si.time_s, a.timing, s.maxStepS, kMinBoutSteps);
  d.contacts = contactsInBouts(steps.contacts, si.time_s, a.bouts);
  if (a.bouts.empty()) {
    return fail("no walking found: no " + std::to_string(kMinBoutSteps) +
                " steps in a row (a lower-back sensor shows a loading peak at each heel strike)");
  }
  for (std::size_t c : d.contacts) a.initialContacts_s.push_back(si.time_s[c]);
  a.initialContactSides = boutSides(steps, d.contacts, a.bouts, d.vertical.yawRate);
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

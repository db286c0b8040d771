// Shank and thigh placements on the simulated leg of the simulated foot's walk: the events against the
// foot's true heel strikes and toe-offs, the stride times exactly, and the pendulum models' lengths
// against the true strides, with the general constant and with a personal one from another walk.
#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>

#include <gtest/gtest.h>

#include "estimation/leg_segment_analysis.h"
#include "estimation/leg_simulator.h"
#include "estimation/placement_analysis.h"
#include "estimation/simulation_scenarios.h"
#include "estimation/stride_models.h"
#include "estimation/units.h"
#include "estimation/waist_analysis.h"
#include "io/recording_csv.h"
#include "simulated_unit.h"
#include "test_data.h"

namespace passo {
namespace {

struct LegWalk {
  WalkTruth truth;
  Recording shank, thigh;
  double legLength_m = 0;
};

Recording recordingOf(const std::vector<MotionSample>& motion) {
  Recording r;
  for (const MotionSample& m : motion) {
    r.time_s.push_back(m.time_s);
    r.acc.push_back(m.specificForce_mps2);
    r.gyr.push_back(m.angularRate_radps);
  }
  return r;
}

LegWalk legWalk(const WalkSpec& spec) {
  LegWalk w;
  w.truth = simulateWalk(spec, 200, kStandardGravity);
  LegSpec leg;
  // The shank sensor strapped on the front of the shank, turned and tilted: the method finds the axis.
  leg.shankSensorMounting = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 0.5).normalized()));
  const LegMotion motion = simulateLeg(spec, w.truth, leg, 200, kStandardGravity);
  w.shank = recordingOf(motion.shank);
  w.thigh = recordingOf(motion.thigh);
  w.legLength_m = motion.hipHeight_m;  // the leg's pendulum: hip above the floor when standing
  return w;
}

LegWalk legWalk(double cadence, int strides) {
  return legWalk(straightWalkSpec(cadence, strides));
}

struct EventErrors {
  std::size_t matched = 0;
  double icMax_s = 0, foMax_s = 0, durationMax_s = 0, lengthRms_m = 0, lengthBias_m = 0;
};

// Each summary stride against the true stride whose heel strike is nearest its end, within `tolerance`.
EventErrors compare(const SegmentAnalysis& a, const WalkTruth& truth, double tolerance = 0.3) {
  EventErrors e;
  double sq = 0, sum = 0;
  for (const SegmentStride& s : a.strides) {
    if (s.flags.any()) continue;  // the summary's rule: gait termination is left out
    // The true stride ending at the heel strike nearest this stride's initial contact.
    const StrideTruth* best = nullptr;
    for (const StrideTruth& t : truth.strides) {
      if (!best || std::abs(t.heelStrike_s - s.end_s) < std::abs(best->heelStrike_s - s.end_s)) best = &t;
    }
    if (!best || std::abs(best->heelStrike_s - s.end_s) > tolerance || best->duration_s == 0) continue;
    ++e.matched;
    e.icMax_s = std::max(e.icMax_s, std::abs(best->heelStrike_s - s.end_s));
    e.durationMax_s = std::max(e.durationMax_s, std::abs(best->duration_s - s.duration_s));
    if (s.toeOff_s) e.foMax_s = std::max(e.foMax_s, std::abs(best->previousToeOff_s - *s.toeOff_s));
    if (s.length_m) {
      sq += (*s.length_m - best->length_m) * (*s.length_m - best->length_m);
      sum += *s.length_m - best->length_m;
    }
  }
  if (e.matched) {
    e.lengthRms_m = std::sqrt(sq / static_cast<double>(e.matched));
    e.lengthBias_m = sum / static_cast<double>(e.matched);
  }
  return e;
}

// Samples lost inside a stride (over kMaxStrideHoleS between two samples): its excursion, integrated
// across the hole, misses the rotation in it (50 ms in a swing: the shank's stride 1-2 cm off, 80 ms 3.5
// cm), so the stride is low quality, left out of the summary with a warning; the others are as before.
TEST(LegSegments, AStrideThatLostSamplesIsLeftOut) {
  const LegWalk w = legWalk(100, 20);
  LegSegmentSettings settings;
  settings.legLength_m = w.legLength_m;
  auto whole = analyzeShank(w.shank, Side::Right, settings);
  ASSERT_TRUE(whole) << whole.error().describe();
  const StrideTruth& truth = w.truth.strides[10];
  const double at = truth.previousToeOff_s + 0.3 * (truth.heelStrike_s - truth.previousToeOff_s);
  auto a = analyzeShank(test::withSamplesLost(w.shank, at, 10), Side::Right, settings);  // 50 ms at 200 Hz
  ASSERT_TRUE(a) << a.error().describe();
  ASSERT_EQ(a->strides.size(), whole->strides.size());
  std::size_t flagged = 0;
  for (std::size_t i = 0; i < a->strides.size(); ++i) {
    const bool holedStride = a->strides[i].start_s <= at && at < a->strides[i].end_s;
    if (holedStride) ++flagged;
    EXPECT_EQ(a->strides[i].flags.lowQuality, holedStride || whole->strides[i].flags.lowQuality) << i;
    if (!holedStride) {
      EXPECT_NEAR(*a->strides[i].length_m, *whole->strides[i].length_m, 0.002) << i;
    }
  }
  EXPECT_EQ(flagged, 1u);
  EXPECT_EQ(a->summary.strides, whole->summary.strides - 1);
  EXPECT_TRUE(std::any_of(a->warnings.begin(), a->warnings.end(), [](const std::string& m) {
    return m.find("1 stride(s) lost samples for over 0.03 s") != std::string::npos;
  }));
}

// A recording too short for a segment (a vendor export's sample file: three samples at 128 Hz) is refused with
// its duration to the hundredth, by the shank, the thigh and the lower back alike.
TEST(LegSegments, ARecordingTooShortIsRefusedWithItsDuration) {
  const LegWalk w = legWalk(100, 20);
  Recording three = w.shank;
  three.time_s = {0, 1.0 / 128, 2.0 / 128};
  three.acc.resize(3);
  three.gyr.resize(3);
  three.mag.clear();
  const std::string expected = "too short to analyse: 0.02 s (at least 3 s of walking)";
  for (const auto& a : {analyzeShank(three, Side::Left), analyzeThigh(three, Side::Left), analyzeWaist(three)}) {
    ASSERT_FALSE(a);
    EXPECT_EQ(a.error().message, expected);
  }
}

TEST(LegSegments, ShankFindsEveryStrideAndItsEvents) {
  const LegWalk w = legWalk(100, 20);
  LegSegmentSettings settings;
  settings.legLength_m = w.legLength_m;
  auto a = analyzeShank(w.shank, Side::Right, settings);
  ASSERT_TRUE(a) << a.error().describe();
  const EventErrors e = compare(*a, w.truth);
  std::printf(
      "shank: %zu strides, %zu matched, IC max %.3f s, FC max %.3f s, stride time max %.4f s, length RMS %.3f m "
      "bias %+.3f m (leg %.2f m)\n",
      a->strides.size(), e.matched, e.icMax_s, e.foMax_s, e.durationMax_s, e.lengthRms_m, e.lengthBias_m,
      w.legLength_m);
  EXPECT_GE(e.matched, 18u);
  EXPECT_LT(e.icMax_s, 0.01);
  EXPECT_LT(e.foMax_s, 0.10);
  EXPECT_LT(e.durationMax_s, 0.01);
  EXPECT_LT(e.lengthRms_m, 0.2);  // the general K = 1 overestimates this leg's strides by 13 %
  EXPECT_NEAR(*a->summary.cadenceStepsPerMin, 100, 1.5);
  EXPECT_EQ(a->placement, "shank_right");
  // The general constant's lengths are said to be unvalidated: the clinician is told to fit a personal K.
  EXPECT_TRUE(std::any_of(a->warnings.begin(), a->warnings.end(), [](const std::string& warning) {
    return warning.starts_with("stride length from the general constant");
  }));
}

// A recording started and stopped mid-walk (a clinician pressing Start and Stop while the patient walks):
// the cut swings at either end must not move the cadence, which agrees with the stride time beside it.
TEST(LegSegments, CadenceOfAWalkCutMidStride) {
  const LegWalk w = legWalk(100, 20);
  double worst = 0;
  for (double cut_s : {0.0, 0.2, 0.4, 0.6, 0.8, 1.0}) {
    Recording part;
    for (std::size_t k = 0; k < w.shank.size(); ++k) {
      const double t = w.shank.time_s[k];
      if (t < 3 + cut_s || t > 20 + 0.7 * cut_s) continue;
      part.time_s.push_back(t);
      part.acc.push_back(w.shank.acc[k]);
      part.gyr.push_back(w.shank.gyr[k]);
    }
    auto a = analyzeShank(part, Side::Right, {});
    ASSERT_TRUE(a) << a.error().describe();
    ASSERT_TRUE(a->summary.cadenceStepsPerMin && a->summary.strideTime_s.n > 0);
    const double cadence = *a->summary.cadenceStepsPerMin;
    EXPECT_NEAR(cadence, 120 / a->summary.strideTime_s.mean, 1e-9) << "cut " << cut_s << " s";
    worst = std::max(worst, std::abs(cadence - 100));
  }
  std::printf("[ figures ] shank cadence of walks cut mid-stride: worst %.2f steps/min from 100\n", worst);
  EXPECT_LT(worst, 0.2);
}

TEST(LegSegments, ThighFindsEveryStride) {
  const LegWalk w = legWalk(110, 20);
  LegSegmentSettings settings;
  settings.legLength_m = w.legLength_m;
  auto a = analyzeThigh(w.thigh, Side::Left, settings);
  ASSERT_TRUE(a) << a.error().describe();
  const EventErrors e = compare(*a, w.truth);
  std::printf(
      "thigh: %zu strides, %zu matched, IC max %.3f s, stride time max %.4f s, length RMS %.3f m bias %+.3f m\n",
      a->strides.size(), e.matched, e.icMax_s, e.durationMax_s, e.lengthRms_m, e.lengthBias_m);
  EXPECT_GE(e.matched, 18u);
  EXPECT_LT(e.durationMax_s, 0.02);
  EXPECT_LT(e.lengthRms_m, 0.25);
}

// A frail walker's legs (walk-frail, 0.2 m/s): the thigh's swings peak at 0.7-1.0 rad/s, on both sides of
// Salarian's 50 deg/s (a shank's); at that fixed threshold 6 of its 20 strides were found. The threshold
// falls to half the walk's faster swings (never under 20 deg/s), and every stride is found on both
// segments, with its time (the shank's within 0.02 s, the thigh's 0.09), and the cadence. Not their initial
// contacts: at this pace the shank's first minimum after the swing
// comes 0.2 s after the heel strike and the thigh's 0.32-0.42 s before it (at the seed's cadences within
// 0.01 s), so the strides are matched within 0.5 s here and the contacts' offsets are printed, not passed.
// (The lengths of the general constant over-read such short strides: a personal K from the patient's own
// 10 m walk is the remedy, PersonalConstantFromAKnownDistance.)
TEST(LegSegments, AFrailWalkersLegFindsEveryStride) {
  const LegWalk w = legWalk(frailWalkSpec(20));
  LegSegmentSettings settings;
  settings.legLength_m = w.legLength_m;
  LegSegmentSettings fixed = settings;
  fixed.minSlowSwingPeakRadps = fixed.minSwingPeakRadps;
  for (const bool thigh : {false, true}) {
    auto a = thigh ? analyzeThigh(w.thigh, Side::Right, settings) : analyzeShank(w.shank, Side::Right, settings);
    ASSERT_TRUE(a) << a.error().describe();
    const EventErrors e = compare(*a, w.truth, 0.5);
    auto before = thigh ? analyzeThigh(w.thigh, Side::Right, fixed) : analyzeShank(w.shank, Side::Right, fixed);
    const std::size_t strides = before ? before->strides.size() : 0;
    std::printf(
        "[ figures ] walk-frail %s: %zu strides, %zu matched, stride time max %.4f s, initial contact up to %.3f s "
        "off (%zu strides at 50 deg/s)\n",
        thigh ? "thigh" : "shank", a->strides.size(), e.matched, e.durationMax_s, e.icMax_s, strides);
    EXPECT_GE(e.matched, 18u) << thigh;
    // The thigh's contact, early, moves with each stride's own timing: its stride times err up to 0.09 s.
    EXPECT_LT(e.durationMax_s, thigh ? 0.1 : 0.03) << thigh;
    EXPECT_NEAR(*a->summary.cadenceStepsPerMin, 60.0, 1.5) << thigh;  // 2 s strides
    if (thigh) {
      EXPECT_LE(strides, 10u);
    }
  }
}

// A thigh standing for a minute, turning a little now and then (0.45-0.8 rad/s, 0.8-2.9 s apart, as they
// come): these are no swings, though they are as fast as a frail walker's. Without the rhythm they were
// taken for a slow walker's strides.
TEST(LegSegments, AStandingLegsSmallTurnsAreNoWalk) {
  Recording rec;
  std::vector<std::pair<double, double>> turns;  // time, peak rate
  for (double t = 2, j = 0; t < 58; t += 0.8 + 2.1 * std::fmod(j * 0.618034, 1.0), ++j) {
    turns.emplace_back(t, 0.45 + 0.35 * std::fmod(j * 0.414214, 1.0));
  }
  for (int k = 0; k < 6000; ++k) {
    const double t = k / 100.0;
    double w = 0;
    for (const auto& [at, peak] : turns) w += peak * std::exp(-0.5 * std::pow((t - at) / 0.12, 2));
    rec.time_s.push_back(t);
    rec.acc.emplace_back(0, 0, kStandardGravity);
    rec.gyr.emplace_back(0.02 * w, w, 0.01 * w);
  }
  auto a = analyzeThigh(rec, Side::Left);
  EXPECT_FALSE(a) << a->strides.size() << " strides";
  if (!a) {
    EXPECT_NE(a.error().message.find("no walking"), std::string::npos) << a.error().message;
  }
}

// A personal K from a walk of known distance at one cadence, applied at another.
TEST(LegSegments, PersonalConstantFromAKnownDistance) {
  // Calibrated at 100 steps/min, used at 120.
  for (const auto& [placement, cadence, bound] :
       {std::tuple{"shank_right", 120.0, 0.06}, std::tuple{"thigh_right", 120.0, 0.07}}) {
    const LegWalk calibration = legWalk(100, 16);
    LegSegmentSettings settings;
    settings.legLength_m = calibration.legLength_m;
    const Recording& rec = std::string(placement).rfind("shank", 0) == 0 ? calibration.shank : calibration.thigh;
    auto unit = legUnitStrides(rec, placement, settings);
    ASSERT_TRUE(unit) << unit.error().describe();
    double known = 0;  // the distance those strides covered (what the clinician measures)
    auto a = std::string(placement).rfind("shank", 0) == 0 ? analyzeShank(rec, Side::Right, settings)
                                                           : analyzeThigh(rec, Side::Right, settings);
    ASSERT_TRUE(a);
    for (const SegmentStride& s : a->strides) {
      for (const StrideTruth& t : calibration.truth.strides) {
        if (std::abs(t.heelStrike_s - s.end_s) < 0.3) known += t.length_m;
      }
    }
    auto k = fitModelConstant(*unit, known);
    ASSERT_TRUE(k);
    const LegWalk walk = legWalk(cadence, 20);
    settings.legLength_m = walk.legLength_m;
    settings.k = *k;
    auto b = std::string(placement).rfind("shank", 0) == 0 ? analyzeShank(walk.shank, Side::Right, settings)
                                                           : analyzeThigh(walk.thigh, Side::Right, settings);
    ASSERT_TRUE(b);
    const EventErrors e = compare(*b, walk.truth);
    std::printf("%s: K = %.3f; at cadence %.0f: length RMS %.3f m, bias %+.3f m\n", placement, *k, cadence,
                e.lengthRms_m, e.lengthBias_m);
    EXPECT_LT(e.lengthRms_m, bound) << placement;
    EXPECT_TRUE(std::none_of(b->warnings.begin(), b->warnings.end(), [](const std::string& w) {
      return w.starts_with("stride length from the general constant");
    })) << placement;  // a personal K: nothing to warn of
  }
}

// Two sensors on the leg: the double-segment model from the thigh's and the shank's swing excursions,
// the general K = 1 and a personal K from a walk at another pace.
TEST(LegSegments, ThighAndShankDoubleSegment) {
  LegSegmentSettings settings;
  settings.thighLength_m = 0.45;         // the simulated leg's
  settings.shankLength_m = 0.45 + 0.08;  // knee to floor: the shank and the ankle's height
  const LegWalk calibration = legWalk(100, 16);
  auto c = analyzeShankWithThigh(calibration.shank, calibration.thigh, Side::Right, settings);
  ASSERT_TRUE(c) << c.error().describe();
  const EventErrors general = compare(*c, calibration.truth);
  double sum = 0, truth = 0;
  for (const SegmentStride& s : c->strides) {
    if (!s.length_m || s.flags.any()) continue;
    sum += *s.length_m;
    for (const StrideTruth& t : calibration.truth.strides) {
      if (std::abs(t.heelStrike_s - s.end_s) < 0.3) truth += t.length_m;
    }
  }
  const double k = truth / sum;
  settings.k = k;
  for (double cadence : {90.0, 110.0, 120.0}) {
    const LegWalk walk = legWalk(cadence, 20);
    auto a = analyzeShankWithThigh(walk.shank, walk.thigh, Side::Right, settings);
    ASSERT_TRUE(a) << a.error().describe();
    const EventErrors e = compare(*a, walk.truth);
    std::printf(
        "thigh + shank: K = 1 at 100: RMS %.3f m bias %+.3f m; personal K = %.3f at %.0f: RMS %.3f m, bias "
        "%+.3f m\n",
        general.lengthRms_m, general.lengthBias_m, k, cadence, e.lengthRms_m, e.lengthBias_m);
    EXPECT_GE(e.matched, 18u);
    EXPECT_LT(e.lengthRms_m, 0.03) << cadence;
  }
  EXPECT_LT(general.lengthRms_m, 0.3);
}

// interfaces.md: times are seconds from the first sample. A recording whose clock starts at 1000 s (a
// device's uptime, a cut from a longer file) gives the same contacts, strides and signal times.
TEST(LegSegments, TimesCountFromTheFirstSample) {
  const LegWalk walk = legWalk(100, 12);
  LegSegmentSettings settings;
  settings.legLength_m = walk.legLength_m;
  settings.thighLength_m = 0.45;
  settings.shankLength_m = 0.53;
  auto late = [](Recording r) {
    for (double& t : r.time_s) t += 1000;
    return r;
  };
  using Analysis = std::function<Result<SegmentAnalysis>(const Recording&, const Recording&)>;
  const std::vector<std::pair<const char*, Analysis>> analyses{
      {"shank", [&](const Recording& s, const Recording&) { return analyzeShank(s, Side::Right, settings); }},
      {"thigh", [&](const Recording&, const Recording& t) { return analyzeThigh(t, Side::Right, settings); }},
      {"shank + thigh",
       [&](const Recording& s, const Recording& t) { return analyzeShankWithThigh(s, t, Side::Right, settings); }},
  };
  for (const auto& [name, analyze] : analyses) {
    auto a = analyze(walk.shank, walk.thigh);
    auto b = analyze(late(walk.shank), late(walk.thigh));
    ASSERT_TRUE(a && b) << name;
    ASSERT_EQ(a->initialContacts_s.size(), b->initialContacts_s.size()) << name;
    for (std::size_t i = 0; i < a->initialContacts_s.size(); ++i)
      EXPECT_NEAR(b->initialContacts_s[i], a->initialContacts_s[i], 1e-9) << name;
    ASSERT_EQ(a->strides.size(), b->strides.size()) << name;
    for (std::size_t i = 0; i < a->strides.size(); ++i) {
      EXPECT_NEAR(b->strides[i].end_s, a->strides[i].end_s, 1e-9) << name;
      EXPECT_EQ(b->strides[i].length_m.has_value(), a->strides[i].length_m.has_value()) << name;
      if (a->strides[i].length_m) {
        EXPECT_NEAR(*b->strides[i].length_m, *a->strides[i].length_m, 1e-9) << name;
      }
    }
    EXPECT_NEAR(b->bouts.front().start_s, a->bouts.front().start_s, 1e-9) << name;
    EXPECT_NEAR(b->signalTime_s.front(), 0.0, 1e-9) << name;
  }
}

// A few samples lost mid-walk (a dropped radio packet) do not cost a stride: the stride across the hole
// keeps its time and, integrated over the samples' own intervals, its length.
TEST(LegSegments, AShortHoleIsBridged) {
  const LegWalk walk = legWalk(100, 12);
  LegSegmentSettings settings;
  settings.legLength_m = walk.legLength_m;
  auto intact = analyzeShank(walk.shank, Side::Right, settings);
  ASSERT_TRUE(intact);
  Recording r = walk.shank;
  const auto at = static_cast<std::ptrdiff_t>(r.size() / 2);
  for (auto* v : {&r.acc, &r.gyr}) v->erase(v->begin() + at, v->begin() + at + 12);  // 60 ms at 200 Hz
  r.time_s.erase(r.time_s.begin() + at, r.time_s.begin() + at + 12);
  auto hole = analyzeShank(r, Side::Right, settings);
  ASSERT_TRUE(hole) << hole.error().describe();
  ASSERT_EQ(hole->strides.size(), intact->strides.size());
  ASSERT_EQ(hole->bouts.size(), 1u);
  for (std::size_t i = 0; i < intact->strides.size(); ++i) {
    EXPECT_NEAR(hole->strides[i].duration_s, intact->strides[i].duration_s, 0.011) << i;
    if (intact->strides[i].length_m && hole->strides[i].length_m) {
      EXPECT_NEAR(*hole->strides[i].length_m, *intact->strides[i].length_m, 0.03 * *intact->strides[i].length_m) << i;
    }
  }
}

// The seed's walking-speed calibration: walks at three paces give the person's stride length against speed
// (L = a V + b); a walk at a fourth pace then gets its lengths from its stride times alone, on a shank with
// no leg length known.
TEST(LegSegments, SpeedRegressionFromWalksAtThreePaces) {
  std::vector<double> speeds, lengths;
  for (double cadence : {90.0, 110.0, 120.0}) {
    const LegWalk walk = legWalk(cadence, 16);
    auto ic = analyzeShank(walk.shank, Side::Right, {});
    ASSERT_TRUE(ic);
    double distance = 0;  // what the clinician measures: first to last heel strike of the walk
    for (const StrideTruth& t : walk.truth.strides) {
      if (t.heelStrike_s > ic->initialContacts_s.front() + 0.3 && t.heelStrike_s < ic->initialContacts_s.back() + 0.3)
        distance += t.length_m;
    }
    auto point = calibrationWalkPoint(walk.shank, "shank_right", {}, distance);
    ASSERT_TRUE(point) << point.error().describe();
    speeds.push_back(point->speed_mps);
    lengths.push_back(point->strideLength_m);
  }
  auto regression = fitSpeedRegression(speeds, lengths);
  ASSERT_TRUE(regression);
  SegmentModelInputs inputs;  // no body measures: the regression needs none
  inputs.speedRegression = *regression;
  EXPECT_EQ(lengthModelName("shank_right", inputs), "speed-regression");
  const LegWalk walk = legWalk(100, 20);
  auto a = analyzeSegmentPlacement(walk.shank, "shank_right", inputs);
  ASSERT_TRUE(a) << a.error().describe();
  const EventErrors e = compare(*a, walk.truth);
  std::printf("speed regression L = %.3f V + %.3f (r2 %.3f) from 90/110/120; at 100: RMS %.3f m, bias %+.3f m\n",
              regression->slope, regression->intercept, regression->r2, e.lengthRms_m, e.lengthBias_m);
  EXPECT_GE(e.matched, 18u);
  EXPECT_LT(e.lengthRms_m, 0.06);
  EXPECT_NE(a->lengthModel.find("speed regression"), std::string::npos);
  EXPECT_TRUE(std::none_of(a->warnings.begin(), a->warnings.end(), [](const std::string& w) {
    return w.starts_with("no stride length") || w.starts_with("stride length from the general constant");
  }));
}

// A lower-back sensor (mobgap's example data) chosen as a shank or a thigh by mistake: refused, never
// strides made of its pelvis's turns. Its straight walk and its daily activities (turns) alike.
// A foot sensor analysed as a shank or a thigh: its swings give strides, but it stands still through every
// foot-flat, which a shank or thigh does not; the analysis says so (a warning: a very slow walker's shank
// may rest as long). The simulated shank and thigh get no such warning.
TEST(LegSegments, AFootSensorIsNamed) {
  const auto xio = test::sharedData() / "xio-gait-tracking" / "short_walk.csv";
  PASSO_REQUIRE_FILE(xio);
  auto rec = parseRecordingCsv(test::xioAsPassoRecording(xio), "short_walk.csv");
  ASSERT_TRUE(rec);
  auto si = toSi(*rec);
  ASSERT_TRUE(si);
  auto footLike = [](const SegmentAnalysis& a) {
    return std::any_of(a.warnings.begin(), a.warnings.end(), [](const std::string& w) {
      return w.find("as a foot does through its foot-flat") != std::string::npos;
    });
  };
  auto shank = analyzeShank(*si, Side::Right);
  ASSERT_TRUE(shank) << shank.error().describe();
  EXPECT_TRUE(footLike(*shank));
  auto thigh = analyzeThigh(*si, Side::Left);
  ASSERT_TRUE(thigh) << thigh.error().describe();
  EXPECT_TRUE(footLike(*thigh));
  EXPECT_TRUE(std::any_of(thigh->warnings.begin(), thigh->warnings.end(),
                          [](const std::string& w) { return w.find("analyse it as foot_left") != std::string::npos; }));
  for (const char* name : {"shank-walk-100", "thigh-walk-100", "shank-walk-90", "thigh-walk-120"}) {
    auto session = simulateScenario(name, 3);
    ASSERT_TRUE(session) << name;
    auto leg = toSi(session->recording);
    ASSERT_TRUE(leg);
    const bool isShank = std::string(name).starts_with("shank");
    auto a = isShank ? analyzeShank(*leg, Side::Right) : analyzeThigh(*leg, Side::Right);
    ASSERT_TRUE(a) << name << ": " << a.error().describe();
    EXPECT_FALSE(footLike(*a)) << name;
  }
}

TEST(LegSegments, RefusesATrunkSensor) {
  const auto dir = test::sharedData() / "mobgap-lowerback" / "data_csv";
  PASSO_REQUIRE_FILE(dir / "HA" / "002" / "TimeMeasure1_Test5_Trial1.csv");
  LegSegmentSettings settings;
  settings.legLength_m = 0.9;
  settings.thighLength_m = 0.45;
  settings.shankLength_m = 0.45;
  const LegWalk walk = legWalk(100, 12);
  for (const char* trial : {"HA/001/TimeMeasure1_Test5_Trial1.csv", "HA/002/TimeMeasure1_Test5_Trial1.csv",
                            "HA/001/TimeMeasure1_Test11_Trial1.csv", "MS/001/TimeMeasure1_Test11_Trial1.csv"}) {
    auto raw = parseRecordingCsv(test::mobgapAsPassoRecording(dir / trial), trial);
    ASSERT_TRUE(raw) << raw.error().describe();
    auto trunk = toSi(*raw);
    ASSERT_TRUE(trunk);
    for (auto analysis : {analyzeShank, analyzeThigh}) {
      auto a = analysis(*trunk, Side::Left, settings);
      ASSERT_FALSE(a) << trial << ": " << a->strides.size() << " strides";
      EXPECT_NE(a.error().message.find("does not move like a"), std::string::npos) << a.error().message;
      EXPECT_NE(a.error().message.find("is the sensor on the"), std::string::npos) << a.error().message;
    }
    auto paired = analyzeShankWithThigh(walk.shank, *trunk, Side::Left, settings);
    ASSERT_FALSE(paired) << trial;
    EXPECT_NE(paired.error().message.find("the thigh recording does not move like a thigh"), std::string::npos)
        << paired.error().message;
  }
  // The simulated leg itself still passes (its rotation is about a horizontal axis).
  EXPECT_TRUE(analyzeShank(walk.shank, Side::Left, settings));
  EXPECT_TRUE(analyzeThigh(walk.thigh, Side::Left, settings));
}

TEST(LegSegments, RefusesAStillLeg) {
  Recording rec;
  for (int k = 0; k < 1000; ++k) {
    rec.time_s.push_back(k / 100.0);
    rec.acc.emplace_back(0, 0, kStandardGravity);
    rec.gyr.emplace_back(0.01 * std::sin(k * 0.3), 0, 0);
  }
  auto a = analyzeShank(rec, Side::Left);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find("no walking"), std::string::npos);
}

}  // namespace
}  // namespace passo

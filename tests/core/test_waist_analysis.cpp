// The lower-back placement against the Mobilise-D example data (../shared/data/mobgap-lowerback): initial
// contacts against the INDIP and stereophotogrammetric references, and cadence, stride length and speed
// per reference walking bout. And the methods on synthetic signals whose truth is known exactly.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "estimation/gait_symmetry.h"
#include "estimation/protocol_outcome.h"
#include "estimation/signal_filters.h"
#include "estimation/stride_models.h"
#include "estimation/units.h"
#include "estimation/waist_analysis.h"
#include "io/recording_csv.h"
#include "test_data.h"

namespace passo {
namespace {

namespace fs = std::filesystem;

fs::path mobgap() {
  return test::sharedData() / "mobgap-lowerback";
}

// A mobgap example trial as a Passo recording, in SI units.
Result<Recording> readMobgapTrial(const fs::path& csv) {
  auto rec = parseRecordingCsv(test::mobgapAsPassoRecording(csv), csv.string());
  if (!rec) return rec;
  return toSi(*rec);
}

struct Scores {
  std::size_t truePositives = 0, falsePositives = 0, falseNegatives = 0;
  // Unmatched detections where the reference itself has a hole (no contact for over 1.6 of its median step
  // times: out of the cameras' volume, a turn the insoles missed): counted in falsePositives, and here.
  std::size_t inReferenceHoles = 0;
  // The reference's own gaps in what it knows: a contact it marks without a time (NaN: the insoles saw a
  // step and could not time it), taken by one of our detections between that contact's timed neighbours
  // (counted in falsePositives, and here); and a contact it lists twice, under 0.1 s apart (one step:
  // two contacts cannot be that close), which one detection cannot match twice (in falseNegatives, and here).
  std::size_t untimedReferenceContacts = 0, repeatedReferenceContacts = 0;
  std::size_t untimedInReference = 0;  // the reference's untimed contacts, taken by a detection or not
  std::vector<double> timingErrors_s;
  std::vector<double> cadenceErrorPct, lengthErrorPct, speedErrorPct, strideTimeErrorPct;
  std::vector<double> contactCountErrorPct;  // per bout: our contacts against all the reference's, untimed too
  std::size_t sidesRight = 0, sidesCompared = 0;
  [[nodiscard]] double f1() const {
    return 2.0 * static_cast<double>(truePositives) /
           static_cast<double>(2 * truePositives + falsePositives + falseNegatives);
  }
  // F1 against the contacts the reference gives: its untimed ones matched, its repeated ones once.
  [[nodiscard]] double f1AsTheReferenceKnowsThem() const {
    return 2.0 * static_cast<double>(truePositives) /
           static_cast<double>(2 * truePositives + falsePositives - untimedReferenceContacts + falseNegatives -
                               repeatedReferenceContacts);
  }
  [[nodiscard]] double f1CoveredByReference() const {
    return 2.0 * static_cast<double>(truePositives) /
           static_cast<double>(2 * truePositives + falsePositives - inReferenceHoles + falseNegatives);
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// Scores one reference walking bout: contacts matched one to one within `tolerance` (the nearest first),
// and the bout's cadence, stride length and speed from our strides inside it.
void scoreBout(const SegmentAnalysis& a, const nlohmann::json& wb, Scores& s, double tolerance = 0.25) {
  const double from = wb["Start"].get<double>() - tolerance, to = wb["End"].get<double>() + tolerance;
  std::vector<double> ref;
  std::vector<std::string> refSides;
  for (std::size_t i = 0; i < wb["InitialContact_Event"].size(); ++i) {
    if (wb["InitialContact_Event"][i].is_number()) {
      ref.push_back(wb["InitialContact_Event"][i]);
      refSides.push_back(wb["InitialContact_LeftRight"][i]);
    }
  }
  std::vector<std::size_t> ours;
  for (std::size_t i = 0; i < a.initialContacts_s.size(); ++i) {
    if (a.initialContacts_s[i] >= from && a.initialContacts_s[i] <= to) ours.push_back(i);
  }
  std::vector<bool> used(ours.size(), false);
  std::size_t matched = 0;
  for (std::size_t r = 1; r < ref.size(); ++r) {
    if (ref[r] - ref[r - 1] < 0.1) ++s.repeatedReferenceContacts;
  }
  for (std::size_t r = 0; r < ref.size(); ++r) {
    std::size_t best = ours.size();
    for (std::size_t o = 0; o < ours.size(); ++o) {
      const double e = std::abs(a.initialContacts_s[ours[o]] - ref[r]);
      if (!used[o] && e <= tolerance &&
          (best == ours.size() || e < std::abs(a.initialContacts_s[ours[best]] - ref[r]))) {
        best = o;
      }
    }
    if (best == ours.size()) continue;
    used[best] = true;
    ++matched;
    s.timingErrors_s.push_back(a.initialContacts_s[ours[best]] - ref[r]);
    const Side side = a.initialContactSides[ours[best]];
    if (side != Side::Unknown) {
      ++s.sidesCompared;
      if ((side == Side::Left) == (refSides[r] == "Left")) ++s.sidesRight;
    }
  }
  // Each untimed reference contact takes one of our unmatched detections between its timed neighbours.
  const auto& events = wb["InitialContact_Event"];
  std::vector<bool> untimed(ours.size(), false);
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (events[i].is_number()) continue;
    ++s.untimedInReference;
    double before = from, after = to;
    for (std::size_t j = i; j-- > 0;) {
      if (events[j].is_number()) {
        before = events[j].get<double>();
        break;
      }
    }
    for (std::size_t j = i + 1; j < events.size(); ++j) {
      if (events[j].is_number()) {
        after = events[j].get<double>();
        break;
      }
    }
    for (std::size_t o = 0; o < ours.size(); ++o) {
      const double t = a.initialContacts_s[ours[o]];
      if (!used[o] && !untimed[o] && t > before && t < after) {
        untimed[o] = true;
        ++s.untimedReferenceContacts;
        break;
      }
    }
  }
  s.truePositives += matched;
  s.falseNegatives += ref.size() - matched;
  s.falsePositives += ours.size() - matched;
  std::vector<double> intervals;
  for (std::size_t r = 1; r < ref.size(); ++r) intervals.push_back(ref[r] - ref[r - 1]);
  const double step = median(intervals);
  for (std::size_t o = 0; o < ours.size(); ++o) {
    if (used[o] || ref.size() < 2) continue;
    const double t = a.initialContacts_s[ours[o]];
    const auto next = std::upper_bound(ref.begin(), ref.end(), t);
    if (next != ref.begin() && next != ref.end() && *next - *(next - 1) > 1.6 * step) ++s.inReferenceHoles;
  }

  std::vector<double> lengths, times;
  for (const SegmentStride& st : a.strides) {
    if (st.start_s >= from && st.end_s <= to) {
      times.push_back(st.duration_s);
      if (st.length_m) lengths.push_back(*st.length_m);
    }
  }
  const auto theirs = static_cast<double>(wb["InitialContact_Event"].size());
  s.contactCountErrorPct.push_back(100.0 * std::abs(static_cast<double>(ours.size()) - theirs) / theirs);
  if (ours.size() < 3 || times.empty()) return;
  // Cadence as the reference's bouts and our summary have it, from the strides: 120 / mean stride time
  // (steps counted over the bout's span read 8.8 % and 6.0 % on Test11: a pause inside a bout, where the
  // reference has a hole, counts as walking time there).
  const double cadence = 120.0 / mean(times);
  auto pct = [](double est, double truth) { return 100.0 * std::abs(est - truth) / truth; };
  s.cadenceErrorPct.push_back(pct(cadence, wb["Cadence"].get<double>()));
  if (!lengths.empty() && wb["AverageStrideLength"].is_number()) {
    s.lengthErrorPct.push_back(pct(mean(lengths), wb["AverageStrideLength"].get<double>()));
    if (wb["WalkingSpeed"].is_number()) {
      s.speedErrorPct.push_back(pct(mean(lengths) / mean(times), wb["WalkingSpeed"].get<double>()));
    }
  }
}

// Scores by reference system (INDIP insoles, stereophotogrammetry) and test (Test5: a straight walk;
// Test11: simulated daily activities, with turns, shuffles and stops inside the reference's bouts).
struct MobgapScores {
  Scores indip5, stereo5, indip11, stereo11;
};

struct Participant {
  std::string cohort, id;
  double sensorHeight_m = 0;
};

nlohmann::json readJson(const fs::path& path) {
  // The reference is Python's JSON: a missing value is a bare NaN, which strict JSON spells null.
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at = text.find("NaN"); at != std::string::npos; at = text.find("NaN", at))
    text.replace(at, 3, "null");
  return nlohmann::json::parse(text);
}

// "HA/001/TimeMeasure1/Test5/Trial1" -> data_csv/HA/001/TimeMeasure1_Test5_Trial1.csv
fs::path trialCsv(const std::string& trial) {
  std::string rest = trial.substr(7);
  std::replace(rest.begin(), rest.end(), '/', '_');
  return mobgap() / "data_csv" / trial.substr(0, 2) / trial.substr(3, 3) / (rest + ".csv");
}

Participant participantOf(const std::string& trial) {
  static const nlohmann::json meta = readJson(mobgap() / "data_csv" / "participant_metadata.json");
  Participant p{trial.substr(0, 2), trial.substr(3, 3)};
  p.sensorHeight_m = meta[p.cohort][p.id]["sensor_height_m"].get<double>();
  return p;
}

// `personalK`: participant -> K, for the trials analysed with a personal calibration.
MobgapScores scoreMobgap(const WaistSettings& base, const std::map<std::string, double>& personalK = {},
                         const std::set<std::string>& skipTrials = {}) {
  MobgapScores out;
  const nlohmann::json reference = readJson(mobgap() / "reference_parameters.json");
  for (const auto& [trial, ref] : reference.items()) {
    if (skipTrials.count(trial)) continue;
    auto rec = readMobgapTrial(trialCsv(trial));
    EXPECT_TRUE(rec) << trial << ": " << rec.error().describe();
    if (!rec) continue;
    const Participant p = participantOf(trial);
    WaistSettings settings = base;
    settings.pendulumLength_m = p.sensorHeight_m;
    if (auto k = personalK.find(p.cohort + p.id); k != personalK.end()) settings.k = k->second;
    auto a = analyzeWaist(*rec, settings);
    if (!a) {  // a trial with no reference walking may have none of ours either
      EXPECT_TRUE(ref["INDIP"]["MicroWB"].empty() && ref["Stereophoto"]["MicroWB"].empty()) << trial;
      continue;
    }
    const bool straight = trial.find("Test5") != std::string::npos;
    for (const auto& wb : ref["INDIP"]["MicroWB"]) scoreBout(*a, wb, straight ? out.indip5 : out.indip11);
    for (const auto& wb : ref["Stereophoto"]["MicroWB"]) scoreBout(*a, wb, straight ? out.stereo5 : out.stereo11);
  }
  return out;
}

void print(const char* name, const Scores& s) {
  std::printf(
      "%s: F1 %.3f (TP %zu FP %zu FN %zu; %.3f with the reference's %zu untimed contacts matched and %zu repeated "
      "ones once; %.3f without the %zu FP in reference holes), IC timing median %+.3f s, "
      "median |e| %.3f s; sides %zu/%zu; "
      "per bout |rel. error| mean: contacts %.1f %%, cadence %.1f %%, stride length %.1f %%, speed %.1f %% (%zu "
      "bouts)\n",
      name, s.f1(), s.truePositives, s.falsePositives, s.falseNegatives, s.f1AsTheReferenceKnowsThem(),
      s.untimedReferenceContacts, s.repeatedReferenceContacts, s.f1CoveredByReference(), s.inReferenceHoles,
      median(s.timingErrors_s),
      [&] {
        std::vector<double> m;
        for (double e : s.timingErrors_s) m.push_back(std::abs(e));
        return median(m);
      }(),
      s.sidesRight, s.sidesCompared, mean(s.contactCountErrorPct), mean(s.cadenceErrorPct), mean(s.lengthErrorPct),
      mean(s.speedErrorPct), s.cadenceErrorPct.size());
}

Scores combined(const Scores& a, const Scores& b) {
  Scores s = a;
  s.truePositives += b.truePositives;
  s.falsePositives += b.falsePositives;
  s.falseNegatives += b.falseNegatives;
  s.inReferenceHoles += b.inReferenceHoles;
  s.untimedReferenceContacts += b.untimedReferenceContacts;
  s.repeatedReferenceContacts += b.repeatedReferenceContacts;
  s.untimedInReference += b.untimedInReference;
  s.timingErrors_s.insert(s.timingErrors_s.end(), b.timingErrors_s.begin(), b.timingErrors_s.end());
  return s;
}

double medianAbs(const std::vector<double>& v) {
  std::vector<double> m;
  for (double e : v) m.push_back(std::abs(e));
  return median(m);
}

TEST(WaistAnalysis, MobgapInitialContactsAndBoutParameters) {
  PASSO_REQUIRE_FILE(mobgap() / "reference_parameters.json");
  const MobgapScores s = scoreMobgap({});
  print("Test5 INDIP", s.indip5);
  print("Test5 Stereophoto", s.stereo5);
  print("Test11 INDIP", s.indip11);
  print("Test11 Stereophoto", s.stereo11);
  // The straight walks: every initial contact found, on time.
  EXPECT_GE(s.indip5.f1(), 0.97);
  EXPECT_GE(s.stereo5.f1(), 0.97);
  EXPECT_LE(medianAbs(s.indip5.timingErrors_s), 0.04);
  EXPECT_LE(mean(s.indip5.cadenceErrorPct), 3.0);
  EXPECT_LE(mean(s.stereo5.cadenceErrorPct), 3.0);
  // Daily activities: 7.7 % and 6.8 %; Mobilise-D reports under 8.5 %. The number of contacts in a bout,
  // against all the reference's (its untimed ones too): 10.4 % and 3.2 %; Mobilise-D reports an IC relative
  // error under 11 % (0.0 % on the straight walks).
  EXPECT_LE(mean(s.indip11.cadenceErrorPct), 8.5);
  EXPECT_LE(mean(s.stereo11.cadenceErrorPct), 8.5);
  EXPECT_LE(mean(s.indip11.contactCountErrorPct), 11.0);
  EXPECT_LE(mean(s.stereo11.contactCountErrorPct), 11.0);
  EXPECT_LE(mean(s.indip5.contactCountErrorPct), 1.0);
  // Stride length per straight bout with the general constant (4.7 % and 3.6 %; 4.6 % and 5.1 % from the
  // whole double-integrated excursion; 8.5 % and 10.6 % with Zijlstra and Hof's 1.25), and per daily
  // activity's bout (35.6 % and 24.2 %; 41.3 % and 28.0 % from the whole excursion).
  EXPECT_LE(mean(s.indip5.lengthErrorPct), 5.0);
  EXPECT_LE(mean(s.stereo5.lengthErrorPct), 5.0);
  EXPECT_LE(mean(s.indip11.lengthErrorPct), 38.0);
  EXPECT_LE(mean(s.stereo11.lengthErrorPct), 26.0);
  // Every contact of the straight walks has its side (36 of 36 and 39 of 40 right), and the daily
  // activities' nearly all (176 of 178 and 155 of 155): the weight transfers' directions. With the bouts'
  // alternation fitted to the pelvis's yaw before (algorithm 0.4.9), 27 of 27 and 37 of 38 + 38 of 38.
  EXPECT_EQ(s.indip5.sidesRight, s.indip5.sidesCompared);
  EXPECT_GE(s.indip5.sidesCompared, 34u);
  EXPECT_GE(s.stereo5.sidesCompared, 38u);
  const Scores daily = [&] {
    Scores d = s.indip11;
    d.sidesRight += s.stereo11.sidesRight;
    d.sidesCompared += s.stereo11.sidesCompared;
    return d;
  }();
  EXPECT_GE(daily.sidesRight, 0.98 * static_cast<double>(daily.sidesCompared));
  EXPECT_GE(daily.sidesCompared, 300u);
  // Daily activities: F1 0.857 and 0.899 (0.831 and 0.850 from the loading peaks alone, algorithm 0.4.9);
  // the 0.9 against INDIP is not reached: 27 of the 38 false contacts fall in INDIP's own holes,
  // and most of the rest of the errors are HA002's and the person with MS's turning and shuffling.
  EXPECT_GE(combined(s.indip11, s.stereo11).f1(), 0.86);
  EXPECT_GE(combined(s.indip11, s.stereo11).f1CoveredByReference(), 0.92);
  // Where the insoles saw a step they could not time, a contact is found between its neighbours (13 of 13
  // and 8 of 8); against the contacts the reference gives, F1 is 0.891 and 0.920.
  const Scores daily11 = combined(s.indip11, s.stereo11);
  EXPECT_EQ(daily11.untimedReferenceContacts, daily11.untimedInReference);
  EXPECT_GE(daily11.untimedInReference, 10u);
  EXPECT_GE(daily11.f1AsTheReferenceKnowsThem(), 0.89);
  EXPECT_LE(medianAbs(combined(s.indip11, s.stereo11).timingErrors_s), 0.05);
}

// The personal calibration as a clinic would do it: one straight walk of known length (here the
// reference's speed times its duration, first to last heel strike) gives the person's K, which is then
// used on the person's other recordings.
TEST(WaistAnalysis, MobgapPersonalCalibration) {
  PASSO_REQUIRE_FILE(mobgap() / "reference_parameters.json");
  const nlohmann::json reference = readJson(mobgap() / "reference_parameters.json");
  std::map<std::string, double> personalK;
  std::set<std::string> calibrationTrials;
  for (const auto& [trial, ref] : reference.items()) {
    const Participant p = participantOf(trial);
    if (trial.find("Test5") == std::string::npos || personalK.count(p.cohort + p.id)) continue;
    const auto& bouts = ref["INDIP"]["MicroWB"].empty() ? ref["Stereophoto"]["MicroWB"] : ref["INDIP"]["MicroWB"];
    if (bouts.size() != 1) continue;
    const double distance =
        bouts[0]["WalkingSpeed"].get<double>() * (bouts[0]["End"].get<double>() - bouts[0]["Start"].get<double>());
    auto rec = readMobgapTrial(trialCsv(trial));
    ASSERT_TRUE(rec);
    WaistSettings settings;
    settings.pendulumLength_m = p.sensorHeight_m;
    auto steps = waistUnitSteps(*rec, settings);
    ASSERT_TRUE(steps) << steps.error().describe();
    auto k = fitModelConstant(*steps, distance);
    ASSERT_TRUE(k);
    std::printf("%s: K = %.3f from %s (%.2f m)\n", (p.cohort + p.id).c_str(), *k, trial.c_str(), distance);
    EXPECT_GT(*k, 0.6);
    EXPECT_LT(*k, 1.4);
    personalK[p.cohort + p.id] = *k;
    calibrationTrials.insert(trial);
  }
  ASSERT_EQ(personalK.size(), 3u);
  // Scored on every trial but the calibration walks.
  const MobgapScores general = scoreMobgap({}, {}, calibrationTrials);
  const MobgapScores personal = scoreMobgap({}, personalK, calibrationTrials);
  print("Test5 INDIP, general K", general.indip5);
  print("Test5 Stereophoto, general K", general.stereo5);
  print("Test5 INDIP, personal K", personal.indip5);
  print("Test5 Stereophoto, personal K", personal.stereo5);
  print("Test11 INDIP, personal K", personal.indip11);
  print("Test11 Stereophoto, personal K", personal.stereo11);
  // On the other straight walk the general constant is already within 3-5 %, and a constant fitted on one
  // 4-5 m walk (its distance itself derived from the reference's speed) does not beat it (8-9 %); on the
  // slow, turning daily activities, where the general constant over-estimates, the person's own lowers the
  // error by a fifth to a third (35.6 -> 22.6 %, 24.2 -> 18.7 %).
  EXPECT_LT(mean(general.indip5.lengthErrorPct), 7.0);
  EXPECT_LT(mean(personal.indip5.lengthErrorPct), 12.0);
  EXPECT_LT(mean(personal.stereo5.lengthErrorPct), 10.0);
  EXPECT_LT(mean(personal.indip11.lengthErrorPct), 0.8 * mean(general.indip11.lengthErrorPct));
  EXPECT_LT(mean(personal.stereo11.lengthErrorPct), 0.8 * mean(general.stereo11.lengthErrorPct));
}

// A trunk that rises and falls by h each step (lowest, and decelerating hardest, at each heel strike) and
// turns about the vertical with each step: the contacts, the sides and the inverted-pendulum length are
// those the equations give.
constexpr double kPendulumStep_s = 0.55, kPendulumH_m = 0.03;

// Walking from 2 s to 18 s; `turn_radps` added to the yaw rate from `turnFrom_s` to `turnTo_s`; the trunk's
// sideways sway `sway_mps2` at its peak.
Recording pendulumWalk(double turnFrom_s = 0, double turnTo_s = 0, double turn_radps = 0, double sway_mps2 = 0.5) {
  const double fs = 100, step = kPendulumStep_s, h = kPendulumH_m;
  Recording rec;
  const double w = 2 * std::numbers::pi / step;
  for (int k = 0; k < static_cast<int>(20 * fs); ++k) {
    const double t = k / fs;
    const bool walking = t > 2 && t < 18;
    // z = -h/2 cos(w t): lowest at t = n * step; its acceleration is (h/2) w^2 cos(w t).
    const double az = walking ? 0.5 * h * w * w * std::cos(w * t) : 0.0;
    // Right heel strikes at even n: the pelvis then turns clockwise (negative yaw rate) for a step.
    double yaw = walking ? -0.3 * std::sin(w * t / 2) : 0.0;
    if (t >= turnFrom_s && t < turnTo_s) yaw += turn_radps;
    // The trunk sways over the stance foot, accelerating away from it: leftwards (+) from a right heel
    // strike to the next left one, crossing zero in the double support a tenth of a step after each
    // contact. Forwards it is thrown until each heel strike and braked after it.
    const double lateral = walking ? sway_mps2 * std::sin(w / 2 * (t - 0.1 * step)) : 0.0;
    const double forward = walking ? -1.0 * std::sin(w * t) : 0.0;
    rec.time_s.push_back(t);
    // Mounted upside down and turned (x forwards, y to the right, z down): the method needs only gravity
    // to find the vertical, and the walking itself for the rest.
    rec.acc.emplace_back(forward, -lateral, -(kStandardGravity + az));
    rec.gyr.emplace_back(0, 0, -yaw);
  }
  return rec;
}

TEST(WaistAnalysis, SyntheticPendulumWalk) {
  const double step = kPendulumStep_s, h = kPendulumH_m, l = 0.95;
  const Recording rec = pendulumWalk();
  WaistSettings settings;
  settings.pendulumLength_m = l;
  auto a = analyzeWaist(rec, settings);
  ASSERT_TRUE(a) << a.error().describe();
  ASSERT_EQ(a->bouts.size(), 1u);
  const double expected = std::floor(16 / step);  // heel strikes inside the walking stretch
  EXPECT_NEAR(static_cast<double>(a->initialContacts_s.size()), expected, 2.0);
  for (std::size_t i = 0; i < a->initialContacts_s.size(); ++i) {
    const double t = a->initialContacts_s[i];
    const double n = std::round(t / step);
    EXPECT_NEAR(t, n * step, 0.15) << i;  // the sinusoid's steepest rise is a quarter step early at worst
    const bool right = static_cast<long>(n) % 2 == 0;
    EXPECT_EQ(a->initialContactSides[i], right ? Side::Right : Side::Left) << i << " at " << t;
  }
  EXPECT_NEAR(*a->summary.cadenceStepsPerMin, 60 / step, 0.5);
  const double stepLength = kGeneralPendulumK * 2 * std::sqrt(2 * l * h - h * h);  // Zijlstra and Hof 2003
  ASSERT_GT(a->summary.strideLength_m.n, 10u);
  EXPECT_NEAR(a->summary.strideLength_m.mean, 2 * stepLength, 0.02 * 2 * stepLength);
  EXPECT_NEAR(a->summary.speed_mps.mean, 2 * stepLength / (2 * step), 0.03);

  // interfaces.md: times from the first sample, whatever the recording's clock reads.
  Recording late = rec;
  for (double& t : late.time_s) t += 1000;
  auto b = analyzeWaist(late, settings);
  ASSERT_TRUE(b);
  ASSERT_EQ(b->initialContacts_s.size(), a->initialContacts_s.size());
  for (std::size_t i = 0; i < a->initialContacts_s.size(); ++i)
    EXPECT_NEAR(b->initialContacts_s[i], a->initialContacts_s[i], 1e-9);
  EXPECT_NEAR(b->strides.back().end_s, a->strides.back().end_s, 1e-9);
  EXPECT_NEAR(b->bouts.front().start_s, a->bouts.front().start_s, 1e-9);
}

// A turn inside the walk: the strides that turn by more than kTurnDeg (a 90 deg turn over 2 s here) are
// flagged and left out of the summary; the pelvis's step-by-step rotation flags none of the others.
TEST(WaistAnalysis, TurningStridesAreFlagged) {
  WaistSettings settings;
  settings.pendulumLength_m = 0.95;
  const double turnFrom = 9, turnTo = 11;
  auto a = analyzeWaist(pendulumWalk(turnFrom, turnTo, std::numbers::pi / 4), settings);
  ASSERT_TRUE(a) << a.error().describe();
  std::size_t turns = 0;
  for (const SegmentStride& s : a->strides) {
    // Turned by over 20 deg: more than 0.45 s of the stride (1.1 s) inside the 45 deg/s turn.
    const double inside = std::max(0.0, std::min(s.end_s, turnTo) - std::max(s.start_s, turnFrom));
    if (inside > 0.5) {
      EXPECT_TRUE(s.flags.turn) << s.start_s << " - " << s.end_s;
    } else if (inside < 0.4) {
      EXPECT_FALSE(s.flags.turn) << s.start_s << " - " << s.end_s;
    }
    turns += s.flags.turn ? 1 : 0;
  }
  EXPECT_GE(turns, 3u);
  EXPECT_LE(turns, 5u);
  // Gait initiation and termination too: the bout's first and last strides are partial, and only they.
  ASSERT_EQ(a->bouts.size(), 1u);
  EXPECT_TRUE(a->strides.front().flags.partial && a->strides.back().flags.partial);
  const auto partial =
      std::count_if(a->strides.begin(), a->strides.end(), [](const SegmentStride& s) { return s.flags.partial; });
  EXPECT_EQ(partial, 2);
  const auto unflagged = static_cast<std::size_t>(
      std::count_if(a->strides.begin(), a->strides.end(), [](const SegmentStride& s) { return !s.flags.any(); }));
  EXPECT_EQ(unflagged, a->strides.size() - turns - 2);
  EXPECT_EQ(a->summary.strides, unflagged);
  EXPECT_EQ(a->summary.strideLength_m.n, unflagged);
  auto straight = analyzeWaist(pendulumWalk(), settings);
  ASSERT_TRUE(straight);
  EXPECT_TRUE(std::none_of(straight->strides.begin(), straight->strides.end(),
                           [](const SegmentStride& s) { return s.flags.turn; }));
}

// Turning, the loading peaks fall out of step with the feet (mobgap's daily activities: half a step from
// the contacts), while the weight still goes from foot to foot: inside a 90 deg turn the synthetic trunk's
// vertical acceleration runs half a step late, and the contacts are still every heel strike's, on its side,
// from the lateral sway's weight transfers.
TEST(WaistAnalysis, TurningStepsAreTheWeightTransfers) {
  const double turnFrom = 9, turnTo = 11, step = kPendulumStep_s, h = kPendulumH_m;
  Recording rec = pendulumWalk(turnFrom, turnTo, std::numbers::pi / 4);
  const double w = 2 * std::numbers::pi / step;
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const double t = rec.time_s[k];
    if (t >= turnFrom && t < turnTo)
      rec.acc[k].z() = -(kStandardGravity + 0.5 * h * w * w * std::cos(w * (t - step / 2)));
  }
  auto a = analyzeWaist(rec);
  ASSERT_TRUE(a) << a.error().describe();
  std::size_t inTurn = 0;
  for (std::size_t i = 0; i < a->initialContacts_s.size(); ++i) {
    const double t = a->initialContacts_s[i];
    if (t < turnFrom + 0.3 || t > turnTo - 0.3) continue;  // the turn's smoothed rate rises and falls at its edges
    ++inTurn;
    const double n = std::round(t / step);
    EXPECT_NEAR(t, n * step, 0.05) << i;  // half a step (0.275 s) off from the loading peaks
    EXPECT_EQ(a->initialContactSides[i], static_cast<long>(n) % 2 == 0 ? Side::Right : Side::Left) << i << " at " << t;
  }
  EXPECT_GE(inTurn, 2u);
  EXPECT_LE(inTurn, 3u);
}

// Where the sway shows no steps (a walker who does not sway, a sensor that reads none), the loading peaks
// are all there is, turning too: the same walk and turn with no sway keeps every heel strike, and the
// pelvis's turning with each step names their sides.
TEST(WaistAnalysis, AWalkWithoutSwayKeepsItsTurningSteps) {
  const double turnFrom = 9, turnTo = 11, step = kPendulumStep_s;
  auto a = analyzeWaist(pendulumWalk(turnFrom, turnTo, std::numbers::pi / 4, 0.0));
  ASSERT_TRUE(a) << a.error().describe();
  ASSERT_EQ(a->bouts.size(), 1u);
  EXPECT_NEAR(static_cast<double>(a->initialContacts_s.size()), std::floor(16 / step), 2.0);
  std::size_t inTurn = 0;
  for (std::size_t i = 0; i < a->initialContacts_s.size(); ++i) {
    const double t = a->initialContacts_s[i];
    if (t > turnFrom && t < turnTo) ++inTurn;
    const auto n = static_cast<long>(std::round(t / step));
    EXPECT_EQ(a->initialContactSides[i], n % 2 == 0 ? Side::Right : Side::Left) << i << " at " << t;
  }
  EXPECT_GE(inTurn, 3u);  // 2 s of 0.55 s steps
}

// The trunk's turns (El-Gohary et al. 2014): a walk turning 180 deg left and then 90 deg right, each with
// a smooth (raised-cosine) yaw rate over its duration, on top of the pelvis's rotation with each step.
struct TrunkTurn {
  double from_s, duration_s, deg;
};

// pendulumWalk's trunk turning by `t.deg` (left positive) over its duration, the rate a raised cosine.
void addTurn(Recording& rec, const TrunkTurn& t) {
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const double u = (rec.time_s[k] - t.from_s) / t.duration_s;
    if (u < 0 || u > 1) continue;
    const double rate = t.deg * std::numbers::pi / 180 / t.duration_s * (1 - std::cos(2 * std::numbers::pi * u));
    rec.gyr[k].z() -= rate;  // mounted upside down: up is -z
  }
}

TEST(WaistAnalysis, TrunkTurnsAreFoundWithTheirAngleAndTime) {
  Recording rec = pendulumWalk();
  const TrunkTurn truth[] = {{6.0, 2.5, 180}, {12.0, 1.5, -90}};
  for (const TrunkTurn& t : truth) addTurn(rec, t);
  auto a = analyzeWaist(rec);
  ASSERT_TRUE(a) << a.error().describe();
  ASSERT_EQ(a->turns.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const WalkTurn& found = a->turns[i];
    std::printf("[ figures ] trunk turn %zu: %.1f deg (truth %.0f), %.2f-%.2f s (truth %.2f-%.2f s)\n", i, found.deg,
                truth[i].deg, found.start_s, found.end_s, truth[i].from_s, truth[i].from_s + truth[i].duration_s);
    EXPECT_NEAR(found.deg, truth[i].deg, 0.03 * std::abs(truth[i].deg));
    EXPECT_NEAR(found.start_s, truth[i].from_s, 0.3);
    EXPECT_NEAR(found.end_s, truth[i].from_s + truth[i].duration_s, 0.3);
  }
  // Walking straight, the pelvis's rotation with each step is no turn.
  auto straight = analyzeWaist(pendulumWalk());
  ASSERT_TRUE(straight);
  EXPECT_TRUE(straight->turns.empty());
}

// Timed Up and Go from the lower back alone (as BTS G-Walk times it): the named phases from the trunk's
// turns and the first and last initial contacts, between the clinician's way-points.
TEST(WaistAnalysis, TimedUpAndGoPhasesFromTheTrunk) {
  Recording rec = pendulumWalk();
  addTurn(rec, {7.0, 2.5, 180});   // at the line
  addTurn(rec, {15.0, 2.5, 180});  // turning to sit down
  rec.metadata.emplace_back("note", "waypoint 1 at device time 1.000 s");
  rec.metadata.emplace_back("note", "waypoint 2 at device time 19.500 s");
  auto a = analyzeWaist(rec);
  ASSERT_TRUE(a) << a.error().describe();
  auto outcome = protocolOutcome("Timed Up and Go", progressOf(*a));
  ASSERT_TRUE(outcome && outcome->has_value()) << (outcome ? "none" : outcome.error().message);
  ASSERT_TRUE((*outcome)->breakdown) << (*outcome)->detail;
  const auto& phases = (*outcome)->breakdown->phases;
  ASSERT_EQ(phases.size(), 5u);
  const double firstContact = a->initialContacts_s.front();
  const double want[] = {firstContact - 1.0, 7.0 - firstContact, 2.5, 15.0 - 9.5, 19.5 - 15.0};
  for (std::size_t k = 0; k < 5; ++k) {
    std::printf("[ figures ] trunk TUG %s %.2f s, truth %.2f s\n", phases[k].name.c_str(), phases[k].seconds, want[k]);
    // The turn's edges are where the smoothed rate falls under 5 deg/s: 0.05-0.26 s out, with the
    // pelvis's rotation at each step on top (TrunkTurnsAreFoundWithTheirAngleAndTime).
    EXPECT_NEAR(phases[k].seconds, want[k], 0.4) << phases[k].name;
  }
  EXPECT_NEAR((*outcome)->breakdown->turnDeg, 180, 5);
  // A shank swings about one axis and knows no turn: the time stands, without phases.
  SegmentAnalysis shank = *a;
  shank.turnsFlagged = false;
  auto untimed = protocolOutcome("Timed Up and Go", progressOf(shank));
  ASSERT_TRUE(untimed && untimed->has_value());
  EXPECT_FALSE((*untimed)->breakdown);
}

// The sensor may sit on the lower back at any orientation: the vertical comes from gravity, the walking
// direction from the walking itself. HA001's daily activities turned by an arbitrary rotation (as if
// strapped on sideways and tilted) give the same contacts and sides.
TEST(WaistAnalysis, AnyMountingGivesTheSameStepsAndSides) {
  PASSO_REQUIRE_FILE(mobgap() / "reference_parameters.json");
  auto rec = readMobgapTrial(trialCsv("HA/001/TimeMeasure1/Test11/Trial1"));
  ASSERT_TRUE(rec);
  auto upright = analyzeWaist(*rec);
  ASSERT_TRUE(upright) << upright.error().describe();
  const Eigen::Matrix3d turned =
      (Eigen::AngleAxisd(1.9, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()))
          .toRotationMatrix();
  Recording other = *rec;
  for (std::size_t k = 0; k < other.size(); ++k) {
    other.acc[k] = turned * other.acc[k];
    other.gyr[k] = turned * other.gyr[k];
  }
  auto a = analyzeWaist(other);
  ASSERT_TRUE(a) << a.error().describe();
  ASSERT_EQ(a->initialContacts_s.size(), upright->initialContacts_s.size());
  std::size_t sameSide = 0;
  for (std::size_t i = 0; i < a->initialContacts_s.size(); ++i) {
    EXPECT_NEAR(a->initialContacts_s[i], upright->initialContacts_s[i], 0.011) << i;
    if (a->initialContactSides[i] == upright->initialContactSides[i]) ++sameSide;
  }
  EXPECT_EQ(sameSide, a->initialContacts_s.size());
}

// A change of posture is no walking: HA001's daily activities open with 4 s of stillness in a posture 12-20
// deg from its walking's (neither reference walks before 6.33 s), where the gravity estimate of the next
// 10 s, shortened by averaging the two directions, left the vertical signal flat at +0.5 m/s^2, over the
// loading peaks' threshold: its small bumps had been 4 contacts, at 0.2-2.5 s.
TEST(WaistAnalysis, AStillPostureIsNoWalkingBout) {
  PASSO_REQUIRE_FILE(mobgap() / "reference_parameters.json");
  auto rec = readMobgapTrial(trialCsv("HA/001/TimeMeasure1/Test11/Trial1"));
  ASSERT_TRUE(rec);
  auto a = analyzeWaist(*rec);
  ASSERT_TRUE(a) << a.error().describe();
  ASSERT_FALSE(a->initialContacts_s.empty());
  EXPECT_GE(a->initialContacts_s.front(), 4.0);
  EXPECT_GE(a->bouts.front().start_s, 4.0);
}

// On real walks: the straight walks (Test5) turn only where a walk ends in a turn, the daily activities
// (Test11: turns, shuffles, stops) turn in about half their strides, and the trunk turns many times.
TEST(WaistAnalysis, MobgapTurnsAreWhereTheWalksTurn) {
  PASSO_REQUIRE_FILE(mobgap() / "reference_parameters.json");
  std::size_t straight = 0, straightTurns = 0, daily = 0, dailyTurns = 0;
  const nlohmann::json reference = readJson(mobgap() / "reference_parameters.json");
  for (const auto& [trial, ref] : reference.items()) {
    auto rec = readMobgapTrial(trialCsv(trial));
    ASSERT_TRUE(rec) << trial;
    auto a = analyzeWaist(*rec);
    if (!a) continue;
    const auto turns = static_cast<std::size_t>(
        std::count_if(a->strides.begin(), a->strides.end(), [](const SegmentStride& s) { return s.flags.turn; }));
    const bool isStraight = trial.find("Test5") != std::string::npos;
    // The trunk's turns of 45 deg or more: none in a straight walk; the daily activities turn 12-21 times
    // (HA001, HA002, MS001), from 48 to 353 deg (against the cameras' turns: MobgapTrunkTurnsAgainstTheCameras).
    if (isStraight) {
      EXPECT_TRUE(a->turns.empty()) << trial;
    } else {
      EXPECT_GE(a->turns.size(), 8u) << trial;
    }
    (isStraight ? straight : daily) += a->strides.size();
    (isStraight ? straightTurns : dailyTurns) += turns;
  }
  std::printf("turning strides: Test5 %zu of %zu, Test11 %zu of %zu\n", straightTurns, straight, dailyTurns, daily);
  EXPECT_GT(straight, 40u);
  EXPECT_LE(straightTurns, straight / 10);
  EXPECT_GT(daily, 250u);
  EXPECT_GT(dailyTurns, daily * 4 / 10);
  EXPECT_LT(dailyTurns, daily * 7 / 10);
}

// The trunk's turns against the cameras' (stereophotogrammetry's Turn_Angle: each bout's turns, in order,
// without their times). Ours are whole turns; one running past a bout's ends counts the share of its angle
// inside the bout (its rate taken as even). Turns of 45 deg or more on both sides.
TEST(WaistAnalysis, MobgapTrunkTurnsAgainstTheCameras) {
  PASSO_REQUIRE_FILE(mobgap() / "reference_parameters.json");
  const nlohmann::json reference = readJson(mobgap() / "reference_parameters.json");
  std::size_t bouts = 0, sameCount = 0, theirs = 0, ours = 0, paired = 0, sameWay = 0;
  std::vector<double> angleErrors;
  for (const auto& [trial, ref] : reference.items()) {
    auto rec = readMobgapTrial(trialCsv(trial));
    ASSERT_TRUE(rec) << trial;
    auto a = analyzeWaist(*rec);
    if (!a) continue;
    for (const auto& wb : ref["Stereophoto"]["MicroWB"]) {
      std::vector<double> cameras;
      const auto& angles = wb["Turn_Angle"];
      for (const auto& angle : angles.is_array() ? angles : nlohmann::json::array({angles})) {
        if (angle.is_number() && std::abs(angle.get<double>()) >= kTrunkTurnDeg) cameras.push_back(angle);
      }
      std::vector<double> found;
      const double from = wb["Start"].get<double>(), to = wb["End"].get<double>();
      for (const WalkTurn& t : a->turns) {
        const double inside = std::min(t.end_s, to) - std::max(t.start_s, from);
        if (inside <= 0) continue;
        const double angle = t.deg * inside / (t.end_s - t.start_s);
        if (std::abs(angle) >= kTrunkTurnDeg) found.push_back(angle);
      }
      ++bouts;
      theirs += cameras.size();
      ours += found.size();
      if (cameras.size() != found.size()) continue;
      ++sameCount;
      for (std::size_t i = 0; i < cameras.size(); ++i) {
        ++paired;
        if (cameras[i] * found[i] > 0) ++sameWay;
        angleErrors.push_back(std::abs(cameras[i] - found[i]));
      }
    }
  }
  std::printf(
      "[ figures ] trunk turns against the cameras: %zu bouts, %zu with as many turns; %zu turns theirs, %zu "
      "ours; %zu paired, %zu the same way, angle error median %.0f deg, mean %.0f deg\n",
      bouts, sameCount, theirs, ours, paired, sameWay, median(angleErrors), mean(angleErrors));
  EXPECT_GE(bouts, 15u);
  EXPECT_GE(sameCount, bouts * 8 / 10);
  EXPECT_GE(sameWay + 1, paired);
  EXPECT_GE(paired, 10u);
  EXPECT_LE(median(angleErrors), 20.0);
}

// Lost samples (a dropped radio packet): a hole under 0.1 s keeps the walking bout, its strides and
// lengths; a longer gap ends the bout there, with a warning.
TEST(WaistAnalysis, AShortHoleIsBridgedAGapEndsTheBout) {
  PASSO_REQUIRE_FILE(trialCsv("HA/001/TimeMeasure1/Test5/Trial1"));
  auto rec = readMobgapTrial(trialCsv("HA/001/TimeMeasure1/Test5/Trial1"));
  ASSERT_TRUE(rec);
  WaistSettings settings;
  settings.pendulumLength_m = participantOf("HA/001/TimeMeasure1/Test5/Trial1").sensorHeight_m;
  auto intact = analyzeWaist(*rec, settings);
  ASSERT_TRUE(intact);
  // Between the bout's middle two contacts: both halves keep their steps.
  const std::size_t middle = intact->initialContacts_s.size() / 2;
  const double gapAt_s =
      rec->time_s.front() + (intact->initialContacts_s[middle - 1] + intact->initialContacts_s[middle]) / 2;
  auto without = [&](std::size_t samples) {
    Recording r = *rec;
    const auto at = std::lower_bound(r.time_s.begin(), r.time_s.end(), gapAt_s) - r.time_s.begin();
    r.time_s.erase(r.time_s.begin() + at, r.time_s.begin() + at + static_cast<std::ptrdiff_t>(samples));
    r.acc.erase(r.acc.begin() + at, r.acc.begin() + at + static_cast<std::ptrdiff_t>(samples));
    r.gyr.erase(r.gyr.begin() + at, r.gyr.begin() + at + static_cast<std::ptrdiff_t>(samples));
    r.clipped.clear();
    return analyzeWaist(r, settings);
  };
  auto hole = without(4);  // 40 ms
  ASSERT_TRUE(hole);
  EXPECT_EQ(hole->bouts.size(), intact->bouts.size());
  ASSERT_EQ(hole->strides.size(), intact->strides.size());
  EXPECT_NEAR(hole->summary.strideLength_m.mean, intact->summary.strideLength_m.mean,
              0.01 * intact->summary.strideLength_m.mean);
  EXPECT_FALSE(hole->warnings.empty());  // said, not hidden
  auto gap = without(15);                // 150 ms
  ASSERT_TRUE(gap);
  EXPECT_EQ(gap->bouts.size(), intact->bouts.size() + 1);
  EXPECT_LT(gap->strides.size(), intact->strides.size());
  EXPECT_TRUE(std::any_of(gap->warnings.begin(), gap->warnings.end(),
                          [](const std::string& w) { return w.find("walking bouts end there") != std::string::npos; }));
}

// Standing, or lying, is not walking: a clear refusal, never made-up steps.
TEST(WaistAnalysis, RefusesRecordingsWithoutWalking) {
  Recording rec;
  for (int k = 0; k < 1000; ++k) {
    rec.time_s.push_back(k / 100.0);
    rec.acc.emplace_back(0.01 * std::sin(k * 0.7), 0, kStandardGravity);
    rec.gyr.emplace_back(0, 0, 0);
  }
  auto a = analyzeWaist(rec);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find("no walking"), std::string::npos) << a.error().message;
}

// Left / right step times from the lower back alone (sidedStepSymmetry), against optical motion capture's
// steps of the same straight walks. Compared step by step: each of our summary's steps whose two contacts
// match the reference's within 0.1 s, against the reference's step between them (the landing foot's side).
// Stereophotogrammetry, not the insoles: for the person with MS, INDIP's right contacts come 0.12-0.23 s
// after the cameras' (a forefoot landing the insole's pressure sees late), and its steps read a 41 %
// asymmetry the cameras do not see (ours and theirs: under 10 %).
TEST(WaistAnalysis, MobgapStepTimesBySide) {
  PASSO_REQUIRE_FILE(mobgap() / "reference_parameters.json");
  const nlohmann::json reference = readJson(mobgap() / "reference_parameters.json");
  std::size_t trials = 0, steps = 0;
  double worst = 0;
  for (const auto& [trial, ref] : reference.items()) {
    if (trial.find("Test5") == std::string::npos || ref["Stereophoto"]["MicroWB"].empty()) continue;
    auto rec = readMobgapTrial(trialCsv(trial));
    ASSERT_TRUE(rec) << trial;
    auto a = analyzeWaist(*rec);
    ASSERT_TRUE(a) << trial;
    std::vector<double> refTimes;
    std::vector<std::string> refSides;
    for (const auto& wb : ref["Stereophoto"]["MicroWB"]) {
      for (std::size_t i = 0; i < wb["InitialContact_Event"].size(); ++i) {
        if (!wb["InitialContact_Event"][i].is_number()) continue;
        refTimes.push_back(wb["InitialContact_Event"][i]);
        refSides.push_back(wb["InitialContact_LeftRight"][i]);
      }
    }
    auto nearest = [&](double t) {
      std::size_t best = 0;
      for (std::size_t i = 1; i < refTimes.size(); ++i)
        if (std::abs(refTimes[i] - t) < std::abs(refTimes[best] - t)) best = i;
      return best;
    };
    std::vector<double> oursBySide[2], refBySide[2];
    for (const SegmentStride& st : a->strides) {
      if (st.flags.any() || st.side == Side::Unknown || refTimes.size() < 2) continue;
      const auto end = std::lower_bound(a->initialContacts_s.begin(), a->initialContacts_s.end(), st.end_s);
      const double from = *(end - 1);
      const std::size_t r1 = nearest(st.end_s), r0 = nearest(from);
      if (r1 != r0 + 1 || std::abs(refTimes[r1] - st.end_s) > 0.1 || std::abs(refTimes[r0] - from) > 0.1) continue;
      const int side = st.side == Side::Left ? 0 : 1;
      EXPECT_EQ(refSides[r1], side == 0 ? "Left" : "Right") << trial << " at " << st.end_s;
      oursBySide[side].push_back(st.end_s - from);
      refBySide[side].push_back(refTimes[r1] - refTimes[r0]);
    }
    const auto items = sidedStepSymmetry(*a);
    if (items.empty()) continue;  // under kMinStepsPerSide steps a side in the summary
    const double l = mean(refBySide[0]), r = mean(refBySide[1]);
    std::printf(
        "[ figures ] %s: step time left %.3f s (cameras %.3f over the same %zu steps), right %.3f s (cameras %.3f, "
        "%zu), SI %+.1f %% (cameras %+.1f %%)\n",
        trial.c_str(), items[0].left, l, refBySide[0].size(), items[0].right, r, refBySide[1].size(), items[0].indexPct,
        100 * (l - r) / ((l + r) / 2));
    worst = std::max(worst, std::max(std::abs(mean(oursBySide[0]) - l), std::abs(mean(oursBySide[1]) - r)));
    // The index over 3-4 steps a side: within 8 points of the cameras' (-3.6 / -0.7, -1.2 / +6.5, -8.6 / -1.8 %).
    EXPECT_NEAR(items[0].indexPct, 100 * (l - r) / ((l + r) / 2), 8.0) << trial;
    steps += refBySide[0].size() + refBySide[1].size();
    ++trials;
  }
  std::printf("[ figures ] %zu trials, %zu steps: worst side's mean step time %.3f s off the cameras\n", trials, steps,
              worst);
  // Each contact is 0.02-0.03 s from the cameras' (IC timing above): a side's mean step over 3-4 steps is
  // within 0.033 s.
  EXPECT_GE(trials, 3u);
  EXPECT_LT(worst, 0.035);
}

}  // namespace
}  // namespace passo

// What Review and the reports compute on top of the foot analysis: corrections (moved events, excluded
// strides), the time-normalised gait cycle, the summary items with their normative band.
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/analysis_corrections.h"
#include "estimation/calibration.h"
#include "estimation/gait_cycle.h"
#include "estimation/report_values.h"
#include "estimation/simulation_scenarios.h"
#include "io/bids_motion.h"
#include "io/json_util.h"
#include "io/summary_csv.h"
#include "io/text_file.h"

#include <filesystem>

namespace passo {

namespace {

const FootAnalysis& walk() {
  static const FootAnalysis a = [] {
    auto session = simulateScenario("walk-100", 3);
    auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
    return *analyzeFoot(*si);
  }();
  return a;
}

}  // namespace

TEST(AnalysisCorrections, MovingAHeelStrikeChangesItsTwoStridesOnly) {
  const FootAnalysis& a = walk();
  const std::size_t k = 5;
  ASSERT_TRUE(a.strides[k].heelStrike_s && a.strides[k].duration_s && a.strides[k + 1].duration_s);
  const double later = *a.strides[k].heelStrike_s + 0.02;
  AnalysisCorrections c;
  c.moves.push_back({k, GaitEvent::HeelStrike, later});
  auto corrected = applyCorrections(a, c);
  ASSERT_TRUE(corrected) << corrected.error().describe();
  // Stride k's time grows by 20 ms, the next stride's shrinks by as much; the others are untouched.
  EXPECT_NEAR(*corrected->strides[k].heelStrike_s, later, 1e-12);
  EXPECT_NEAR(*corrected->strides[k].duration_s - *a.strides[k].duration_s, 0.02, 1e-9);
  EXPECT_NEAR(*corrected->strides[k + 1].duration_s - *a.strides[k + 1].duration_s, -0.02, 1e-9);
  EXPECT_DOUBLE_EQ(*corrected->strides[k + 2].duration_s, *a.strides[k + 2].duration_s);
  EXPECT_GT(*corrected->strides[k].swingPct, *a.strides[k].swingPct);
  EXPECT_DOUBLE_EQ(corrected->strides[k].length_m, a.strides[k].length_m);  // positions do not depend on events
}

TEST(AnalysisCorrections, ExcludingAStrideLeavesItOutOfTheSummary) {
  const FootAnalysis& a = walk();
  std::size_t used = a.summary.strides;
  AnalysisCorrections c;
  std::size_t k = 0;
  while (a.strides[k].flags.any()) ++k;
  c.excludedStrides.insert(k);
  auto corrected = applyCorrections(a, c);
  ASSERT_TRUE(corrected);
  EXPECT_TRUE(corrected->strides[k].flags.excluded);
  EXPECT_EQ(corrected->summary.strides, used - 1);
  // Undoing is applying the corrections without it: the automatic summary comes back exactly.
  auto undone = applyCorrections(a, AnalysisCorrections{});
  EXPECT_EQ(undone->summary.strides, used);
  EXPECT_DOUBLE_EQ(undone->summary.strideLength_m.mean, a.summary.strideLength_m.mean);
}

TEST(AnalysisCorrections, AMoveOutsideItsSwingIsRefused) {
  const FootAnalysis& a = walk();
  AnalysisCorrections c;
  c.moves.push_back({4, GaitEvent::HeelStrike, a.strides[4].footFlat_s + 0.5});
  auto refused = applyCorrections(a, c);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("a heel strike of stride 5 must lie between"), std::string::npos)
      << refused.error().message;
  c.moves = {{999, GaitEvent::ToeOff, 1.0}};
  EXPECT_EQ(applyCorrections(a, c).error().message, "stride 1000 does not exist");
}

// The simulated walk's foot pitches the same way every stride: the mean cycle has the walk's toe-off
// (the simulator's stance of 60 %) and a small SD; the pitch at heel strike (0 %) is the strike angle.
TEST(GaitCycle, MeanCycleOfAStraightWalk) {
  const FootAnalysis& a = walk();
  const GaitCycleCurve curve = gaitCycle(a, a.pitchAngle_rad);
  ASSERT_EQ(curve.percent.size(), 101u);
  EXPECT_EQ(curve.strides, a.summary.strides);
  EXPECT_NEAR(curve.toeOffPct, a.summary.stancePct.mean, 0.5);
  double worstSd = 0;
  for (double sd : curve.sd) worstSd = std::max(worstSd, sd);
  EXPECT_LT(worstSd * 180 / 3.14159265358979, 1.0);  // degrees: identical strides
  double meanStrike = 0;
  std::size_t n = 0;
  for (const StrideResult& s : a.strides) {
    if (s.flags.any() || !s.footStrikeAngleDeg) continue;
    meanStrike += *s.footStrikeAngleDeg;
    ++n;
  }
  EXPECT_NEAR(curve.mean.back() * 180 / 3.14159265358979, meanStrike / double(n), 0.5);
}

TEST(ReportValues, SummaryItemsAndNormativeBand) {
  const FootAnalysis& a = walk();
  const auto items = summaryItems(a.summary, Demographics{45, Sex::Male});
  ASSERT_EQ(items.front().key, "speed_mps");
  EXPECT_DOUBLE_EQ(*items.front().value, a.summary.speed_mps.mean);
  ASSERT_TRUE(items.front().band);
  EXPECT_NEAR(items.front().band->mean, 1.462, 1e-9);  // Bohannon 1997, men in their forties
  EXPECT_FALSE(summaryItems(a.summary, Demographics{85, Sex::Female}).front().band);  // outside 20-79
  // Variability only from 10 strides up.
  GaitSummary few = a.summary;
  few.speed_mps.n = 9;
  EXPECT_FALSE(summaryItems(few, std::nullopt).front().cvPct);
  EXPECT_TRUE(items.front().cvPct);
  EXPECT_EQ(formatValue(1.2649, 2), "1.26");
  EXPECT_EQ(formatValue(std::nullopt, 2), "");
  EXPECT_EQ(formatValue(-0.004, 2), "0.00");
}

TEST(ReportValues, SummaryCsvHasAColumnForEveryCell) {
  const std::string header = summaryCsvHeader();
  nlohmann::ordered_json empty = nlohmann::ordered_json::object();
  const std::string cells = summaryCsvCells(empty);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(cells.begin(), cells.end(), ','));
  EXPECT_EQ(header.substr(0, 36), "strides,strides_found,distance_m,dur");
  EXPECT_NE(header.find("stride_length_m_mean,stride_length_m_sd,stride_length_cv_pct"), std::string::npos);
  EXPECT_EQ(csvText("a \"b\", c"), "\"a \"\"b\"\", c\"");
  // The left / right comparison: each parameter's two means and index, in the analysis JSON's form.
  const nlohmann::ordered_json symmetry = nlohmann::ordered_json::parse(
      R"([{"parameter": "step_time_s", "unit": "s", "left": 0.65, "right": 0.55, "index_pct": 16.7}])");
  const std::string both = summaryCsvCells(empty, symmetry);
  EXPECT_EQ(std::count(both.begin(), both.end(), ','), std::count(header.begin(), header.end(), ','));
  EXPECT_NE(header.find(",step_time_s_left,step_time_s_right,step_time_si_pct,"), std::string::npos);
  EXPECT_NE(both.find(",0.65,0.55,16.7,"), std::string::npos) << both;
  // The values sit under their names: as many cells before them as columns before the names.
  const auto commasBefore = [](const std::string& text, const std::string& what) {
    return std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find(what)), ',');
  };
  EXPECT_EQ(commasBefore(header, ",step_time_s_left"), commasBefore(both, ",0.65"));
}

}  // namespace passo

namespace passo {

// BIDS motion (BIDS 1.9): one column per channel in channels.tsv order, no header; the sidecar's counts.
TEST(BidsMotion, WritesTheThreeFilesOfARecording) {
  auto session = simulateScenario("walk-90", 4);
  auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
  ASSERT_TRUE(si);
  const std::string root = ::testing::TempDir() + "/passo_bids";
  std::filesystem::remove_all(root);
  auto base = writeBidsMotion(root, BidsNames{"01", "2", "walk", "imu", ""}, *si, "walk.csv");
  ASSERT_TRUE(base) << base.error().describe();
  EXPECT_EQ(*base, root + "/sub-01/ses-2/motion/sub-01_ses-2_task-walk_tracksys-imu");
  auto channels = readTextFile(*base + "_channels.tsv");
  ASSERT_TRUE(channels);
  EXPECT_EQ(channels->substr(0, channels->find('\n')), "name\tcomponent\ttype\ttracked_point\tunits\tplacement");
  EXPECT_NE(channels->find("RightFoot_ACC_x\tx\tACCEL\tRightFoot\tm/s^2\tfoot_right"), std::string::npos);
  EXPECT_NE(channels->find("RightFoot_MAG_z\tz\tMAGN\tRightFoot\tuT"), std::string::npos);
  auto tsv = readTextFile(*base + "_motion.tsv");
  ASSERT_TRUE(tsv);
  EXPECT_EQ(static_cast<std::size_t>(std::count(tsv->begin(), tsv->end(), '\n')), si->size());
  const std::string first = tsv->substr(0, tsv->find('\n'));
  EXPECT_EQ(std::count(first.begin(), first.end(), '\t'), 9);  // latency + 3 x 3 channels
  auto json = parseJson(*readTextFile(*base + "_motion.json"), "motion.json");
  ASSERT_TRUE(json);
  EXPECT_EQ((*json)["TaskName"], "walk");
  EXPECT_EQ((*json)["MotionChannelCount"], 10);
  EXPECT_DOUBLE_EQ((*json)["SamplingFrequency"].get<double>(), 200.0);
  EXPECT_TRUE(std::filesystem::exists(root + "/dataset_description.json"));
  EXPECT_FALSE(writeBidsMotion(root, BidsNames{"sub_01", "", "walk", "imu", ""}, *si, "walk.csv"));
  EXPECT_FALSE(
      writeBidsMotion(root, BidsNames{"01", "", "walk", "imu", ""}, session->recording, "walk.csv"));  // raw counts
}

}  // namespace passo

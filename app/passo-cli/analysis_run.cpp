#include "analysis_run.h"

#include <iostream>
#include <sstream>

#include "estimation/calibration.h"
#include "io/analysis_json.h"
#include "io/calibration_json.h"
#include "io/device_clock.h"
#include "io/recording_csv.h"
#include "io/segment_analysis_json.h"
#include "io/stride_csv.h"
#include "io/text_file.h"
#include "io/walk_outcome_json.h"
#include "io/workspace.h"

namespace passo::cli {

Result<Recording> siRecordingFile(const std::string& walk, const std::string& calibration,
                                  const std::string& placementOption, std::string& placement,
                                  const std::string& workspace, AppliedCalibration* applied) {
  if (!placementOption.empty() && !isKnownPlacement(placementOption)) {
    return fail("unknown placement '" + placementOption + "'");
  }
  auto rec = readRecordingCsv(walk);
  if (!rec) return tl::unexpected(rec.error());
  placement = !placementOption.empty() ? placementOption : !rec->placement.empty() ? rec->placement : "foot_right";
  Result<Recording> si = tl::unexpected(Error{});
  if (!calibration.empty()) {
    auto cal = readCalibrationJson(calibration);
    if (!cal) return tl::unexpected(cal.error());
    si = applyCalibration(*rec, *cal);
    if (applied) applied->file = calibration;
  } else if (const std::string device = recordingDevice(*rec); !workspace.empty() && !device.empty()) {
    auto ws = Workspace::open(workspace);
    if (!ws) return tl::unexpected(ws.error());
    auto cal = ws->latestCalibration(device, recordingStarted(*rec));
    if (!cal) return tl::unexpected(cal.error());
    if (cal->has_value()) {
      std::cerr << "passo-cli: " << device << "'s calibration of " << (*cal)->created << '\n';
      if (applied) *applied = {{}, device, (*cal)->created};
    }
    si = cal->has_value() ? applyCalibration(*rec, **cal) : toSi(*rec);
  } else {
    si = toSi(*rec);
  }
  if (!si) return fail(si.error().message, walk);
  return si;
}

Result<void> addThighRecording(const std::string& file, const Recording& shank, ModelOptions& model) {
  std::string placement;
  auto thigh = siRecordingFile(file, "", "", placement);
  if (!thigh) return tl::unexpected(thigh.error());
  if (auto ok = putOnTimeBaseOf(*thigh, shank); !ok) return fail("--thigh: " + ok.error().message, file);
  model.thigh = std::move(*thigh);
  return {};
}

Result<OtherFoot> analyzeOtherFoot(const std::string& file, const std::string& calibration, const Recording& first,
                                   const std::string& firstPlacement, const std::string& workspace,
                                   const FootAnalysisSettings& foot) {
  if (!firstPlacement.starts_with("foot_")) {
    return fail("--other-foot: the recording is of the " + firstPlacement + ": the other foot is compared with a foot");
  }
  const std::string opposite = oppositeFoot(firstPlacement);
  std::string placement;
  auto si = siRecordingFile(file, calibration, opposite, placement, workspace);
  if (!si) return tl::unexpected(si.error());
  if (!si->placement.empty() && si->placement != opposite) {
    return fail(
        "--other-foot: the file is a " + si->placement + " recording; the other foot's (" + opposite + ") is needed",
        file);
  }
  const auto aligned = putOnTimeBaseOf(*si, first);
  auto analysis = analyzeFoot(*si, foot);
  if (!analysis) return fail(analysis.error().message, file);
  OtherFoot other{file, opposite, std::move(*analysis), aligned.has_value()};
  if (!aligned) {
    other.analysis.warnings.push_back("no step time or double support: " + aligned.error().message);
  }
  return other;
}

Result<AnalysisRun> analyzeRecording(const Recording& si, const std::string& placement, const ModelOptions& model,
                                     const std::string& walk, const FootAnalysisSettings& foot) {
  AnalysisRun run;
  run.placement = placement;
  if (placement.starts_with("foot_")) {
    auto analysis = analyzeFoot(si, foot);
    if (!analysis) return fail(analysis.error().message, walk);
    run.foot = std::move(*analysis);
  } else {
    auto analysis = analyzeSegmentPlacement(si, placement, model);
    if (!analysis) return fail("placement " + placement + ": " + analysis.error().message, walk);
    run.segment = std::move(*analysis);
  }
  return run;
}

nlohmann::ordered_json AnalysisRun::json(const std::string& walk) const {
  if (foot) {
    auto j = analysisJson(*foot, walk);
    j["placement"] = placement;
    if (treadmill) {
      j["treadmill"] = {{"belt_speed_kmh", 3.6 * treadmill->beltSpeed_mps},
                        {"belt_speed_mps", treadmill->beltSpeed_mps},
                        {"incline_pct", treadmill->inclinePct},
                        {"strides", treadmill->strides},
                        {"frame", "the belt's: positions and distance are relative to the moving belt"}};
    }
    if (otherFoot) {
      j["other_foot"] = {{"file", otherFoot->file},
                         {"placement", otherFoot->placement},
                         {"summary", summaryJson(otherFoot->analysis.summary)},
                         {"warnings", otherFoot->analysis.warnings}};
      j["symmetry"] = symmetryJson(symmetry());
    }
    if (!protocol.empty()) j["protocol_result"] = protocolResultJson(protocol, progressOf(*foot));
    return j;
  }
  auto j = segmentAnalysisJson(*segment, walk);
  if (!protocol.empty()) j["protocol_result"] = protocolResultJson(protocol, progressOf(*segment));
  return j;
}

void AnalysisRun::setOtherFoot(OtherFoot other) {
  otherFoot = std::move(other);
  if (otherFootOffset() && !timesSteps(symmetry())) {
    otherFoot->analysis.warnings.push_back(
        "no step time or double support: on one clock the two feet do not keep one rhythm (their strides do not "
        "alternate): were they recorded at once, of one walk?");
  }
}

std::vector<SymmetryItem> AnalysisRun::symmetry() const {
  if (segment) return sidedStepSymmetry(*segment);
  if (!foot || !otherFoot) return {};
  return twoFeetSymmetry(placement, foot->summary, foot->strides, otherFoot->analysis.summary,
                         otherFoot->analysis.strides, otherFootOffset());
}

std::optional<double> AnalysisRun::otherFootOffset() const {
  if (!foot || !otherFoot || !otherFoot->onOneTimeBase) return std::nullopt;
  return otherFoot->analysis.start_s - foot->start_s;
}

std::string AnalysisRun::strideCsv() const {
  return foot ? formatStrideCsv(*foot) : formatSegmentStrideCsv(*segment);
}

const std::vector<std::string>& AnalysisRun::warnings() const {
  return foot ? foot->warnings : segment->warnings;
}

std::string AnalysisRun::describe() const {
  std::ostringstream out;
  if (foot) {
    out << foot->summary.stridesFound << " strides (" << foot->summary.strides << " in the summary), "
        << foot->summary.distance_m << " m";
  } else {
    out << segment->summary.stridesFound << " strides (" << segment->summary.strides << " in the summary), "
        << segment->bouts.size() << " walking bouts";
    if (segment->summary.distance_m) out << ", " << *segment->summary.distance_m << " m";
  }
  return out.str();
}

Result<void> writeAnalysisOutputs(const AnalysisRun& run, const std::string& walk, const std::string& jsonOut,
                                  const std::string& csvOut) {
  if (!jsonOut.empty()) {
    auto ok = writeFileAtomically(jsonOut, run.json(walk).dump(2) + "\n");
    if (!ok) return ok;
  }
  if (!csvOut.empty()) {
    auto ok = writeFileAtomically(csvOut, run.strideCsv());
    if (!ok) return ok;
  }
  return {};
}

}  // namespace passo::cli

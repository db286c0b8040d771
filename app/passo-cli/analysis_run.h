#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "estimation/foot_analysis.h"
#include "estimation/gait_symmetry.h"
#include "estimation/placement_analysis.h"
#include "estimation/recording.h"
#include "estimation/segment_analysis.h"
#include "estimation/treadmill.h"

namespace passo::cli {

// The stride-length models' inputs (placement_analysis.h): body measures, personal constant, thigh.
using ModelOptions = SegmentModelInputs;

// The other foot's recording of the same walk (`analyze --other-foot`), analysed as the first foot is.
struct OtherFoot {
  std::string file;
  std::string placement;  // the side the first recording is not
  FootAnalysis analysis;
  // Put on the first recording's time base (io/device_clock.h), so that step time and double support
  // compare the two feet's events; false when the two clocks cannot be aligned (one file has a device
  // clock, the other none): then only the summaries are compared.
  bool onOneTimeBase = false;
};

// A recording's analysis for its placement (siRecordingFile, then analyzeRecording: the one path from a
// file to an analysis that `analyze`, `batch` and `fit-model` share).
struct AnalysisRun {
  std::string placement;                       // as resolved
  std::optional<FootAnalysis> foot;            // foot_left, foot_right
  std::optional<SegmentAnalysis> segment;      // shank_*, thigh_*, waist
  std::optional<TreadmillEstimate> treadmill;  // analyze --treadmill (a foot on a treadmill)
  std::optional<OtherFoot> otherFoot;          // analyze --other-foot: both feet recorded
  std::string protocol;                        // the test protocol (--protocol): its result goes into the JSON

  // The other foot of this foot's walk; on one time base but keeping no one rhythm with this foot (no
  // cycle timed: two walks, or files not recorded at once), its warnings say why there is no step time.
  void setOtherFoot(OtherFoot other);
  // Left / right of a foot and its other foot; empty with one foot.
  [[nodiscard]] std::vector<SymmetryItem> symmetry() const;
  // The other foot's first sample on this recording's clock, from this one's first; none without both feet
  // on one time base.
  [[nodiscard]] std::optional<double> otherFootOffset() const;

  [[nodiscard]] nlohmann::ordered_json json(const std::string& walk) const;
  [[nodiscard]] std::string strideCsv() const;
  [[nodiscard]] const std::vector<std::string>& warnings() const;
  [[nodiscard]] std::string describe() const;  // "12 strides (10 in the summary), 15.2 m"
};

// Reads the same leg's thigh recording (`--thigh`, nominal gains) into the model's inputs, on the shank's
// time base (two devices recorded at once: each file's device clock, io/device_clock.h).
Result<void> addThighRecording(const std::string& file, const Recording& shank, ModelOptions& model);

// The other foot of a foot recording analysed with `foot`'s settings: `file` through its own unit's
// `calibration` file, else the workspace's calibration of that unit, else the nominal gains (one sensor's
// calibration is not the other's). Refused when the first is not a foot, or when `file`'s header names a
// placement other than the opposite foot. `first` is the first foot's recording, whose clock the other's is
// put on.
Result<OtherFoot> analyzeOtherFoot(const std::string& file, const std::string& calibration, const Recording& first,
                                   const std::string& firstPlacement, const std::string& workspace,
                                   const FootAnalysisSettings& foot = {});

// The analysis of a recording already in SI, for a resolved placement (`walk` names it in errors); a foot
// with `foot`'s settings.
Result<AnalysisRun> analyzeRecording(const Recording& si, const std::string& placement, const ModelOptions& model,
                                     const std::string& walk, const FootAnalysisSettings& foot = {});

// Which calibration a recording was read with, for the report: a file, a workspace's calibration of the
// recording's unit, or (all empty) the recording's nominal gains.
struct AppliedCalibration {
  std::string file;
  std::string workspaceDevice, workspaceCreated;  // the unit and the calibration's `created` (ISO 8601)
};

// Reads and converts a recording to SI with its calibration (or the nominal gains); resolves the placement:
// the argument, else the recording's header, else a foot (interfaces.md: never guessed from the file name).
// Without a calibration file, a `workspace` gives the latest calibration it holds for the recording's unit
// (its `# device:`), the one the GUI's wizard stored. `applied`, when given, says which was used.
Result<Recording> siRecordingFile(const std::string& walk, const std::string& calibration, const std::string& placement,
                                  std::string& resolvedPlacement, const std::string& workspace = {},
                                  AppliedCalibration* applied = nullptr);

// Writes the analysis JSON and the stride CSV (either may be empty: not written), each complete or absent.
Result<void> writeAnalysisOutputs(const AnalysisRun& run, const std::string& walk, const std::string& jsonOut,
                                  const std::string& csvOut);

}  // namespace passo::cli

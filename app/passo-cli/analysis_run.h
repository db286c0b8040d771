#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "estimation/foot_analysis.h"
#include "estimation/placement_analysis.h"
#include "estimation/recording.h"
#include "estimation/segment_analysis.h"
#include "estimation/treadmill.h"

namespace passo::cli {

// The stride-length models' inputs (placement_analysis.h): body measures, personal constant, thigh.
using ModelOptions = SegmentModelInputs;

// Reads a recording, applies its calibration (or the nominal gains) and analyses it for its placement:
// the one path from a file to an analysis that `analyze`, `batch` and `fit-model` share. Placement: the
// argument, else the recording's header, else a foot (interfaces.md: never guessed from the file name).
struct AnalysisRun {
  std::string placement;                       // as resolved
  std::optional<FootAnalysis> foot;            // foot_left, foot_right
  std::optional<SegmentAnalysis> segment;      // shank_*, thigh_*, waist
  std::optional<TreadmillEstimate> treadmill;  // analyze --treadmill (a foot on a treadmill)

  [[nodiscard]] nlohmann::ordered_json json(const std::string& walk) const;
  [[nodiscard]] std::string strideCsv() const;
  [[nodiscard]] const std::vector<std::string>& warnings() const;
  [[nodiscard]] std::string describe() const;  // "12 strides (10 in the summary), 15.2 m"
};
Result<AnalysisRun> analyzeRecordingFile(const std::string& walk, const std::string& calibration,
                                         const std::string& placement, const ModelOptions& model = {});

// Reads the same leg's thigh recording (`--thigh`, nominal gains) into the model's inputs, on the shank's
// time base (two devices recorded at once: each file's device clock, io/device_clock.h).
Result<void> addThighRecording(const std::string& file, const Recording& shank, ModelOptions& model);

// The analysis of a recording already in SI, for a resolved placement (`walk` names it in errors); a foot
// with `foot`'s settings.
Result<AnalysisRun> analyzeRecording(const Recording& si, const std::string& placement, const ModelOptions& model,
                                     const std::string& walk, const FootAnalysisSettings& foot = {});

// Reads and converts a recording to SI with its calibration (or the nominal gains); resolves the placement.
// Without a calibration file, a `workspace` gives the latest calibration it holds for the recording's unit
// (its `# device:`), the one the GUI's wizard stored.
Result<Recording> siRecordingFile(const std::string& walk, const std::string& calibration, const std::string& placement,
                                  std::string& resolvedPlacement, const std::string& workspace = {});

// Writes the analysis JSON and the stride CSV (either may be empty: not written), each complete or absent.
Result<void> writeAnalysisOutputs(const AnalysisRun& run, const std::string& walk, const std::string& jsonOut,
                                  const std::string& csvOut);

}  // namespace passo::cli

#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "estimation/foot_analysis.h"

namespace passo {

// The analysis JSON of interfaces.md (`analyze --json`), format "passo-analysis", version 1: input,
// summary, strides, trajectory (at most 50 Hz), quality. Optional values that a stride lacks (a first
// stride's duration) are null, never zero.
nlohmann::ordered_json analysisJson(const FootAnalysis& analysis, const std::string& inputFile);

// The "summary" block of a foot's analysis (also the other foot's, analyze --other-foot).
nlohmann::ordered_json summaryJson(const GaitSummary& summary);

// The "input" block both analyses share: the file, its samples, rate, duration, gaps and repeated
// timestamps.
nlohmann::ordered_json inputJson(const std::string& inputFile, std::size_t samples, double sampleRateHz,
                                 double duration_s, const TimingReport& timing);

// The flags of a stride as words: "partial", "turn", "saturated", "low_quality".
std::vector<std::string> flagNames(const StrideFlags& flags);

}  // namespace passo

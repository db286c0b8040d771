// passo-cli simulate SCENARIO -o PREFIX: PREFIX.csv (raw counts) and PREFIX.truth.json.
#include <iostream>

#include "commands.h"
#include "estimation/calibration.h"
#include "estimation/simulation_scenarios.h"
#include "io/recording_csv.h"
#include "io/simulation_truth_json.h"
#include "io/text_file.h"

namespace passo::cli {

std::string scenarioHelp() {
  std::string text = "Scenario:";
  for (const auto& [name, description] : simulationScenarios()) text += "\n  " + name + ": " + description;
  return text;
}

int simulate(const std::string& scenario, const std::string& prefix, std::uint64_t seed, double rateHz, bool si) {
  auto session = simulateScenario(scenario, seed, rateHz);
  if (!session) return badInput(session.error().describe());
  if (si) {
    // SI units: the raw counts through the unit's true calibration (its errors stay: noise, bias drift).
    const Calibration truth = truthCalibration(session->model, session->site.fieldUt);
    auto converted = applyCalibration(session->recording, truth);
    if (!converted) return badInput(converted.error().describe());
    converted->nominalGain = NominalGain{};
    session->recording = std::move(*converted);
  }
  if (auto ok = writeRecordingCsv(session->recording, prefix + ".csv"); !ok) return badInput(ok.error().describe());
  const std::string truth = simulationTruthJson(*session).dump(2) + "\n";
  if (auto ok = writeFileAtomically(prefix + ".truth.json", truth); !ok) return badInput(ok.error().describe());
  std::cerr << "passo-cli: " << scenario << ": " << session->recording.size() << " samples at " << rateHz << " Hz -> "
            << prefix << ".csv, " << prefix << ".truth.json\n";
  return kExitOk;
}

}  // namespace passo::cli

// passo-cli simulate SCENARIO -o PREFIX: PREFIX.csv (raw counts) and PREFIX.truth.json.
#include <iostream>

#include "commands.h"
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

int simulate(const std::string& scenario, const std::string& prefix, std::uint64_t seed, double rateHz) {
  auto session = simulateScenario(scenario, seed, rateHz);
  if (!session) return badInput(session.error().describe());
  if (auto ok = writeRecordingCsv(session->recording, prefix + ".csv"); !ok) return badInput(ok.error().describe());
  const std::string truth = simulationTruthJson(*session).dump(2) + "\n";
  if (auto ok = writeFileAtomically(prefix + ".truth.json", truth); !ok) return badInput(ok.error().describe());
  std::cerr << "passo-cli: " << scenario << ": " << session->recording.size() << " samples at " << rateHz << " Hz -> "
            << prefix << ".csv, " << prefix << ".truth.json\n";
  return kExitOk;
}

}  // namespace passo::cli

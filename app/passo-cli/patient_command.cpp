// passo-cli patient export --workspace W --patient ID -o PATIENT.json
// passo-cli patient import --workspace W PATIENT.json
// A patient with everything of theirs (record, sessions, raw recordings, analyses, stride-length models)
// from one clinic's workspace to another's (workspace.h). The export is written whole or not at all; an
// import is read whole before anything is written, and refused when the pseudonym is already there.
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "io/text_file.h"
#include "io/workspace.h"

namespace passo::cli {

int patient(const PatientOptions& o) {
  // An export reads a workspace that is there; an import may start a new one.
  if (o.action == "export" && !std::filesystem::exists(o.workspace))
    return badInput(o.workspace + ": no workspace there");
  auto ws = Workspace::open(o.workspace);
  if (!ws) return badInput(ws.error().describe());
  if (o.action == "export") {
    auto found = ws->patientByPseudonym(o.patient);
    if (!found) return badInput(found.error().describe());
    if (!*found) return badInput(ws->path() + ": no patient '" + o.patient + "'");
    auto exported = ws->exportPatient((*found)->id);
    if (!exported) return badInput(exported.error().describe());
    if (auto ok = writeFileAtomically(o.file, exported->dump()); !ok) return badInput(ok.error().describe());
    std::cerr << "passo-cli: " << o.patient << ": " << (*exported)["sessions"].size() << " session(s) -> " << o.file
              << '\n';
    return kExitOk;
  }
  auto text = readTextFile(o.file);
  if (!text) return badInput(text.error().describe());
  nlohmann::ordered_json in;
  try {
    in = nlohmann::ordered_json::parse(*text);
  } catch (const nlohmann::json::parse_error& e) {
    return badInput(o.file + ": not JSON (byte " + std::to_string(e.byte) + ")");
  }
  auto id = ws->importPatient(in);
  if (!id) return badInput(o.file + ": " + id.error().message);
  std::cerr << "passo-cli: " << in.at("patient").value("pseudonym", "") << " imported into " << o.workspace << " ("
            << in.at("sessions").size() << " session(s))\n";
  return kExitOk;
}

}  // namespace passo::cli

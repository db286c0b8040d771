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

namespace {

Result<std::int64_t> patientId(Workspace& ws, const std::string& pseudonym) {
  auto found = ws.findPatients(pseudonym);
  if (!found) return tl::unexpected(found.error());
  for (const Patient& p : *found) {
    if (p.pseudonym == pseudonym) return p.id;
  }
  return fail("no patient '" + pseudonym + "'", ws.path());
}

}  // namespace

int patient(const PatientOptions& o) {
  // An export reads a workspace that is there; an import may start a new one.
  if (o.action == "export" && !std::filesystem::exists(o.workspace))
    return badInput(o.workspace + ": no workspace there");
  auto ws = Workspace::open(o.workspace);
  if (!ws) return badInput(ws.error().describe());
  if (o.action == "export") {
    auto id = patientId(*ws, o.patient);
    if (!id) return badInput(id.error().describe());
    auto exported = ws->exportPatient(*id);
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

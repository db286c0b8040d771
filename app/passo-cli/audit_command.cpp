// passo-cli audit --workspace W -o audit.csv
// The workspace's append-only audit log (what changed, when, by which user of the machine), oldest first,
// as CSV for an auditor: at, user, action, details.
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "io/summary_csv.h"
#include "io/text_file.h"
#include "io/workspace.h"

namespace passo::cli {

int audit(const AuditOptions& o) {
  if (!std::filesystem::exists(o.workspace)) return badInput(o.workspace + ": no workspace there");
  auto ws = Workspace::open(o.workspace);
  if (!ws) return badInput(ws.error().describe());
  auto log = ws->auditLog();
  if (!log) return badInput(log.error().describe());
  std::string csv = "at,user,action,details\n";
  for (const AuditEntry& e : *log) {
    csv += csvText(e.at) + "," + csvText(e.user) + "," + csvText(e.action) + "," + csvText(e.details) + "\n";
  }
  if (auto ok = writeFileAtomically(o.out, csv); !ok) return badInput(ok.error().describe());
  std::cerr << "passo-cli: " << log->size() << " audit entries -> " << o.out << '\n';
  return kExitOk;
}

}  // namespace passo::cli

#pragma once

#include <QTableWidget>

namespace passo {

class Workspace;

// The workspace's append-only audit log (Workspace::auditLog: what changed, when, by which user of the
// machine), read-only, oldest first: what an auditor or a clinician checking a correction reads. Help >
// Audit log… shows it; `passo-cli audit` writes the same as CSV.
class AuditLogView : public QTableWidget {
  Q_OBJECT

 public:
  explicit AuditLogView(QWidget* parent = nullptr);
  // Reads the log again; false with `error` when the workspace cannot be read.
  bool load(Workspace& workspace, QString* error);
};

}  // namespace passo

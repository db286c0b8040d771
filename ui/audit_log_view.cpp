#include "audit_log_view.h"

#include <QHeaderView>

#include "io/workspace.h"

namespace passo {

AuditLogView::AuditLogView(QWidget* parent) : QTableWidget(parent) {
  setColumnCount(4);
  setHorizontalHeaderLabels({tr("When (UTC)"), tr("User"), tr("Action"), tr("Details")});
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  verticalHeader()->setVisible(false);
  horizontalHeader()->setStretchLastSection(true);
}

bool AuditLogView::load(Workspace& workspace, QString* error) {
  auto log = workspace.auditLog();
  if (!log) {
    *error = QString::fromStdString(log.error().describe());
    return false;
  }
  setRowCount(static_cast<int>(log->size()));
  for (std::size_t i = 0; i < log->size(); ++i) {
    const AuditEntry& e = (*log)[i];
    const int row = static_cast<int>(i);
    setItem(row, 0, new QTableWidgetItem(QString::fromStdString(e.at)));
    setItem(row, 1, new QTableWidgetItem(QString::fromStdString(e.user)));
    setItem(row, 2, new QTableWidgetItem(QString::fromStdString(e.action)));
    setItem(row, 3, new QTableWidgetItem(QString::fromStdString(e.details)));
  }
  resizeColumnsToContents();
  if (rowCount() > 0) scrollToBottom();  // the newest last
  return true;
}

}  // namespace passo

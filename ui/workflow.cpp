#include "workflow.h"

#include <QCoreApplication>

namespace passo {

QString workflowStepTitle(WorkflowStep step) {
  switch (step) {
    case WorkflowStep::PatientSession: return QCoreApplication::translate("Workflow", "Patient && session");
    case WorkflowStep::Calibration: return QCoreApplication::translate("Workflow", "Calibration");
    case WorkflowStep::Recording: return QCoreApplication::translate("Workflow", "Recording");
    case WorkflowStep::Review: return QCoreApplication::translate("Workflow", "Review");
    case WorkflowStep::Report: return QCoreApplication::translate("Workflow", "Report");
  }
  return {};
}

}  // namespace passo

#pragma once

#include <QWidget>

#include "workflow.h"

namespace passo {

// The page of a workflow step that is not built yet: its heading and what the step will do, so the
// clinician sees the whole path from the first day.
class StepIntroPage : public QWidget {
  Q_OBJECT

 public:
  StepIntroPage(WorkflowStep step, const QString& explanation, QWidget* parent = nullptr);
};

}  // namespace passo

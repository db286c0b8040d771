#include "step_intro_page.h"

#include <QLabel>
#include <QVBoxLayout>

namespace passo {

StepIntroPage::StepIntroPage(WorkflowStep step, const QString& explanation, QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* heading = new QLabel(workflowStepTitle(step).replace(QStringLiteral("&&"), QStringLiteral("&")));
  QFont font = heading->font();
  font.setPointSizeF(font.pointSizeF() * 1.6);
  font.setBold(true);
  heading->setFont(font);
  auto* text = new QLabel(explanation);
  text->setWordWrap(true);
  layout->addWidget(heading);
  layout->addWidget(text);
  layout->addStretch();
}

}  // namespace passo

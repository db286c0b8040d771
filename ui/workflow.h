#pragma once

#include <QString>

#include <array>

namespace passo {

// The clinician's guided workflow, in the order the left-hand list shows it.
enum class WorkflowStep { PatientSession, Calibration, Recording, Review, Report };

inline constexpr std::array kWorkflowSteps{WorkflowStep::PatientSession, WorkflowStep::Calibration,
                                           WorkflowStep::Recording, WorkflowStep::Review, WorkflowStep::Report};

// Translated, for the list and the page headings.
QString workflowStepTitle(WorkflowStep step);

}  // namespace passo

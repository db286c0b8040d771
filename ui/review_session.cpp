#include "review_session.h"

#include <QUndoCommand>

#include "io/workspace.h"

namespace passo {

namespace {

// One correction: the corrections before and after it; undo and redo swap them.
class CorrectionCommand : public QUndoCommand {
 public:
  CorrectionCommand(ReviewSession* session, AnalysisCorrections before, AnalysisCorrections after, const QString& text)
      : QUndoCommand(text), m_session(session), m_before(std::move(before)), m_after(std::move(after)) {}

  void redo() override { m_session->applyCorrections(m_after, QStringLiteral("correction: ") + text(), nullptr); }
  void undo() override { m_session->applyCorrections(m_before, QStringLiteral("undo: ") + text(), nullptr); }

 private:
  ReviewSession* m_session;
  AnalysisCorrections m_before;
  AnalysisCorrections m_after;
};

}  // namespace

ReviewSession::ReviewSession(QObject* parent) : QObject(parent), m_current(std::make_shared<const FootAnalysis>()) {}

void ReviewSession::setAnalysis(FootAnalysis automatic, const QString& recording) {
  m_undo.clear();
  m_corrections = {};
  m_automatic = std::make_shared<const FootAnalysis>(std::move(automatic));
  m_current = m_automatic;
  m_recording = recording;
  emit analysisChanged();
}

void ReviewSession::clear() {
  m_undo.clear();
  m_corrections = {};
  m_automatic.reset();
  m_current = std::make_shared<const FootAnalysis>();
  m_recording.clear();
  emit analysisChanged();
}

bool ReviewSession::applyCorrections(const AnalysisCorrections& corrections, const QString& auditAction,
                                     QString* error) {
  if (!replaceCorrections(corrections, error)) return false;
  if (m_workspace) {
    (void)m_workspace->audit(auditAction.toStdString(), m_recording.toStdString());
  }
  emit analysisChanged();
  return true;
}

bool ReviewSession::restoreCorrections(const AnalysisCorrections& corrections, QString* error) {
  if (!replaceCorrections(corrections, error)) return false;
  emit analysisChanged();
  return true;
}

bool ReviewSession::replaceCorrections(const AnalysisCorrections& corrections, QString* error) {
  if (!m_automatic) return false;
  auto corrected = passo::applyCorrections(*m_automatic, corrections);
  if (!corrected) {
    if (error) *error = QString::fromStdString(corrected.error().message);
    return false;
  }
  m_corrections = corrections;
  m_current = corrections.empty() ? m_automatic : std::make_shared<const FootAnalysis>(std::move(*corrected));
  return true;
}

bool ReviewSession::moveEvent(std::size_t stride, GaitEvent event, double time_s, QString* error) {
  AnalysisCorrections after = m_corrections;
  after.moves.push_back({stride, event, time_s});
  // Checked before it becomes a command, so that a refused move leaves nothing to undo.
  if (!m_automatic) return false;
  if (auto trial = passo::applyCorrections(*m_automatic, after); !trial) {
    if (error) *error = QString::fromStdString(trial.error().message);
    return false;
  }
  const QString what = event == GaitEvent::HeelStrike ? tr("move heel strike of stride %1 to %2 s")
                                                      : tr("move toe-off of stride %1 to %2 s");
  m_undo.push(new CorrectionCommand(this, m_corrections, after, what.arg(stride + 1).arg(time_s, 0, 'f', 3)));
  return true;
}

void ReviewSession::setExcluded(std::size_t stride, bool excluded) {
  if (!m_automatic || stride >= m_current->strides.size()) return;
  if (m_corrections.excludedStrides.contains(stride) == excluded) return;
  AnalysisCorrections after = m_corrections;
  if (excluded) {
    after.excludedStrides.insert(stride);
  } else {
    after.excludedStrides.erase(stride);
  }
  const QString what = excluded ? tr("exclude stride %1") : tr("include stride %1");
  m_undo.push(new CorrectionCommand(this, m_corrections, after, what.arg(stride + 1)));
}

}  // namespace passo

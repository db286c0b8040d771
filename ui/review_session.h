#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <memory>
#include <optional>

#include "estimation/analysis_corrections.h"
#include "estimation/foot_analysis.h"

namespace passo {

class Workspace;

// The analysis under review: the automatic result, the clinician's corrections on top of it (each an
// undo command on `undoStack()`), and the corrected result every view shows. Corrections go into the
// workspace's audit log when one is attached.
class ReviewSession : public QObject {
  Q_OBJECT

 public:
  explicit ReviewSession(QObject* parent = nullptr);

  void setAnalysis(FootAnalysis automatic, const QString& recording);
  void clear();
  [[nodiscard]] bool hasAnalysis() const { return m_automatic != nullptr; }
  [[nodiscard]] const FootAnalysis& analysis() const { return *m_current; }
  // The same, shared: it outlives a correction or another walk (a report written on another thread holds it).
  [[nodiscard]] std::shared_ptr<const FootAnalysis> sharedAnalysis() const { return m_current; }
  [[nodiscard]] const AnalysisCorrections& corrections() const { return m_corrections; }
  [[nodiscard]] QString recording() const { return m_recording; }
  [[nodiscard]] QUndoStack* undoStack() { return &m_undo; }

  // Each pushes an undo command; a move outside the event's swing is refused with `error` set.
  bool moveEvent(std::size_t stride, GaitEvent event, double time_s, QString* error = nullptr);
  void setExcluded(std::size_t stride, bool excluded);

  // The audit log of this workspace receives every correction, done and undone (may be null).
  void setWorkspace(Workspace* workspace) { m_workspace = workspace; }

  // Used by the undo commands: replaces the corrections and recomputes.
  bool applyCorrections(const AnalysisCorrections& corrections, const QString& auditAction, QString* error);
  // The corrections made to this recording before another was shown (the other foot's): applied again,
  // neither audited again nor undoable.
  bool restoreCorrections(const AnalysisCorrections& corrections, QString* error = nullptr);

 signals:
  void analysisChanged();

 private:
  bool replaceCorrections(const AnalysisCorrections& corrections, QString* error);

  // Shared, not copied: without corrections the current analysis is the automatic one (an hour's
  // analysis is a hundred megabytes).
  std::shared_ptr<const FootAnalysis> m_automatic;
  std::shared_ptr<const FootAnalysis> m_current;
  AnalysisCorrections m_corrections;
  QString m_recording;
  QUndoStack m_undo;
  Workspace* m_workspace = nullptr;
};

}  // namespace passo

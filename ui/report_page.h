#pragma once

#include <QTemporaryDir>
#include <QWidget>

#include <cstdint>

class QLabel;
class QLineEdit;
class QPdfDocument;
class QPdfView;
class QPlainTextEdit;
class QPushButton;
class QThread;
class QTimer;

namespace passo {

class ReviewPage;

// The workflow's last step: the report of the walk open in Review. The clinician's name and interpretation
// go into the PDF (the header's "Clinician" line, the interpretation box); the PDF and the stride CSV are
// written from here as from Review's buttons. The name is kept for the next report (AppSettings); the
// interpretation of a session's walk is kept with the session in the workspace (when the report is saved,
// when the step is left, when another walk is opened), and comes back when the walk is reviewed again.
// Beside them, the PDF itself: the report written as Save would write it, rendered, so the clinician reads
// what will be signed before saving it (rewritten when the step is entered, a walk is opened, and a moment
// after the name or the interpretation stops changing).
class ReportPage : public QWidget {
  Q_OBJECT

 public:
  explicit ReportPage(ReviewPage* review, QWidget* parent = nullptr);
  ~ReportPage() override;  // waits for a preview being written

  // What is open in Review: the page says which walk the report is of, or why there is none.
  void refresh();
  void setClinician(const QString& name);
  void setInterpretation(const QString& text);
  [[nodiscard]] QString subjectText() const;
  [[nodiscard]] QString interpretation() const;
  [[nodiscard]] QString keptText() const;
  // The interpretation into the workspace, if it belongs to a session's walk and changed since it was kept.
  void keepInterpretation();
  [[nodiscard]] QPushButton* pdfButton() const { return m_pdf; }
  [[nodiscard]] QPushButton* csvButton() const { return m_csv; }
  // The preview: rewritten now if the page is shown, else when it is next shown. Written on a thread of its
  // own (an hour's walk takes half a second), then shown; a change while it is written writes it again.
  void updatePreview();
  [[nodiscard]] bool previewPending() const { return m_writing != nullptr; }
  [[nodiscard]] QPdfDocument* preview() const { return m_document; }
  [[nodiscard]] QPdfView* previewView() const { return m_preview; }
  [[nodiscard]] QString previewStatus() const;

 protected:
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

 private:
  void passNotes();
  void loadInterpretation();
  void clearPreview(const QString& why);
  bool showWrittenPreview(const QString& path, const QString& error);  // whether it is on screen now

  ReviewPage* m_review;
  QLabel* m_subject = nullptr;
  QLineEdit* m_clinician = nullptr;
  QPlainTextEdit* m_interpretation = nullptr;
  QLabel* m_kept = nullptr;                  // where the interpretation is kept, or why it is not
  std::int64_t m_interpretationSession = 0;  // the session the interpretation is of (0: none)
  QString m_keptInterpretation;              // as the workspace has it
  QPushButton* m_pdf = nullptr;
  QPushButton* m_csv = nullptr;
  QTemporaryDir m_previewDir;  // the preview's PDF, gone with the page
  QPdfDocument* m_document = nullptr;
  QPdfView* m_preview = nullptr;
  QLabel* m_previewStatus = nullptr;
  QTimer* m_previewTimer = nullptr;  // the preview a moment after typing stops
  bool m_previewStale = true;        // changed while the page was hidden
  QThread* m_writing = nullptr;      // the preview being written
  bool m_writeAgain = false;         // changed while it was written
  int m_shownFile = 1;               // of the preview's two files, the one on screen; the other is written
};

}  // namespace passo

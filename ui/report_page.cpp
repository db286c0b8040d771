#include "report_page.h"

#include <QComboBox>
#include <QDateTime>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPdfDocument>
#include <QPdfPageNavigator>
#include <QPdfView>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include <memory>

#include "app_settings.h"
#include "io/workspace.h"
#include "report_labels.h"
#include "review_page.h"
#include "workflow.h"

namespace passo {

ReportPage::ReportPage(ReviewPage* review, QWidget* parent) : QWidget(parent), m_review(review) {
  auto* heading = new QLabel(workflowStepTitle(WorkflowStep::Report));
  QFont big = heading->font();
  big.setPointSizeF(big.pointSizeF() * 1.6);
  big.setBold(true);
  heading->setFont(big);
  m_subject = new QLabel;
  m_subject->setWordWrap(true);
  m_clinician = new QLineEdit(AppSettings::clinician());
  m_clinician->setPlaceholderText(tr("e.g. Dr A. Rossi"));
  m_interpretation = new QPlainTextEdit;
  m_interpretation->setPlaceholderText(
      tr("Printed in the report's interpretation box. Left empty, the box is there to be written by hand."));
  m_interpretation->setMinimumHeight(120);
  m_kept = new QLabel;
  m_kept->setWordWrap(true);
  auto* form = new QFormLayout;
  form->addRow(tr("Clinician"), m_clinician);
  form->addRow(tr("Clinical interpretation"), m_interpretation);
  form->addRow(QString(), m_kept);
  // Large buttons, as on the Recording page: the step's two actions.
  m_pdf = new QPushButton(tr("Save the report (PDF)…"));
  m_csv = new QPushButton(tr("Export the strides (CSV)…"));
  for (QPushButton* b : {m_pdf, m_csv}) b->setMinimumHeight(44);
  connect(m_pdf, &QPushButton::clicked, m_review, &ReviewPage::chooseAndExportPdf);
  connect(m_pdf, &QPushButton::clicked, this, &ReportPage::keepInterpretation);
  connect(m_csv, &QPushButton::clicked, m_review, &ReviewPage::chooseAndExportCsv);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_pdf);
  buttons->addWidget(m_csv);
  auto* notes = new QVBoxLayout;
  notes->addWidget(heading);
  notes->addWidget(m_subject);
  notes->addLayout(form);
  notes->addLayout(buttons);
  notes->addStretch();
  auto* notesPanel = new QWidget;
  notesPanel->setLayout(notes);
  notesPanel->setMaximumWidth(560);

  m_document = new QPdfDocument(this);
  m_preview = new QPdfView;
  m_preview->setDocument(m_document);
  m_preview->setPageMode(QPdfView::PageMode::MultiPage);
  m_preview->setZoomMode(QPdfView::ZoomMode::FitToWidth);
  m_preview->setPageSpacing(12);
  m_previewStatus = new QLabel;
  m_previewStatus->setWordWrap(true);
  auto* zoom = new QComboBox;
  zoom->addItem(tr("Page width"), QVariant::fromValue(QPdfView::ZoomMode::FitToWidth));
  zoom->addItem(tr("Whole page"), QVariant::fromValue(QPdfView::ZoomMode::FitInView));
  connect(zoom, &QComboBox::currentIndexChanged, this,
          [this, zoom] { m_preview->setZoomMode(zoom->currentData().value<QPdfView::ZoomMode>()); });
  auto* previewBar = new QHBoxLayout;
  previewBar->addWidget(m_previewStatus, 1);
  previewBar->addWidget(zoom);
  auto* previewColumn = new QVBoxLayout;
  previewColumn->addLayout(previewBar);
  previewColumn->addWidget(m_preview, 1);
  m_previewTimer = new QTimer(this);
  m_previewTimer->setSingleShot(true);
  m_previewTimer->setInterval(800);
  connect(m_previewTimer, &QTimer::timeout, this, &ReportPage::updatePreview);

  auto* layout = new QHBoxLayout(this);
  layout->addWidget(notesPanel);
  layout->addLayout(previewColumn, 1);

  connect(m_clinician, &QLineEdit::textChanged, this, [this] { passNotes(); });
  connect(m_clinician, &QLineEdit::editingFinished, this, [this] { AppSettings::setClinician(m_clinician->text()); });
  connect(m_interpretation, &QPlainTextEdit::textChanged, this, [this] { passNotes(); });
  connect(m_review, &ReviewPage::recordingOpened, this, [this] {
    keepInterpretation();  // the walk's before this one's
    loadInterpretation();  // another walk: its own interpretation
    refresh();
    updatePreview();  // now if the step is shown, else when it is
  });
  passNotes();
  refresh();
}

void ReportPage::refresh() {
  const bool ready = m_review->hasReport();
  m_pdf->setEnabled(ready);
  m_csv->setEnabled(ready);
  if (!ready) {
    m_subject->setText(tr("No walk to report yet: record one, or open a recording, and review it."));
    clearPreview(tr("The report's pages show here once a walk is reviewed."));
    return;
  }
  const ReportContext& c = m_review->reportContext();
  QStringList about;
  about << (c.patientId.isEmpty() ? tr("no patient") : tr("patient %1").arg(c.patientId));
  if (!c.protocol.isEmpty()) about << ReportLabels::protocol(c.protocol.toStdString());
  if (!c.sessionDate.isEmpty()) about << c.sessionDate;
  m_subject->setText(tr("The report of %1 (%2), as reviewed: the corrections made in Review are in it.")
                         .arg(QFileInfo(c.recordingFile).fileName(), about.join(QStringLiteral(", "))));
}

void ReportPage::setClinician(const QString& name) {
  m_clinician->setText(name);
  AppSettings::setClinician(name);
}

void ReportPage::setInterpretation(const QString& text) {
  m_interpretation->setPlainText(text);
}

QString ReportPage::subjectText() const {
  return m_subject->text();
}

QString ReportPage::interpretation() const {
  return m_interpretation->toPlainText();
}

QString ReportPage::keptText() const {
  return m_kept->text();
}

void ReportPage::loadInterpretation() {
  m_interpretationSession = m_review->openSessionId();
  m_keptInterpretation.clear();
  m_kept->clear();
  if (m_interpretationSession > 0) {
    auto written = m_review->workspace()->interpretationsOf(m_interpretationSession);
    if (!written) {
      m_kept->setText(tr("The session's interpretation could not be read: %1")
                          .arg(QString::fromStdString(written.error().describe())));
    } else if (!written->empty()) {
      m_keptInterpretation = QString::fromStdString(written->back().text);
      const QString iso = QString::fromStdString(written->back().written);
      const QDateTime when = QDateTime::fromString(iso, Qt::ISODate);
      m_kept->setText(tr("Kept with the session, written %1.")
                          .arg(when.isValid() ? when.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")) : iso));
    }
  } else if (m_review->hasReport()) {
    m_kept->setText(tr("This walk is no session of the workspace: its interpretation is in its PDF only."));
  }
  m_interpretation->setPlainText(m_keptInterpretation);
}

void ReportPage::keepInterpretation() {
  const QString text = m_interpretation->toPlainText().trimmed();
  if (m_interpretationSession <= 0 || !m_review->workspace() || text == m_keptInterpretation) return;
  const Interpretation interpretation{
      m_interpretationSession, m_clinician->text().trimmed().toStdString(), text.toStdString(), {}};
  if (auto ok = m_review->workspace()->storeInterpretation(interpretation); !ok) {
    m_kept->setText(
        tr("The interpretation was not kept in the workspace: %1").arg(QString::fromStdString(ok.error().describe())));
    return;
  }
  m_keptInterpretation = text;
  m_kept->setText(tr("Kept with the session."));
}

ReportPage::~ReportPage() {
  if (!m_writing) return;
  m_writing->wait();  // it writes into m_previewDir
  delete m_writing;
}

void ReportPage::updatePreview() {
  m_previewTimer->stop();
  if (!isVisible()) {
    m_previewStale = true;  // written when the step is entered: no PDF for a page nobody sees
    return;
  }
  m_previewStale = false;
  if (!m_review->hasReport()) return;  // refresh() says why
  if (!m_previewDir.isValid()) {
    clearPreview(tr("No preview: no temporary folder (%1).").arg(m_previewDir.errorString()));
    return;
  }
  if (m_writing) {
    m_writeAgain = true;  // once this one is written
    return;
  }
  // Into the file not on screen: the page being read stays in view while the next is written.
  const int file = 1 - m_shownFile;
  const QString path = m_previewDir.filePath(QStringLiteral("report-preview-%1.pdf").arg(file));
  auto error = std::make_shared<QString>();
  m_writing = QThread::create([write = m_review->reportWriter(), path, error] { *error = write(path); });
  connect(m_writing, &QThread::finished, this, [this, file, path, error] {
    m_writing->deleteLater();
    m_writing = nullptr;
    if (m_writeAgain) {  // already out of date: write the newer one instead
      m_writeAgain = false;
      updatePreview();
      return;
    }
    if (m_review->hasReport() && showWrittenPreview(path, *error)) m_shownFile = file;  // else closed meanwhile
  });
  if (m_document->pageCount() == 0) m_previewStatus->setText(tr("Writing the report's pages..."));
  m_writing->start();
}

bool ReportPage::showWrittenPreview(const QString& path, const QString& error) {
  if (!error.isEmpty()) {
    clearPreview(tr("No preview: the report could not be written: %1").arg(error));
    return false;
  }
  const int page = m_preview->pageNavigator()->currentPage();
  if (m_document->load(path) != QPdfDocument::Error::None) {
    clearPreview(tr("No preview: the report's PDF could not be read back."));
    return false;
  }
  if (page > 0 && page < m_document->pageCount()) m_preview->pageNavigator()->jump(page, {});
  m_previewStatus->setText(tr("The report as it will be saved: %n page(s).", nullptr, m_document->pageCount()));
  return true;
}

QString ReportPage::previewStatus() const {
  return m_previewStatus->text();
}

void ReportPage::clearPreview(const QString& why) {
  m_document->close();
  m_previewStatus->setText(why);
}

void ReportPage::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  refresh();
  if (m_previewStale) updatePreview();
}

void ReportPage::hideEvent(QHideEvent* event) {
  keepInterpretation();  // the step left: what was written stays
  QWidget::hideEvent(event);
}

void ReportPage::passNotes() {
  m_review->setReportNotes(m_clinician->text().trimmed(), m_interpretation->toPlainText().trimmed());
  m_previewStale = true;
  m_previewTimer->start();  // restarted by each key: written once the typing pauses
}

}  // namespace passo

#pragma once

#include <QString>
#include <QWidget>

class QLabel;

namespace passo {

class PathView;
class SignalChart;

// Review: the recording's signals and its 3D foot path. The computing is the core's (analyzeFoot);
// this page only shows the answer.
class ReviewPage : public QWidget {
  Q_OBJECT

 public:
  explicit ReviewPage(QWidget* parent = nullptr);

  // Reads, converts and analyses a recording; on failure returns false and sets `error` to one line.
  bool openRecording(const QString& path, QString* error);

  [[nodiscard]] SignalChart* gyroChart() const { return m_gyroChart; }
  [[nodiscard]] SignalChart* accChart() const { return m_accChart; }
  [[nodiscard]] PathView* pathView() const { return m_pathView; }
  [[nodiscard]] QString summaryText() const;

 signals:
  void recordingOpened(const QString& path);

 private:
  QLabel* m_summary = nullptr;
  SignalChart* m_gyroChart = nullptr;
  SignalChart* m_accChart = nullptr;
  PathView* m_pathView = nullptr;
};

}  // namespace passo

// Opening one hour of walking (200 Hz, 720 k samples) in Review: reading the CSV, the foot analysis, and
// every view (charts, stride table, 3D path data). Qt offscreen; issue 7 asks under 2 s. The file is what
// a device session is: raw counts, 30 bytes a sample. And the report of that hour, as the Report step's
// preview writes it, and what of that the GUI thread waits for.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QPdfDocument>
#include <QTemporaryDir>

#include <cmath>

#include "estimation/simulation_scenarios.h"
#include "io/recording_csv.h"
#include "peak_memory.h"
#include "report_page.h"
#include "review_page.h"
#include "review_session.h"

namespace {

QString hourOfWalkingCsv(const QTemporaryDir& dir) {
  const passo::WalkTruth walk = passo::simulateWalk(passo::straightWalkSpec(100, 3000), 200, 9.81);
  // As a device records it: raw 16-bit counts with the datasheet's gains (interfaces.md's example).
  passo::Recording r;
  r.accUnit = passo::Unit::Raw;
  r.gyrUnit = passo::Unit::Raw;
  r.nominalGain.acc = 400;    // counts per m/s^2
  r.nominalGain.gyr = 938.7;  // counts per rad/s
  for (const passo::MotionSample& m : walk.motion) {
    r.time_s.push_back(std::round(m.time_s * 1e5) / 1e5);
    r.acc.push_back((m.specificForce_mps2 * 400).array().round().matrix());
    r.gyr.push_back((m.angularRate_radps * 938.7).array().round().matrix());
  }
  r.headerSampleRateHz = 200;
  r.placement = "foot_right";
  const QString path = dir.filePath(QStringLiteral("hour.csv"));
  (void)passo::writeRecordingCsv(r, path.toStdString());
  return path;
}

void BM_ReviewOpenOneHour(benchmark::State& state) {
  QTemporaryDir dir;
  const QString path = hourOfWalkingCsv(dir);
  passo::ReviewPage page;
  passo::bench::resetPeakMemory();  // not the simulated hour's truth, written to the file above
  for (auto _ : state) {
    QString error;
    if (!page.openRecording(path, &error)) state.SkipWithError(error.toStdString().c_str());
  }
  state.counters["strides"] = static_cast<double>(page.session()->analysis().strides.size());
  state.counters["peak_rss_MB"] = passo::bench::peakMemoryMb();
}
BENCHMARK(BM_ReviewOpenOneHour)->Unit(benchmark::kMillisecond)->Iterations(5);

// The Report step's preview of that hour: the PDF written as Save writes it (what a clinician waits for
// after the typing stops; rendering the pages is Qt PDF's, page by page as they come into view).
void BM_ReportPdfOneHour(benchmark::State& state) {
  QTemporaryDir dir;
  const QString path = hourOfWalkingCsv(dir);
  passo::ReviewPage page;
  QString error;
  if (!page.openRecording(path, &error)) state.SkipWithError(error.toStdString().c_str());
  page.setReportNotes(QStringLiteral("Dr A. Rossi"), QStringLiteral("An hour of walking."));
  const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
  for (auto _ : state) {
    if (!page.exportPdf(pdf, &error)) state.SkipWithError(error.toStdString().c_str());
  }
  state.counters["pdf_kB"] = static_cast<double>(QFileInfo(pdf).size()) / 1024;
}
BENCHMARK(BM_ReportPdfOneHour)->Unit(benchmark::kMillisecond)->Iterations(3);

// What of that the GUI thread does when the preview is rewritten: the report's inputs taken (the writer's
// copies), the write started on its own thread; the rest is the writer's. Real time: the write runs beside.
void BM_ReportPreviewOnTheGuiThreadOneHour(benchmark::State& state) {
  QTemporaryDir dir;
  const QString path = hourOfWalkingCsv(dir);
  passo::ReviewPage review;
  QString error;
  if (!review.openRecording(path, &error)) state.SkipWithError(error.toStdString().c_str());
  passo::ReportPage report(&review);
  report.show();
  QElapsedTimer writing;
  double writtenMs = 0;
  for (auto _ : state) {
    report.updatePreview();
    state.PauseTiming();
    writing.start();
    while (report.previewPending()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
    writtenMs += static_cast<double>(writing.elapsed());
    state.ResumeTiming();
  }
  state.counters["then_written_ms"] = writtenMs / static_cast<double>(state.iterations());
  state.counters["pages"] = report.preview()->pageCount();
}
BENCHMARK(BM_ReportPreviewOnTheGuiThreadOneHour)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

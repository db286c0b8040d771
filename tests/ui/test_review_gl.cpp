// OpenGL tests: the Review page on the demo walk, under a real X server (xvfb-run, QT_QPA_PLATFORM=xcb).
// Without a display they exit 77, which ctest counts as skipped.
#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QPdfDocument>
#include <QPdfView>
#include <QPushButton>
#include <QRegularExpression>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QTest>
#include <QTranslator>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <set>

#include "main_window.h"
#include "path_view.h"
#include "report_page.h"
#include "review_page.h"
#include "signal_chart.h"
#include "squeezed_text.h"
#include "vtk_view.h"

using namespace passo;

namespace {

// Distinct colours in an image, sampled on a grid: a blank or single-colour frame has one or two.
int distinctColours(const QImage& image) {
  std::set<QRgb> colours;
  for (int y = 0; y < image.height(); y += 4) {
    for (int x = 0; x < image.width(); x += 4) colours.insert(image.pixel(x, y));
  }
  return static_cast<int>(colours.size());
}

}  // namespace

class ReviewGlTest : public QObject {
  Q_OBJECT

 private slots:
  // Every workflow page in every language, with the window at its smallest: that fits a laptop's screen,
  // and each visible button, one-line label and workflow step is as wide as its text needs (Italian and
  // German run longer than English; Review's buttons in one row had needed 1300-1600 px, the Recording
  // page 830 px of height). The pages are saved for a look (build/screenshots/pages_<language>_<step>.png).
  void everyPageFitsItsTextInEveryLanguage() {
    for (const QString& code : {QStringLiteral("en"), QStringLiteral("it"), QStringLiteral("de")}) {
      QTranslator translator;
      if (code != QStringLiteral("en")) {
        QVERIFY(translator.load(QStringLiteral(":/i18n/passo_%1.qm").arg(code)));
        QCoreApplication::installTranslator(&translator);
      }
      {
        MainWindow window;
        // At its smallest: what a laptop's 1366 x 768 screen (less a task bar) must hold, in any language.
        window.resize(400, 300);
        window.show();
        QCoreApplication::processEvents();
        QVERIFY2(window.width() <= 1366 && window.height() <= 720,
                 qPrintable(QStringLiteral("%1: the window is at least %2 x %3 px")
                                .arg(code)
                                .arg(window.width())
                                .arg(window.height())));
        QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));
        for (int step = 0; step < window.workflowList()->count(); ++step) {
          window.showStep(step);
          QCoreApplication::processEvents();
          QWidget* page = window.findChild<QStackedWidget*>()->currentWidget();
          QStringList squeezed;
          const QListWidget* steps = window.workflowList();
          if (steps->width() < steps->sizeHintForColumn(0) + 2 * steps->frameWidth())
            squeezed
                << QStringLiteral("the workflow list %1 < %2 px").arg(steps->width()).arg(steps->sizeHintForColumn(0));
          squeezed << test::squeezedText(page);
          // A placement is shown by its name ("right foot"), never by the key the files keep.
          static const QRegularExpression key(QStringLiteral("\\b(foot|shank|thigh)_(left|right)\\b"));
          for (QLabel* label : page->findChildren<QLabel*>()) {
            if (label->isVisibleTo(page) && label->text().contains(key))
              squeezed << QStringLiteral("label '%1' shows a placement's key").arg(label->text().left(60));
          }
          QVERIFY(window.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/pages_%1_%2.png").arg(code).arg(step)));
          QVERIFY2(squeezed.isEmpty(), qPrintable(code + QStringLiteral(" step ") + QString::number(step) +
                                                  QStringLiteral(": ") + squeezed.join(QStringLiteral("; "))));
        }
      }
      QCoreApplication::removeTranslator(&translator);
    }
  }

  void demoShowsChartAndThreeDPath() {
    MainWindow window;
    window.resize(1500, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QString demo = QStringLiteral(PASSO_RESOURCES_DIR) + QStringLiteral("/demo/xio_short_walk.csv");
    QVERIFY(window.openRecording(demo));
    QCOMPARE(window.currentStep(), 3);  // Review

    ReviewPage* review = window.reviewPage();
    QVERIFY(review->gyroChart()->seriesPointCount() > 1000);
    QCOMPARE(review->pathView()->sourcePointCount(), std::size_t{16539});
    QVERIFY(review->pathView()->pathPointCount() > 2000);  // standing still merged into one point
    QCOMPARE(review->pathView()->gridSpacingM(), 1.0);
    const auto titles = review->findChildren<QLabel*>();
    QVERIFY(std::any_of(titles.begin(), titles.end(), [](const QLabel* l) {
      return l->text() == QStringLiteral("3D path (colour: speed; grid 1 m)");
    }));
    QVERIFY(review->summaryText().contains(QStringLiteral("xio_short_walk.csv")));
    // Its 16 holes are a few lost samples each (integrated across), not gaps.
    QVERIFY2(review->summaryText().contains(QStringLiteral("205 repeated timestamps, 0 gaps, 16 short holes")),
             qPrintable(review->summaryText()));
    QTest::qWait(500);

    // The 3D view's own framebuffer: a real render has the path, grid and background in many shades.
    const QImage frame = review->pathView()->grabFramebuffer();
    QVERIFY(!frame.isNull());
    const int colours = distinctColours(frame);
    QVERIFY2(colours > 20, qPrintable(QStringLiteral("only %1 colours in the 3D view").arg(colours)));
    // The speed scale in its corner: the slow end of the colours, pure blue, which the walk's path (slow
    // only for a moment at each foot-flat) hardly shows (3 pixels without the scale).
    int blue = 0;
    for (int y = 0; y < frame.height(); ++y) {
      for (int x = 0; x < frame.width(); ++x) {
        const QColor c = frame.pixelColor(x, y);
        blue += c.blue() > 180 && c.red() < 60 && c.green() < 60;
      }
    }
    QVERIFY2(blue > 100, qPrintable(QStringLiteral("%1 blue pixels: no speed scale?").arg(blue)));

    QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));
    QVERIFY(window.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_demo.png")));
    QVERIFY(frame.save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_demo_3d.png")));
    // The Report step then reports that walk.
    window.showStep(4);
    QCoreApplication::processEvents();
    QVERIFY(window.reportPage()->pdfButton()->isEnabled());
    QVERIFY2(window.reportPage()->subjectText().contains(QStringLiteral("xio_short_walk.csv")),
             qPrintable(window.reportPage()->subjectText()));
    // Its PDF has the 3D view as Review was left (grabbed as Review hid), not the top view drawn without one.
    QVERIFY2(distinctColours(window.reviewPage()->pathViewAsLeft()) > 20,
             qPrintable(QString::number(distinctColours(window.reviewPage()->pathViewAsLeft()))));
    // Beside the notes, the PDF's pages as Save writes them, drawn once they are rendered.
    QTRY_VERIFY_WITH_TIMEOUT(!window.reportPage()->previewPending(), 10000);
    QVERIFY2(window.reportPage()->preview()->pageCount() >= 2, qPrintable(window.reportPage()->previewStatus()));
    // x-io's file does not say which foot: the header says what the analysis assumed, not a blank.
    QVERIFY2(window.reportPage()->preview()->getAllText(0).text().contains(
                 QStringLiteral("right foot (assumed: the recording does not say)")),
             qPrintable(window.reportPage()->preview()->getAllText(0).text()));
    QTRY_VERIFY_WITH_TIMEOUT(distinctColours(window.reportPage()->previewView()->viewport()->grab().toImage()) > 20,
                             5000);
    QVERIFY(window.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/report_page_demo.png")));
    for (int page = 0; page < window.reportPage()->preview()->pageCount(); ++page) {  // to look at
      window.reportPage()
          ->preview()
          ->render(page, QSize(827, 1170))
          .save(QStringLiteral(PASSO_SCREENSHOT_DIR "/report_page_demo_pdf_%1.png").arg(page + 1));
    }
  }

  // A selected stride is drawn amber in the 3D view; the follow camera still shows it; the PDF carries
  // the 3D snapshot (an image instead of the drawn top view).
  void selectedStrideIsHighlightedAndReported() {
    MainWindow window;
    window.resize(1500, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openRecording(QStringLiteral(PASSO_RESOURCES_DIR) + QStringLiteral("/demo/xio_short_walk.csv")));
    ReviewPage* review = window.reviewPage();
    auto amber = [](const QImage& image) {
      int n = 0;
      for (int y = 0; y < image.height(); y += 2) {
        for (int x = 0; x < image.width(); x += 2) {
          const QColor c = image.pixelColor(x, y);
          n += c.red() > 200 && c.green() > 120 && c.green() < 210 && c.blue() < 80;
        }
      }
      return n;
    };
    QTest::qWait(300);
    const int before = amber(review->pathView()->grabFramebuffer());
    review->selectStride(5);
    QTest::qWait(300);
    const QImage highlighted = review->pathView()->grabFramebuffer();
    highlighted.save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_highlight_3d.png"));
    QVERIFY2(amber(highlighted) > before + 20,
             qPrintable(QStringLiteral("%1 -> %2 amber pixels").arg(before).arg(amber(highlighted))));
    review->pathView()->viewFollow();
    QTest::qWait(300);
    const QImage follow = review->pathView()->grabFramebuffer();
    QVERIFY(distinctColours(follow) > 10);
    QVERIFY(window.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_selected.png")));
    QVERIFY(follow.save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_follow_3d.png")));
    review->pathView()->viewFromTop();
    QTest::qWait(200);
    QString error;
    const QString pdf = QStringLiteral(PASSO_SCREENSHOT_DIR "/review_report.pdf");
    QVERIFY2(review->exportPdf(pdf, &error), qPrintable(error));
    QVERIFY(QFileInfo(pdf).size() > 50000);  // the 3D snapshot is in it
  }

  void sideViewStillRendersThePath() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openRecording(QStringLiteral(PASSO_RESOURCES_DIR) + QStringLiteral("/demo/xio_short_walk.csv")));
    window.reviewPage()->pathView()->viewFromSide();
    QTest::qWait(300);
    QVERIFY(distinctColours(window.reviewPage()->pathView()->grabFramebuffer()) > 10);
  }

  // A long walk's grid keeps its path in sight: the 680 m outdoor route in 1 m squares was a grey sheet with
  // the path lost in it (3D views of a long walk looked at under Xvfb). The squares grow in 1-2-5 steps to
  // keep about 20 lines across, and the title says how large they are.
  void aLongWalksGridKeepsItsPathInSight() {
    PathView view;
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    auto walk = [&](double length_m) {
      std::vector<Eigen::Vector3d> path;
      for (double x = 0; x <= length_m; x += 0.5) path.emplace_back(x, 0.4 * x, 0.0);
      view.setPath(path, std::vector<double>(path.size(), 1.2), {});
    };
    walk(20);
    QCOMPARE(view.gridSpacingM(), 1.0);
    walk(600);
    QCOMPARE(view.gridSpacingM(), 50.0);  // 600 m across: 50 m squares
    QVERIFY2(view.gridLineCount() < 60, qPrintable(QString::number(view.gridLineCount())));
    QTest::qWait(200);
    // The path's colour, in the upper half (the speed scale's are in the lower corner): a trace of a pixel
    // or less, before its tube grew with the walk, showed next to none.
    const QImage frame = view.grabFramebuffer();
    int coloured = 0;
    for (int y = 0; y < frame.height() / 2; ++y) {
      for (int x = 0; x < frame.width(); ++x) coloured += frame.pixelColor(x, y).hsvSaturation() > 128;
    }
    QVERIFY2(coloured > 100, qPrintable(QString::number(coloured)));  // 276; 0 drawn 7 cm thick
    // Following a few strides, the path is drawn at its true size again (a 2 m tube would fill the view).
    QVERIFY(view.pathRadiusM() > 1.0);
    view.viewFollow();
    QCOMPARE(view.pathRadiusM(), 0.035);
    view.viewFromTop();
    QVERIFY(view.pathRadiusM() > 1.0);
  }
};

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("DISPLAY")) {
    std::cout << "SKIP: no X display (run under xvfb-run)\n";
    return 77;
  }
  passo::setDefaultSurfaceFormatForVtk();
  QStandardPaths::setTestModeEnabled(true);  // the workspace goes to ~/.qttest, not the user's data
  QApplication app(argc, argv);
  ReviewGlTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_review_gl.moc"

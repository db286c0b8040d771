#include "calibration_wizard.h"

#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScatterSeries>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <QValueAxis>
#include <QWizardPage>

#include <array>
#include <cmath>
#include <deque>
#include <numbers>

#include "core_text.h"
#include "estimation/accel_calibration.h"
#include "estimation/calibration_comparison.h"
#include "estimation/gyro_calibration.h"
#include "estimation/live_gait.h"
#include "estimation/mag_calibration.h"
#include "io/calibration_json.h"
#include "io/json_util.h"
#include "io/recording_csv.h"
#include "io/workspace.h"
#include "workspace_location.h"

namespace passo {

namespace {

constexpr double kCaptureStillS = 3.0;  // the seed: hold each pose still, then it is taken
constexpr double kRestS = 20.0;
constexpr double kCoverageTargetPct = 70.0;

QString stepFile(const QString& step) {
  QDir().mkpath(recordingsFolder());
  return recordingsFolder() + QStringLiteral("/calibration-") + step + QStringLiteral("-") +
         QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")) + QStringLiteral(".csv");
}

// The pages have no Q_OBJECT (moc and an anonymous namespace), so each declares its translation context:
// without it tr() is QWizardPage's, whose context no .ts has, and the wizard showed English in every
// language. The contexts are the names lupdate gives them.

// A page's instructions, in its body rather than the header's subtitle: the header keeps the height of
// two lines whatever the language, and cut the Italian and German instructions at the window's smallest.
QLabel* instructions(const QString& text) {
  auto* label = new QLabel(text);
  label->setWordWrap(true);
  return label;
}

// A wizard page with its own device stream into its own file.
class StreamPage : public QWizardPage {
  Q_DECLARE_TR_FUNCTIONS(passo::StreamPage)

 public:
  StreamPage(CalibrationWizard* wizard, QString step, QString scenario, QString* file)
      : m_wizard(wizard), m_step(std::move(step)), m_scenario(std::move(scenario)), m_file(file) {
    m_stream = new DeviceStream(this);
    connect(m_stream, &DeviceStream::samples, this, [this](const std::vector<DeviceSample>& s) { onSamples(s); });
    connect(m_stream, &DeviceStream::finished, this, [this](const QString& path) {
      *m_file = path;
      m_done = true;
      emit completeChanged();
    });
    m_skip = new QPushButton(tr("Skip: the device is factory-calibrated"));
    connect(m_skip, &QPushButton::clicked, this, [this] {
      m_stream->stop();
      *m_file = QString();
      m_done = true;
      emit completeChanged();
      m_wizard->next();
    });
  }

  void initializePage() override {
    m_done = false;
    restart();
    DeviceStream::Source source = m_wizard->source();
    source.scenario = m_scenario;
    SerialSession::Settings recording;
    recording.output = stepFile(m_step);
    m_stream->start(source, recording);
  }
  void cleanupPage() override { m_stream->stop(); }
  bool isComplete() const override { return m_done; }

 protected:
  virtual void onSamples(const std::vector<DeviceSample>& samples) = 0;
  virtual void restart() = 0;
  void finishStep() { m_stream->stop(); }  // complete once the file is closed

  CalibrationWizard* m_wizard;
  QPushButton* m_skip = nullptr;

 private:
  QString m_step;
  QString m_scenario;
  QString* m_file;
  DeviceStream* m_stream = nullptr;
  bool m_done = false;
};

class AccelFlipsPage : public StreamPage {
  Q_DECLARE_TR_FUNCTIONS(passo::AccelFlipsPage)

 public:
  explicit AccelFlipsPage(CalibrationWizard* w)
      : StreamPage(w, QStringLiteral("accel"), QStringLiteral("faces-and-edges"), &w->accelFile) {
    setTitle(tr("Accelerometer: six faces and six edges"));
    const QString steps = tr("Lay the sensor on each of its six faces, then on six of its edges, %1 s still each: the "
                             "poses calibrate the accelerometer, the turns between them the gyroscope's gain.")
                              .arg(kCaptureStillS);
    auto* grid = new QGridLayout;
    const std::array<QString, 6> names{tr("+X up"), tr("−X up"), tr("+Y up"), tr("−Y up"), tr("+Z up"), tr("−Z up")};
    const std::array<QString, 6> arrows{QStringLiteral("→⬆"), QStringLiteral("→⬇"), QStringLiteral("↗⬆"),
                                        QStringLiteral("↗⬇"), QStringLiteral("⊙⬆"), QStringLiteral("⊙⬇")};
    for (int f = 0; f < 6; ++f) {
      m_tiles[static_cast<std::size_t>(f)] = new QLabel;
      QLabel* tile = m_tiles[static_cast<std::size_t>(f)];
      tile->setAlignment(Qt::AlignCenter);
      tile->setMinimumSize(120, 80);
      tile->setText(QStringLiteral("<div style='font-size:22pt'>%1</div>%2")
                        .arg(arrows[static_cast<std::size_t>(f)], names[static_cast<std::size_t>(f)]));
      grid->addWidget(tile, f / 3, f % 3);
    }
    m_meter = new QProgressBar;
    m_meter->setRange(0, 100);
    m_meter->setFormat(tr("still %p %"));
    m_hint = new QLabel;
    m_edgeCount = new QLabel;
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(instructions(steps));
    layout->addLayout(grid);
    layout->addWidget(m_edgeCount);
    layout->addWidget(new QLabel(tr("Stillness")));
    layout->addWidget(m_meter);
    layout->addWidget(m_hint);
    layout->addWidget(m_skip);
  }
  [[nodiscard]] int captured() const {
    return static_cast<int>(std::count(m_captured.begin(), m_captured.end(), true));
  }

 protected:
  void restart() override {
    m_captured.fill(false);
    m_edges.clear();
    showEdgeCount();
    for (QLabel* t : m_tiles) t->setStyleSheet(QStringLiteral("border:2px solid #c8cdd3; border-radius:8px"));
  }
  void showEdgeCount() { m_edgeCount->setText(tr("Edges: %1 of %2").arg(m_edges.size()).arg(kEdges)); }

  // After the faces, the edges: still, well off every face, and apart from the edges taken.
  void onEdgeSample(double still, const Eigen::Vector3d& force, double offAxisDeg) {
    if (still <= 0) {
      m_hint->setText(tr("Moving: rest the sensor on an edge and let go."));
      return;
    }
    if (offAxisDeg < 25) {
      m_hint->setText(tr("Flat on a face: tilt it onto an edge, between two faces."));
      return;
    }
    const Eigen::Vector3d up = force.normalized();
    for (const Eigen::Vector3d& e : m_edges) {
      if (up.dot(e) > std::cos(30 * std::numbers::pi / 180)) {
        m_hint->setText(tr("This edge is done: rest it on another one."));
        return;
      }
    }
    m_hint->setText(tr("Hold still…"));
    if (still < kCaptureStillS) return;
    m_edges.push_back(up);
    m_still.reset();
    showEdgeCount();
    if (m_edges.size() == kEdges) {
      m_hint->setText(tr("All six faces and six edges taken."));
      finishStep();
    }
  }

  void onSamples(const std::vector<DeviceSample>& samples) override {
    if (m_edges.size() == kEdges) return;
    for (const DeviceSample& s : samples) {
      const double still = m_still.add(s.deviceTime_s, s.acc, s.gyr);
      const FaceUp up = faceUp(m_still.meanForce());
      const int face = up.face;
      const double offAxisDeg = up.offAxisDeg;
      m_meter->setValue(static_cast<int>(std::min(100.0, 100 * still / kCaptureStillS)));
      if (captured() == 6) {
        onEdgeSample(still, m_still.meanForce(), offAxisDeg);
        if (m_edges.size() == kEdges) return;
        continue;
      }
      if (still <= 0) {
        m_hint->setText(tr("Moving: put the sensor down on a face and let go."));
        continue;
      }
      if (offAxisDeg > 15) {
        m_hint->setText(tr("Not flat (%1° off a face): lay it flat on the table.").arg(offAxisDeg, 0, 'f', 0));
        continue;
      }
      if (m_captured[static_cast<std::size_t>(face)]) {
        m_hint->setText(tr("This face is done: turn the sensor to a face not yet ticked."));
        continue;
      }
      m_hint->setText(tr("Hold still…"));
      if (still >= kCaptureStillS) {
        m_captured[static_cast<std::size_t>(face)] = true;
        m_tiles[static_cast<std::size_t>(face)]->setStyleSheet(
            QStringLiteral("border:2px solid #277d3e; border-radius:8px; background:#e3f4e8"));
        m_still.reset();
        if (captured() == 6) m_hint->setText(tr("All six faces taken: now six edges."));
      }
    }
  }

 private:
  std::array<QLabel*, 6> m_tiles{};
  std::array<bool, 6> m_captured{};
  static constexpr std::size_t kEdges = 6;
  std::vector<Eigen::Vector3d> m_edges;  // the edges taken: up in the sensor frame
  QProgressBar* m_meter = nullptr;
  QLabel* m_hint = nullptr;
  QLabel* m_edgeCount = nullptr;
  LiveStillness m_still;
};

class GyroRestPage : public StreamPage {
  Q_DECLARE_TR_FUNCTIONS(passo::GyroRestPage)

 public:
  explicit GyroRestPage(CalibrationWizard* w)
      : StreamPage(w, QStringLiteral("gyro"), QStringLiteral("gyro-rest"), &w->gyroFile) {
    setTitle(tr("Gyroscope: rest"));
    m_countdown = new QLabel;
    QFont big = m_countdown->font();
    big.setPointSizeF(big.pointSizeF() * 3);
    m_countdown->setFont(big);
    m_countdown->setAlignment(Qt::AlignCenter);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(instructions(
        tr("Leave the sensor still on the table for %1 s. The countdown starts again if it moves.").arg(kRestS)));
    layout->addWidget(m_countdown, 1);
    layout->addWidget(m_skip);
  }

 protected:
  void restart() override {
    m_countdown->setText(QString::number(kRestS, 'f', 0));
    m_finished = false;
  }
  void onSamples(const std::vector<DeviceSample>& samples) override {
    if (m_finished) return;
    for (const DeviceSample& s : samples) {
      const double still = m_still.add(s.deviceTime_s, s.acc, s.gyr);
      m_countdown->setText(QString::number(std::max(0.0, std::ceil(kRestS - still)), 'f', 0));
      if (still >= kRestS) {
        m_finished = true;
        finishStep();
        return;
      }
    }
  }

 private:
  QLabel* m_countdown = nullptr;
  LiveStillness m_still;
  bool m_finished = false;
};

class MagRotationPage : public StreamPage {
  Q_DECLARE_TR_FUNCTIONS(passo::MagRotationPage)

 public:
  explicit MagRotationPage(CalibrationWizard* w)
      : StreamPage(w, QStringLiteral("mag"), QStringLiteral("mag-rotation"), &w->magFile) {
    setTitle(tr("Magnetometer: rotation"));
    const QString turn = tr("Away from metal, turn the sensor slowly in every direction, like painting the inside of "
                            "a ball, until the coverage reaches %1 %.")
                             .arg(kCoverageTargetPct);
    m_coverage = new QProgressBar;
    m_coverage->setRange(0, 100);
    m_coverage->setFormat(tr("sphere covered: %p %"));
    // The field's directions on the sphere, unrolled with equal areas (longitude, sine of latitude): the
    // empty parts are where to turn the sensor next.
    m_sphere = new QChartView;
    m_sphere->setMinimumHeight(220);  // a map to read, not a strip: the window grows rather than squeezes it
    m_sphere->setRenderHint(QPainter::Antialiasing);
    m_sphere->chart()->legend()->hide();
    m_sphere->chart()->setTitle(tr("Field directions seen (the whole map is the whole sphere)"));
    m_points = new QScatterSeries;
    m_points->setMarkerSize(5);
    m_points->setColor(QColor(0x1f, 0x5f, 0x99));
    m_points->setBorderColor(QColor(0x1f, 0x5f, 0x99));
    m_sphere->chart()->addSeries(m_points);
    auto* longitude = new QValueAxis;
    longitude->setRange(-180, 180);
    longitude->setTitleText(tr("around (°)"));
    auto* latitude = new QValueAxis;
    latitude->setRange(-1, 1);
    latitude->setTitleText(tr("up / down"));
    m_sphere->chart()->addAxis(longitude, Qt::AlignBottom);
    m_sphere->chart()->addAxis(latitude, Qt::AlignLeft);
    m_points->attachAxis(longitude);
    m_points->attachAxis(latitude);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(instructions(turn));
    layout->addWidget(m_coverage);
    layout->addWidget(m_sphere, 1);
    layout->addWidget(m_skip);
  }
  [[nodiscard]] double coveragePct() const { return m_pct; }

 protected:
  void restart() override {
    m_field.clear();
    m_pct = 0;
    m_finished = false;
    m_coverage->setValue(0);
    m_points->clear();
  }
  void onSamples(const std::vector<DeviceSample>& samples) override {
    if (m_finished) return;
    for (const DeviceSample& s : samples) {
      if (s.mag) m_field.push_back(*s.mag);
    }
    if (m_field.size() < m_lastCount + 50) return;  // a few updates a second are plenty
    m_lastCount = m_field.size();
    m_pct = sphereCoveragePct(m_field);
    QList<QPointF> points;
    for (std::size_t i = 0; i < m_field.size(); i += 10) {
      const Eigen::Vector3d d = m_field[i].normalized();
      points.append(QPointF(std::atan2(d.y(), d.x()) * 180 / std::numbers::pi, d.z()));
    }
    m_points->replace(points);
    m_coverage->setValue(static_cast<int>(m_pct));
    if (m_pct >= kCoverageTargetPct && m_field.size() > 2000) {
      m_finished = true;
      finishStep();
    }
  }

 private:
  QProgressBar* m_coverage = nullptr;
  QChartView* m_sphere = nullptr;
  QScatterSeries* m_points = nullptr;
  std::vector<Eigen::Vector3d> m_field;
  std::size_t m_lastCount = 0;
  double m_pct = 0;
  bool m_finished = false;
};

QString vectorText(const Eigen::Vector3d& v, int decimals) {
  return QStringLiteral("(%1, %2, %3)")
      .arg(v.x(), 0, 'f', decimals)
      .arg(v.y(), 0, 'f', decimals)
      .arg(v.z(), 0, 'f', decimals);
}

class ResultPage : public QWizardPage {
  Q_DECLARE_TR_FUNCTIONS(passo::ResultPage)

 public:
  explicit ResultPage(CalibrationWizard* w) : m_wizard(w) {
    setTitle(tr("Result"));
    m_text = new QTextBrowser;
    m_save = new QPushButton(tr("Save to the workspace"));
    connect(m_save, &QPushButton::clicked, this, [this] { save(); });
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(
        instructions(tr("The calibration from the recorded steps. Save it to use it for this sensor's recordings.")));
    layout->addWidget(m_text, 1);
    layout->addWidget(m_save);
    setFinalPage(true);
  }

  void initializePage() override {
    QStringList html;
    Calibration cal;
    cal.device = m_wizard->device().toStdString();
    auto load = [&](const QString& file) -> std::optional<Recording> {
      if (file.isEmpty()) return std::nullopt;
      auto rec = readRecordingCsv(file.toStdString());
      if (!rec) {
        html << QStringLiteral("<p style='color:#a33a00'>%1</p>").arg(QString::fromStdString(rec.error().describe()));
        return std::nullopt;
      }
      return *rec;
    };
    const std::optional<Recording> accelSession = load(m_wizard->accelFile);
    if (const auto& rec = accelSession) {
      auto a = calibrateAccelerometer(*rec);
      if (a) {
        cal.accel = a->calibration;
        html << tr("<h3>Accelerometer</h3><p>%1 poses; residual |f| − g: %2 m/s² RMS.<br>Scale factors %3 counts per "
                   "m/s²; axes off their nominal directions %4°.</p>")
                    .arg(a->poses.size())
                    .arg(a->calibration.residualMps2, 0, 'f', 4)
                    .arg(vectorText(a->split.scale, 4))
                    .arg(vectorText(a->split.axisAngleDeg, 2))
             << warningsHtml(a->warnings);
      } else {
        html << tr("<h3>Accelerometer</h3><p style='color:#a33a00'>%1</p>").arg(CoreText::of(a.error().message));
      }
    }
    if (auto rec = load(m_wizard->gyroFile)) {
      auto g = calibrateGyroscope(*rec, cal.accel);
      if (g) {
        cal.gyro = g->calibration;
        html << tr("<h3>Gyroscope</h3><p>Bias %1 °/s from %2 s of rest.</p>")
                    .arg(vectorText(g->calibration.bias * (180 / std::numbers::pi) / g->calibration.gain(0, 0), 3))
                    .arg(g->restS, 0, 'f', 0)
             << warningsHtml(g->warnings);
        // No turntable here: the gain and axes from the flips between the accelerometer's poses.
        if (g->calibration.method == "rest" && accelSession && cal.accel) {
          if (auto flips = gyroGainFromFlipSession(*accelSession, *cal.accel, g->calibration)) {
            cal.gyro = *flips;
            const ScaleAndMisalignment split = splitGain(flips->gain);
            html << tr("<p>Gain and axes from the turns between the accelerometer's poses (Tedaldi et al. 2014): "
                       "scale factors %1 counts per rad/s; axes off their nominal directions %2°.</p>")
                        .arg(vectorText(split.scale, 4))
                        .arg(vectorText(split.axisAngleDeg, 2));
          } else {
            html << tr("<p>Gain: nominal, not fitted from the accelerometer's poses: %1.</p>")
                        .arg(CoreText::of(flips.error().message));
          }
        }
      } else {
        html << tr("<h3>Gyroscope</h3><p style='color:#a33a00'>%1</p>").arg(CoreText::of(g.error().message));
      }
    }
    if (auto rec = load(m_wizard->magFile)) {
      MagCalibrationSettings magSettings;
      magSettings.accel = cal.accel;  // aligned with the accelerometer calibrated above
      auto m = calibrateMagnetometer(*rec, magSettings);
      if (m) {
        cal.mag = m->calibration;
        html
            << tr("<h3>Magnetometer</h3><p>Hard iron %1; %2 % of the sphere covered, %3 samples used, %4 rejected.</p>")
                   .arg(vectorText(m->calibration.hardIron, 2))
                   .arg(m->coveragePct, 0, 'f', 0)
                   .arg(m->used)
                   .arg(m->rejected)
            << warningsHtml(m->warnings);
      } else {
        html << tr("<h3>Magnetometer</h3><p style='color:#a33a00'>%1</p>").arg(CoreText::of(m.error().message));
      }
    }
    html << previousComparison(cal);
    if (!cal.accel && !cal.gyro && !cal.mag)
      html << tr("<p>Every step was skipped: the device's own calibration is used.</p>");
    m_text->setHtml(html.join(QString()));
    m_wizard->calibration = cal;
    m_save->setEnabled((cal.accel || cal.gyro || cal.mag) && m_wizard->workspace());
  }

 private:
  // A step's warnings (a pose that does not fit, a bias that drifted, a disturbed field), each in bold: what
  // the clinician may want to record again.
  static QString warningsHtml(const std::vector<std::string>& warnings) {
    QString html;
    for (const std::string& w : warnings)
      html += QStringLiteral("<p style='color:#a33a00'><b>%1</b></p>")
                  .arg(tr("Warning: %1").arg(CoreText::of(w)).toHtmlEscaped());
    return html;
  }

  QString previousComparison(const Calibration& now) {
    if (!m_wizard->workspace()) return {};
    auto earlier = m_wizard->workspace()->calibrationsOf(m_wizard->device().toStdString());
    if (!earlier || earlier->empty()) return tr("<p>This is the first calibration of this sensor.</p>");
    auto previous = parseCalibrationJson(earlier->back(), "workspace");
    if (!previous) return {};
    QString text = tr("<h3>Against the previous calibration</h3>");
    if (previous->accel && now.accel) {
      const GainComparison c = compare(*previous->accel, *now.accel);
      text += tr("<p>Accelerometer: scale changed %1 %, an axis turned up to %2°.</p>")
                  .arg(vectorText(c.scaleChangePct, 3))
                  .arg(c.axisChangeDeg, 0, 'f', 2);
    }
    if (previous->gyro && now.gyro) {
      const GainComparison c = compare(*previous->gyro, *now.gyro);
      text += tr("<p>Gyroscope: bias changed %1 rad/s.</p>").arg(vectorText(c.biasChangeSi, 4));
    }
    return text;
  }

  void save() {
    if (!m_wizard->calibration || !m_wizard->workspace()) return;
    Calibration cal = *m_wizard->calibration;
    cal.created = isoTimestampNow();
    auto ok = m_wizard->workspace()->storeCalibration(cal.device, calibrationJson(cal).dump(2));
    m_wizard->saved = static_cast<bool>(ok);
    m_save->setText(ok ? tr("Saved") : tr("Not saved: %1").arg(QString::fromStdString(ok.error().describe())));
    m_save->setEnabled(false);
  }

  CalibrationWizard* m_wizard;
  QTextBrowser* m_text = nullptr;
  QPushButton* m_save = nullptr;
};

}  // namespace

CalibrationWizard::CalibrationWizard(DeviceStream::Source source, QString device, Workspace* workspace, QWidget* parent)
    : QWizard(parent), m_source(std::move(source)), m_device(std::move(device)), m_workspace(workspace) {
  setWindowTitle(tr("Calibration"));
  setWizardStyle(QWizard::ModernStyle);
  setPage(AccelPage, new AccelFlipsPage(this));
  setPage(GyroPage, new GyroRestPage(this));
  setPage(MagPage, new MagRotationPage(this));
  setPage(ResultPage, new class ResultPage(this));
  // Room for the pages' instructions in every language: a window's smallest size leaves out the wrapped
  // lines' height (heightForWidth), and at 400 px high the face tiles were drawn over each other.
  setMinimumSize(660, 480);
  resize(720, 560);
}

}  // namespace passo

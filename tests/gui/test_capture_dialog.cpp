// File > Capture driven through the real window and dialog (QtTest, under
// xvfb-run): the simulator's preview and a grab compared with the simulator's
// truth, a grab as one undo step, OpenNI2's Dummy device, a source
// that fails (a missing recording, a recording broken in the middle) reported
// once and then another source, record and play back.
#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "app/capture_feed.h"
#include "app/dialogs/capture_dialog.h"
#include "app/panels/log_panel.h"
#include "app/workbench.h"
#include "capture/playback/recording.h"
#include "capture/sim/sim_source.h"
#include "capture/sim_recording.h"
#include "core/cloud_io.h"
#include "gui/gui_support.h"
#include "sim/simulator.h"
#include "ui_capture_dialog.h"
#include "ui_main_window.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::answerNextMessageBox;
using seamline::testing::tempPath;
using seamline::testing::waitIdle;

namespace {

// What the dialog sent to the log.
struct LogLines {
  std::vector<std::pair<LogLevel, QString>> lines;
  // The Error lines: what the operator is told, once each.
  int errors() const {
    return static_cast<int>(
        std::count_if(lines.begin(), lines.end(), [](const auto& l) { return l.first == LogLevel::Error; }));
  }
};

// A sensor that delivers `good` frames of a flat wall at 1 m, then is "unplugged".
class UnpluggedSource : public capture::CaptureSource {
 public:
  explicit UnpluggedSource(int good) : good_(good) {}
  std::string backend() const override { return "test"; }
  std::vector<capture::DeviceInfo> listDevices() override { return {{"cable", "a sensor on a loose cable"}}; }
  void open(const std::string&) override {}
  std::vector<capture::VideoMode> videoModes() const override { return {{32, 24, 30}}; }
  void start() override {}
  capture::GrabResult grab(capture::RgbdFrame& f) override {
    if (sent_ >= good_) return {false, "the device was unplugged"};
    ++sent_;
    f.depth_intrinsics = f.color_intrinsics = capture::Intrinsics{32, 24, 30, 30, 15.5, 11.5};
    f.depth.assign(32 * 24, 1000);
    f.color.assign(32 * 24, Rgb{200, 100, 50});
    return {};
  }
  void stop() override {}

 private:
  int good_, sent_ = 0;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  const std::size_t k = static_cast<std::size_t>(q * (v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

class CaptureDialogTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  CaptureDialog* dialog_ = nullptr;
  LogLines log_;

  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }
  CaptureDialog& d() { return *dialog_; }
  Ui::CaptureDialog& ui() { return *dialog_->ui(); }

  // The source chosen as the operator does: the backend, then the device typed
  // and the pause after typing, which opens it.
  void choose(const QString& backend, const QString& device) {
    d().setBackend(backend);
    QCOMPARE(d().backend(), backend);
    d().setDevice(device);
    QCOMPARE(d().device(), device);
    QTest::qWait(600);  // the pause after typing (400 ms) opens the source
    QVERIFY(QTest::qWaitFor([&] { return !d().opening(); }, 30000));  // off the UI thread
  }

  // Start, and frames arriving in the preview.
  void startAndSeeFrames(std::uint64_t frames) {
    QVERIFY(ui().startButton->isEnabled());
    QTest::mouseClick(ui().startButton, Qt::LeftButton);
    QVERIFY2(d().feed(), qPrintable(d().message()));
    QVERIFY(QTest::qWaitFor([&] { return d().feed()->shownFrames() >= frames; }, 30000));
    QVERIFY(!ui().stopButton->isHidden() && ui().stopButton->isEnabled());
    QVERIFY(!ui().depthImage->pixmap(Qt::ReturnByValue).isNull());
  }

  // `frames` of the simulated box at 160x120 recorded into `folder`; with
  // `step_us`, their timestamps that far apart (else the source's own).
  bool recordBox(const QString& folder, int frames, std::uint64_t step_us = 0) {
    seamline::testing::SimRecording r;
    r.width = 160;
    r.height = 120;
    r.frames = frames;
    r.step_us = step_us;
    return seamline::testing::recordSim(folder.toStdString(), r).size() == std::size_t(frames);
  }

  // Grab through the button; true when the cloud was opened in the session.
  bool grabAndWait(int frames) {
    ui().frames->setValue(frames);
    QSignalSpy done(&d(), &CaptureDialog::grabFinished);
    QTest::mouseClick(ui().grabButton, Qt::LeftButton);
    if (!done.wait(60000)) return false;
    waitIdle(w());
    return done.front().at(0).toBool();
  }

 private slots:
  void init() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
    QAction* action = w().findChild<QAction*>("actionCapture");
    QVERIFY(action);
    QVERIFY(w().ui()->menuFile->actions().contains(action));
    action->trigger();
    dialog_ = w().findChild<CaptureDialog*>();
    QVERIFY(dialog_);
    QVERIFY(d().isVisible());
    QVERIFY(!d().isModal());  // the window stays usable while it streams
    QVERIFY(QTest::qWaitForWindowExposed(&d()));
    log_ = {};
    connect(dialog_, &CaptureDialog::logMessage, this,
            [this](LogLevel level, const QString& text) { log_.lines.emplace_back(level, text); });
    ui().captureFolder->setText(tempPath("captures"));
  }

  void cleanup() {
    seamline::testing::closeMainWindow(window_);
    dialog_ = nullptr;
  }

  // The simulator: frames in the preview at a rate, a 5-frame median grabbed
  // into the session and compared pixel by pixel with the simulator's truth.
  void simulatorPreviewAndGrabMatchTheTruth() {
    choose("sim", "tjoint");
    QVERIFY2(!d().messageIsError(), qPrintable(d().message()));
    QVERIFY(ui().resolution->count() > 1);  // the simulator offers sizes
    QCOMPARE(ui().resolution->currentText(), QString("640x480 at 30 fps"));
    startAndSeeFrames(3);
    const std::uint64_t before = d().feed()->shownFrames();
    QTest::qWait(2200);  // two rate updates
    QVERIFY(d().feed()->shownFrames() > before);
    QVERIFY2(d().previewRate() > 0, qPrintable(ui().rate->text()));
    QVERIFY2(ui().rate->text().startsWith("Preview ") && !ui().rate->text().startsWith("Preview 0.0 fps"),
             qPrintable(ui().rate->text()));
    qInfo("simulator 640x480: %s", qPrintable(ui().rate->text()));
    QVERIFY(!ui().colorImage->pixmap(Qt::ReturnByValue).isNull());
    QVERIFY(ui().cloudInfo->text().contains("valid points"));

    QVERIFY(!session().hasCloud());
    ui().merge->setCurrentIndex(ui().merge->findData("median"));
    QVERIFY2(grabAndWait(5), qPrintable(d().message()));
    QVERIFY2(session().hasCloud(), qPrintable(d().message()));
    QVERIFY(d().feed()->running());  // the preview goes on after a grab
    const PointCloud& got = *session().cloud();
    QCOMPARE(int(got.width), 640);
    QCOMPARE(int(got.height), 480);
    QVERIFY(got.hasColor());
    QVERIFY2(d().message().contains("opened in the session"), qPrintable(d().message()));
    QVERIFY(w().logPanel()->text().contains("Capture: 5 frames merged by temporal median"));
    QCOMPARE(session().sources().size(), std::size_t(1));
    QVERIFY(QFile::exists(session().sources().front().path));

    // The truth: the same view ray-cast without noise, flying pixels or outliers.
    SimParams ideal = session().config().sim;
    ideal.sensor = SensorKind::Ideal;
    ideal.flying_pixel_rate = 0;
    ideal.outlier_rate = 0;
    const sim::SimOutput truth = sim::simulate("tjoint", ideal);
    QCOMPARE(truth.cloud.size(), got.size());
    std::vector<double> dz, dxy;
    std::size_t both = 0, truthValid = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
      const Eigen::Vector3f t = truth.cloud.points[i], g = got.points[i];
      if (!std::isfinite(t.z())) continue;
      ++truthValid;
      if (!std::isfinite(g.z())) continue;
      ++both;
      dz.push_back(std::abs(double(g.z()) - t.z()));
      dxy.push_back((g.head<2>() - t.head<2>()).norm());
    }
    QVERIFY2(both > 0.97 * truthValid, qPrintable(QString("%1 of %2").arg(both).arg(truthValid)));
    const double med = percentile(dz, 0.5), p95 = percentile(dz, 0.95);
    qInfo("grab vs truth: |dz| median %.2f mm, 95th %.2f mm; |dxy| median %.2f mm over %zu pixels", med * 1e3,
          p95 * 1e3, percentile(dxy, 0.5) * 1e3, both);
    // Kinect noise at 0.75 m (~2 mm), 1 mm depth units, median of 5: within mm.
    QVERIFY2(med < 0.0015, qPrintable(QString::number(med)));
    QVERIFY2(p95 < 0.006, qPrintable(QString::number(p95)));
    QVERIFY(percentile(dxy, 0.5) < 0.001);
  }

  // A grab into a session with unsaved changes asks first; Cancel keeps it.
  // A grab into a session with seams is one undo step: no question, and Edit >
  // Undo puts the cloud back with its seams (redo the grab).
  void grabIsAnUndoStep() {
    choose("sim", "box");
    ui().resolution->setCurrentIndex(ui().resolution->findText("320x240 at 30 fps"));
    QVERIFY(grabAndWait(2));  // starts the preview by itself
    QCOMPARE(int(session().cloud()->width), 320);
    w().workbench()->detection()->detect();
    waitIdle(w());
    QVERIFY(session().isModified());
    const auto kept = session().cloud();
    const auto keptResult = session().result();
    const std::size_t keptLines = session().lines().size();
    QVERIFY(keptResult && keptLines > 0);
    const int steps = session().undoStack()->count();
    QVERIFY(grabAndWait(2));
    QVERIFY(!seamline::testing::visibleMessageBox("unsavedBox"));  // nothing to ask: nothing is lost
    QVERIFY(session().cloud() != kept);
    QVERIFY(!session().result());
    QCOMPARE(session().undoStack()->count(), steps + 1);
    QVERIFY(QFile::exists(session().sources().front().path));
    session().undoStack()->undo();
    QCOMPARE(session().cloud(), kept);
    QCOMPARE(session().result(), keptResult);
    QCOMPARE(session().lines().size(), keptLines);
    session().undoStack()->redo();
    QVERIFY(session().cloud() != kept);
    QVERIFY(!session().result());
  }

  // OpenNI2's Dummy device (no hardware): 320x240 depth and colour in the preview, a grab.
  void openni2DummyDevicePreviews() {
    choose("openni2", "Dummy");
    QVERIFY2(!d().messageIsError(), qPrintable(d().message()));
    QCOMPARE(ui().resolution->currentText(), QString("320x240 at 30 fps"));
    QVERIFY(!ui().resolution->isEnabled());  // one mode: nothing to choose
    startAndSeeFrames(5);
    QTest::qWait(2200);
    QVERIFY2(d().previewRate() > 0, qPrintable(ui().rate->text()));
    qInfo("OpenNI2 Dummy: %s", qPrintable(ui().rate->text()));
    QVERIFY(!ui().colorImage->pixmap(Qt::ReturnByValue).isNull());
    QVERIFY2(grabAndWait(5), qPrintable(d().message()));
    QCOMPARE(int(session().cloud()->width), 320);
    QCOMPARE(int(session().cloud()->height), 240);
    // Closing stops the stream and lets the device go (no crash at exit either).
    d().close();
    QVERIFY(!d().feed());
  }

  // A recording that is not there, then one broken in its middle: each message
  // once, in the dialog and the log; then the simulator runs.
  void failingSourceIsReportedOnceAndTheDialogRecovers() {
    choose("playback", tempPath("no-such-recording"));
    QCOMPARE(log_.errors(), 1);
    QVERIFY(d().messageIsError());
    QVERIFY2(d().message().contains("no-such-recording"), qPrintable(d().message()));
    QTest::qWait(1000);
    QCOMPARE(log_.errors(), 1);  // no message per frame or per timer

    // Three frames recorded from the simulator, the second's depth image removed.
    const QString broken = tempPath("broken-recording");
    QVERIFY(recordBox(broken, 3));
    QVERIFY(QFile::remove(broken + "/depth/000001.png"));
    log_ = {};
    choose("playback", broken);
    QVERIFY2(!d().messageIsError(), qPrintable(d().message()));  // it opens: the break is found while playing
    QTest::mouseClick(ui().startButton, Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return log_.errors() > 0; }, 10000));
    QTest::qWait(800);
    QCOMPARE(log_.errors(), 1);
    QVERIFY(d().messageIsError());
    QVERIFY2(d().message().contains("frame 2 of 3") && d().message().contains("missing"), qPrintable(d().message()));
    QVERIFY(!ui().stopButton->isEnabled());
    QVERIFY(ui().startButton->isEnabled());
    QVERIFY(ui().backend->isEnabled());
    QVERIFY(!session().hasCloud());

    // Another source, and on.
    choose("sim", "corner");
    QVERIFY(!d().messageIsError());
    startAndSeeFrames(3);
    QCOMPARE(log_.errors(), 1);
  }

  // Record from the simulator, refuse to write over it unless confirmed, play it
  // back, grab the played frames.
  void recordAndPlayBack() {
    choose("sim", "vgroove");
    ui().resolution->setCurrentIndex(ui().resolution->findText("320x240 at 30 fps"));
    const QString folder = tempPath("recording-one");
    ui().recordFolder->setText(folder);
    QTest::mouseClick(ui().recordButton, Qt::LeftButton);
    QVERIFY2(d().feed() && d().feed()->recording(), qPrintable(d().message()));
    QVERIFY(QTest::qWaitFor([&] { return d().feed()->recordedFrames() >= 6; }, 30000));
    QTest::mouseClick(ui().recordButton, Qt::LeftButton);  // Stop recording
    QVERIFY(!d().feed()->recording());
    const QString status = ui().recordStatus->text();
    QVERIFY2(status.startsWith("Recorded ") && status.contains(folder), qPrintable(status));
    const int said = status.section(' ', 1, 1).toInt();
    QVERIFY(QFile::exists(folder + "/associations.txt"));
    QVERIFY(ui().recordFolder->text() != folder);  // the next recording gets a new name

    // The same folder again: asked, and Cancel keeps it.
    ui().recordFolder->setText(folder);
    const QByteArray old = [&] {
      QFile f(folder + "/associations.txt");
      f.open(QIODevice::ReadOnly);
      return f.readAll();
    }();
    answerNextMessageBox("replaceRecordingBox", QMessageBox::Cancel);
    QTest::mouseClick(ui().recordButton, Qt::LeftButton);
    QVERIFY(!d().feed()->recording());
    // A folder of other files: refused without a question.
    const QString other = tempPath("not-a-recording");
    QVERIFY(QDir().mkpath(other));
    {
      QFile f(other + "/notes.txt");
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("keep me");
    }
    ui().recordFolder->setText(other);
    QTest::mouseClick(ui().recordButton, Qt::LeftButton);
    QVERIFY(!d().feed()->recording());
    QVERIFY2(d().messageIsError() && d().message().contains("holds other files"), qPrintable(d().message()));
    QCOMPARE(QDir(other).entryList(QDir::Files), QStringList{"notes.txt"});
    {
      QFile f(folder + "/associations.txt");
      QVERIFY(f.open(QIODevice::ReadOnly));
      QCOMPARE(f.readAll(), old);
    }
    std::size_t recorded = 0;  // the frames' lines, after the header comment
    for (const QByteArray& line : old.split('\n'))
      if (!line.isEmpty() && !line.startsWith('#')) ++recorded;
    QVERIFY(recorded >= 6);
    QCOMPARE(std::size_t(said), recorded);

    // Played back: to its end once, then a grab of all of it.
    choose("playback", folder);
    QVERIFY2(!d().messageIsError(), qPrintable(d().message()));
    QCOMPARE(ui().resolution->currentText(), QString("320x240 at 30 fps"));
    QTest::mouseClick(ui().startButton, Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return d().message().startsWith("End of the recording"); }, 30000));
    QCOMPARE(d().feed()->sourceFrames(), std::uint64_t(recorded));
    QVERIFY(!d().messageIsError());
    ui().merge->setCurrentIndex(ui().merge->findData("concat"));
    QVERIFY2(grabAndWait(3), qPrintable(d().message()));  // plays again from the start
    QCOMPARE(int(session().cloud()->height), 1);          // concatenated: unorganized
    QVERIFY(session().cloud()->size() > 3 * 320 * 240 / 2);
  }

  // A 640x480 recording played at 30 fps: what the preview keeps up with on this
  // machine (printed, not asserted: a loaded machine is slower), and every frame
  // either shown or counted as dropped, none queued up.
  void previewDropsFramesItCannotShow() {
    // Ten simulated frames; recorded once, and nine times over (3 s at 30 fps).
    const QString folder = tempPath("vga-recording"), longer = tempPath("vga-recording-long");
    {
      capture::SimSource s(SimParams{});
      s.open("corner");
      s.start();
      std::vector<capture::RgbdFrame> frames(10);
      for (auto& f : frames) QVERIFY(s.grab(f).ok);
      capture::Recorder once(folder.toStdString()), many(longer.toStdString());
      for (const auto& f : frames) once.write(f);
      for (int i = 0; i < 9; ++i)
        for (capture::RgbdFrame f : frames) {
          f.timestamp_us += i * 333333;
          many.write(f);
        }
    }
    choose("playback", folder);
    QVERIFY2(!d().messageIsError(), qPrintable(d().message()));
    QCOMPARE(ui().resolution->currentText(), QString("640x480 at 30 fps"));
    for (int round = 0; round < 3; ++round) {  // Start plays it again from its start
      QTest::mouseClick(ui().startButton, Qt::LeftButton);
      QVERIFY(QTest::qWaitFor([&] { return d().message().startsWith("End of the recording"); }, 30000));
      QApplication::processEvents();
      CaptureFeed* feed = d().feed();
      QCOMPARE(feed->sourceFrames(), std::uint64_t(10));
      QCOMPARE(feed->shownFrames() + feed->droppedFrames(), feed->sourceFrames());
      QVERIFY(feed->shownFrames() > 0);
    }
    choose("playback", longer);
    QTest::mouseClick(ui().startButton, Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return d().previewRate() > 0; }, 10000));
    QTest::qWait(1050);
    qInfo("640x480 recording at 30 fps: %s", qPrintable(ui().rate->text()));
    QVERIFY(QTest::qWaitFor([&] { return d().message().startsWith("End of the recording"); }, 30000));
    QApplication::processEvents();
    CaptureFeed* feed = d().feed();
    QCOMPARE(feed->sourceFrames(), std::uint64_t(90));
    QCOMPARE(feed->shownFrames() + feed->droppedFrames(), feed->sourceFrames());
    qInfo("shown %llu, dropped %llu of 90", static_cast<unsigned long long>(feed->shownFrames()),
          static_cast<unsigned long long>(feed->droppedFrames()));
  }

  // A device lost in the middle of a grab: the feed says so once, after its
  // worker stopped, hands out no partial grab, and starts no more.
  void unpluggedDeviceIsReportedOnceByTheFeed() {
    CaptureFeed feed(std::make_unique<UnpluggedSource>(4), 100);
    QSignalSpy failed(&feed, &CaptureFeed::failed), ended(&feed, &CaptureFeed::ended),
        grabbed(&feed, &CaptureFeed::grabbed);
    feed.grab(10);  // more than it will deliver
    feed.start();
    QVERIFY(failed.wait(10000));
    QTest::qWait(300);
    QCOMPARE(failed.size(), 1);
    QCOMPARE(failed.front().at(0).toString(), QString("the device was unplugged"));
    QCOMPARE(ended.size(), 0);
    QCOMPARE(grabbed.size(), 0);
    QVERIFY(feed.takeGrabbed().empty());
    QVERIFY(!feed.grabbing());
    QVERIFY(feed.finished());
    QVERIFY(!feed.running());
    QCOMPARE(feed.sourceFrames(), std::uint64_t(4));
    feed.start();  // a finished feed does not start again (the dialog opens a new one)
    QTest::qWait(100);
    QCOMPARE(failed.size(), 1);
    QCOMPARE(feed.sourceFrames(), std::uint64_t(4));
  }

  // A recording plays at its recorded rate (docs/user-guide.md, "at its frame
  // rate"), not at a fixed 30 fps: 6 frames recorded 200 ms apart take at least
  // 1 s from Start to the end. (Only a lower bound: a sleep is never shorter, and
  // at 30 fps they took 0.17 s; a loaded machine can only make it longer.)
  void aRecordingPlaysAtItsRecordedRate() {
    const QString folder = tempPath("five-fps-recording");
    QVERIFY(recordBox(folder, 6, 200000));  // 5 fps
    choose("playback", folder);
    QVERIFY2(!d().messageIsError(), qPrintable(d().message()));
    QVERIFY2(ui().resolution->currentText().contains("at 5 fps"), qPrintable(ui().resolution->currentText()));
    QElapsedTimer clock;
    clock.start();
    QTest::mouseClick(ui().startButton, Qt::LeftButton);
    QVERIFY2(d().feed(), qPrintable(d().message()));
    QSignalSpy ended(d().feed(), &CaptureFeed::ended);
    QVERIFY(ended.wait(20000));
    const qint64 ms = clock.elapsed();
    qInfo("6 frames at 5 fps played in %lld ms", ms);
    QCOMPARE(d().feed()->sourceFrames(), std::uint64_t(6));
    QVERIFY2(ms >= 1000, qPrintable(QString("%1 ms").arg(ms)));
  }

  // A device that takes 1.5 s to open (sim.open_seconds: a real one's USB and
  // firmware start) is opened off the UI thread: the window keeps taking input
  // (a 20 ms timer is never held up for half the open), the dialog says what it
  // is opening, a Start clicked meanwhile is not lost, and the device chosen
  // last is the one that opens.
  void aSlowDeviceOpensWithoutFreezingTheWindow() {
    Detection slow = session().detection();
    slow.config.sim.open_seconds = 1.5;
    session().openDetection(slow);
    d().setBackend("sim");
    d().setDevice("no-such-scene");  // fails before the wait: a known state to start from
    QVERIFY(QTest::qWaitFor([&] { return !d().opening() && d().messageIsError(); }, 30000));
    QElapsedTimer clock;
    qint64 last = 0, worst = 0;
    QTimer tick;
    tick.setInterval(20);
    connect(&tick, &QTimer::timeout, this, [&] {
      const qint64 now = clock.elapsed();
      worst = std::max(worst, now - last);
      last = now;
    });
    clock.start();
    tick.start();
    d().setDevice("corner");
    QVERIFY(QTest::qWaitFor([&] { return d().opening(); }, 5000));
    QVERIFY2(d().message().startsWith("Opening 'corner'"), qPrintable(d().message()));
    QTest::qWait(300);
    d().setDevice("box");  // chosen while the corner opens: it waits for it, then wins
    QTest::mouseClick(ui().startButton, Qt::LeftButton);
    QVERIFY(!d().feed());
    QVERIFY(QTest::qWaitFor([&] { return !d().opening(); }, 30000));
    tick.stop();
    qInfo("opened in %lld ms; the longest wait between timer ticks %lld ms", clock.elapsed(), worst);
    QVERIFY2(worst < 750, qPrintable(QString("the window was held %1 ms").arg(worst)));
    QVERIFY2(!d().messageIsError(), qPrintable(d().message()));
    QCOMPARE(QSettings().value("capture/device/sim").toString(), QString("box"));
    QVERIFY(ui().resolution->count() > 1);
    QVERIFY2(d().feed(), qPrintable(d().message()));  // the Start clicked while opening
    QVERIFY(QTest::qWaitFor([&] { return d().feed()->shownFrames() >= 1; }, 30000));
    QCOMPARE(int(d().feed()->running()), 1);
  }

  // The clipping distance drops the far depths from the preview and the grab.
  void clippingDistanceDropsTheBackground() {
    choose("sim", "tjoint");
    ui().resolution->setCurrentIndex(ui().resolution->findText("320x240 at 30 fps"));
    ui().clip->setValue(0.8);
    QVERIFY2(grabAndWait(1), qPrintable(d().message()));
    const PointCloud& c = *session().cloud();
    std::size_t valid = 0;
    for (const auto& p : c.points)
      if (std::isfinite(p.z())) {
        ++valid;
        QVERIFY(p.z() <= 0.8 + 1e-6);
      }
    QVERIFY(valid > 1000);
    QVERIFY(ui().depthLegend->text().contains("grey: beyond the clipping distance"));
    ui().clip->setValue(0);
  }

  // The Record folder is suggested inside the grab folder, and follows it when
  // the grab folder changes; a folder the operator chose stays.
  void recordFolderFollowsTheGrabFolder() {
    const QString grabs = tempPath("elsewhere");
    ui().captureFolder->setText(grabs);
    emit ui().captureFolder->editingFinished();
    QVERIFY2(ui().recordFolder->text().startsWith(grabs + "/recording-"), qPrintable(ui().recordFolder->text()));
    const QString mine = tempPath("my-recording");
    ui().recordFolder->setText(mine);
    ui().captureFolder->setText(tempPath("third"));
    emit ui().captureFolder->editingFinished();
    QCOMPARE(ui().recordFolder->text(), mine);
  }
};

SEAMLINE_GUI_TEST_MAIN(CaptureDialogTest)
#include "test_capture_dialog.moc"

// The catalogue of bad inputs (docs/failure-catalogue.md), workbench part: one
// table of files, each opened through the real action (File > Open cloud, Open
// session, Load calibration, the parameters' Load...), under xvfb-run. Each must
// show an error box naming the problem and log an error, and leave the session
// as it was: the cloud, the detection, the lines, the config, the calibration,
// the undo history, and the file itself (bytes and mtime). Capture is not in
// the workbench yet; its cases are the command line's (test_catalogue in e2e).
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>

#include <sys/stat.h>
#include <utime.h>

#include <fstream>
#include <memory>
#include <sstream>

#include "app/panels/log_panel.h"
#include "app/panels/parameters_panel.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "core/cloud_io.h"
#include "core/config_params.h"
#include "gui/gui_support.h"
#include "sim/simulator.h"
#include "ui_main_window.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::answerNextFileDialog;
using seamline::testing::sourcePath;
using seamline::testing::tempPath;
using seamline::testing::waitIdle;

namespace {

enum class Path { OpenCloud, OpenSession, LoadConfig, LoadCalibration };

struct GuiCase {
  const char* id;  // the row of docs/failure-catalogue.md
  Path path;
  const char* file;      // made in a temporary folder; "-" for a file that does not exist
  std::string contents;  // "@half:" + sample: its first half
  const char* message;   // a part of the error box's text
};

const std::string kPcdHead =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n";

// clang-format off
const std::vector<GuiCase> kCases = {
  {"workbench/open-cloud/empty", Path::OpenCloud, "empty.pcd", "", "empty"},
  {"workbench/open-cloud/garbage", Path::OpenCloud, "garbage.pcd", "\x7f" "ELF garbage\n\x01\x02", "not a valid PCD"},
  {"workbench/open-cloud/truncated", Path::OpenCloud, "half.pcd", "@half:tjoint_kinect.pcd", "cannot read"},
  {"workbench/open-cloud/huge-claim", Path::OpenCloud, "huge.pcd",
   "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2000000000\nHEIGHT 1\nPOINTS 2000000000\nDATA binary\n0123",
   "claims 2000000000 points"},
  {"workbench/open-cloud/bad-ply", Path::OpenCloud, "bad.ply",
   "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n",
   "not a valid PLY file"},
  {"workbench/open-cloud/unknown-format", Path::OpenCloud, "cloud.obj", "v 0 0 0\n", "unknown cloud format"},
  {"workbench/open-session/not-json", Path::OpenSession, "text.seamline", "clouds: tj.pcd\n", "not JSON"},
  {"workbench/open-session/other-version", Path::OpenSession, "v9.seamline", "{\"version\": 9, \"clouds\": [], \"lines\": []}", "version 9"},
  {"workbench/open-session/wrong-types", Path::OpenSession, "types.seamline", "{\"version\": 1, \"clouds\": 3, \"lines\": []}", "not a valid Seamline session"},
  {"workbench/open-session/bad-config", Path::OpenSession, "config.seamline",
   "{\"version\": 1, \"clouds\": [], \"lines\": [], \"config\": {\"merge\": {\"min_overlap\": -5}}}", "merge.min_overlap"},
  {"workbench/open-session/cloud-missing", Path::OpenSession, "gone.seamline",
   "{\"version\": 1, \"clouds\": [{\"path\": \"gone.pcd\", \"bytes\": 1, \"sha256\": \"00\"}], \"lines\": []}", "gone.pcd"},
  {"workbench/open-session/line-not-numbers", Path::OpenSession, "line.seamline",
   "{\"version\": 1, \"clouds\": [], \"lines\": [{\"id\": 1, \"p0\": [0, 0, \"x\"], \"p1\": [1, 0, 0]}]}", "lines[0].p0[2] must be a number"},
  {"workbench/load-config/not-yaml", Path::LoadConfig, "broken.yaml", "planes: [1, 2\n", "broken.yaml"},
  {"workbench/load-config/wrong-type", Path::LoadConfig, "type.yaml", "planes:\n  distance_threshold: thin\n", "planes.distance_threshold"},
  {"workbench/load-config/out-of-range", Path::LoadConfig, "range.yaml", "lines:\n  min_plane_angle_deg: -30\n", "lines.min_plane_angle_deg"},
  {"workbench/load-config/section-as-value", Path::LoadConfig, "section.yaml", "planes: 3\n", "planes"},
  {"workbench/load-calibration/not-rotation", Path::LoadCalibration, "skew.yaml",
   "rotation:\n  - [1, 1, 0]\n  - [0, 1, 0]\n  - [0, 0, 1]\ntranslation: [0, 0, 0]\n", "rotation"},
  {"workbench/load-calibration/no-translation", Path::LoadCalibration, "notrans.yaml",
   "rotation:\n  - [1, 0, 0]\n  - [0, 1, 0]\n  - [0, 0, 1]\n", "translation"},
  {"workbench/load-calibration/not-yaml", Path::LoadCalibration, "text.yaml", "rotation: [[1, 0\n", "text.yaml"},
};
// clang-format on

std::string slurp(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

long long mtimeNs(const QString& path) {
  struct stat st {};
  if (stat(path.toStdString().c_str(), &st) != 0) return -1;
  return static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
}

std::string configText(const Config& c) {
  std::string s;
  for (const auto& p : configParams()) s += p.key + "=" + formatParamValue(p.get(c)) + "\n";
  return s;
}

}  // namespace

class CatalogueTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }

 private slots:
  void initTestCase() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
    // A session with something to lose: a cloud, a detection, a calibration.
    answerNextFileDialog(sourcePath("data/samples/tjoint_kinect.pcd"));
    w().action("actionOpenCloud")->trigger();
    waitIdle(w());
    QVERIFY2(session().hasCloud(), qPrintable(w().lastError()));
    w().action("actionDetect")->trigger();
    waitIdle(w());
    QVERIFY2(session().result(), qPrintable(w().lastError()));
    const QString calib = tempPath("good-calib.yaml");
    {
      std::ofstream out(calib.toStdString());
      out << "rotation:\n  - [1, 0, 0]\n  - [0, 0, -1]\n  - [0, 1, 0]\ntranslation: [0.5, -0.2, 0.3]\nscale: 1\nrms: "
             "0.0004\n";
    }
    QVERIFY(w().workbench()->calibration()->load(calib));
  }

  void cleanupTestCase() { seamline::testing::closeMainWindow(window_); }

  void badInputLeavesTheSessionAsItWas_data() {
    QTest::addColumn<int>("index");
    for (std::size_t i = 0; i < kCases.size(); ++i) QTest::newRow(kCases[i].id) << int(i);
  }

  void badInputLeavesTheSessionAsItWas() {
    QFETCH(int, index);
    const GuiCase& c = kCases[static_cast<std::size_t>(index)];
    const bool exists = c.file[0] != '-';
    const QString file = tempPath(QString::fromLatin1(exists ? c.file : c.file + 1));
    if (exists) {
      std::string contents = c.contents;
      if (contents.rfind("@half:", 0) == 0) {
        const std::string whole = slurp(sourcePath("data/samples/" + QString::fromStdString(contents.substr(6))));
        contents = whole.substr(0, whole.size() / 2);
      }
      std::ofstream(file.toStdString(), std::ios::binary) << contents;
      const struct utimbuf old { 1000000000, 1000000000 };
      utime(file.toStdString().c_str(), &old);
    }
    const std::string bytesBefore = exists ? slurp(file) : std::string();
    const long long mtimeBefore = mtimeNs(file);

    session().markSaved();  // no unsaved-changes question in the way
    const auto cloud = session().cloud();
    const auto result = session().result();
    const std::size_t lines = session().lines().size();
    const std::string config = configText(w().workbench()->detection()->displayedConfig());
    const Eigen::Vector3d translation = session().calibration()->transform.translation;
    const int steps = session().undoStack()->count();
    const int logLength = w().logPanel()->text().size();

    switch (c.path) {
      case Path::OpenCloud:
        answerNextFileDialog(file);
        w().action("actionOpenCloud")->trigger();
        break;
      case Path::OpenSession:
        answerNextFileDialog(file);
        w().action("actionOpenSession")->trigger();
        break;
      case Path::LoadCalibration:
        answerNextFileDialog(file);
        w().action("actionLoadCalibration")->trigger();
        break;
      case Path::LoadConfig: {
        QPushButton* load = nullptr;
        for (auto* b : w().parametersPanel()->findChildren<QPushButton*>())
          if (b->text() == "Load...") load = b;
        QVERIFY(load);
        answerNextFileDialog(file);
        load->click();
        break;
      }
    }
    waitIdle(w());

    QMessageBox* box = seamline::testing::visibleMessageBox("errorBox");
    QVERIFY2(box, "an error box");
    const QString text = box->text();
    box->close();
    QApplication::processEvents();
    QVERIFY2(text.contains(QString::fromUtf8(c.message)), qPrintable(text));
    QVERIFY2(text.contains(QFileInfo(file).fileName()), qPrintable("names the file: " + text));
    const QString log = w().logPanel()->text().mid(logLength);
    QVERIFY2(log.contains("failed"), qPrintable("an error in the log: " + log));

    QCOMPARE(session().cloud(), cloud);
    QCOMPARE(session().result(), result);
    QCOMPARE(session().lines().size(), lines);
    QCOMPARE(configText(w().workbench()->detection()->displayedConfig()), config);
    QVERIFY(session().calibration());
    QVERIFY((session().calibration()->transform.translation - translation).norm() == 0);
    QCOMPARE(session().undoStack()->count(), steps);
    QCOMPARE(exists ? slurp(file) : std::string(), bytesBefore);
    QCOMPARE(mtimeNs(file), mtimeBefore);
  }

  // Cancel on a big cloud (4 M points) in each long stage of the detection: the
  // job ends soon after the click (a hang bound), and the session keeps its result.
  void cancelOnABigCloudEndsTheJob() {
    const QString big = tempPath("big-4m.pcd");
    {
      SimParams p;
      p.width = 2048;
      p.height = 2048;
      saveCloudPcd(sim::simulate("tjoint", p).cloud, big.toStdString());
    }
    session().markSaved();
    answerNextFileDialog(big);
    w().action("actionOpenCloud")->trigger();
    waitIdle(w());
    QVERIFY2(session().cloud() && session().cloud()->size() == 2048u * 2048u, qPrintable(w().lastError()));
    for (const QString stage : {"pass-through", "voxel grid", "planes", "inliers"}) {
      // The view's full render of the 4 M points now, not during the run: it holds the
      // UI thread for seconds under load, and a stage's progress delivered after that
      // could arrive when the run has already finished (then nothing is left to cancel).
      w().view()->renderFull();
      QElapsedTimer clock;
      qint64 cancelledAt = -1, endedAt = -1;
      JobOutcome outcome;
      auto progress = connect(w().workbench()->jobs(), &JobGate::progressChanged, this, [&](double, const QString& s) {
        if (s == stage && cancelledAt < 0) {
          cancelledAt = clock.elapsed();
          w().action("actionCancel")->trigger();
        }
      });
      auto finished =
          connect(w().workbench()->jobs(), &JobGate::finished, this, [&](JobKind, const QString&, const JobOutcome& o) {
            endedAt = clock.elapsed();
            outcome = o;
          });
      const auto before = session().result();
      clock.start();
      w().action("actionDetect")->trigger();
      waitIdle(w());
      disconnect(progress);
      disconnect(finished);
      QVERIFY2(cancelledAt >= 0, qPrintable("never reached " + stage));
      QCOMPARE(int(outcome.status), int(JobOutcome::Status::Cancelled));
      QCOMPARE(session().result(), before);
      const qint64 latency = endedAt - cancelledAt;
      qInfo("cancel in %s: the job ended %lld ms after the click", qPrintable(stage), latency);
      // A hang check, not a timing: the machines are noisy. The latency is printed
      // here and measured by bench_cancel (docs/benchmarks.md, "Cancel latency": at
      // most 0.35 s in the engine on 4 M points at load 7.5 on 2 cores): 3 s is
      // about ten times that, a bound against a cancel that is never seen.
      QVERIFY2(latency < 3000, qPrintable(QString("%1 ms in %2").arg(latency).arg(stage)));
    }
  }

  // The page lists every case of this table.
  void everyCaseIsInTheCatalogue() {
    const std::string page = slurp(sourcePath("docs/failure-catalogue.md"));
    QVERIFY(!page.empty());
    for (const auto& c : kCases) QVERIFY2(page.find(std::string("`") + c.id + "`") != std::string::npos, c.id);
  }
};

SEAMLINE_GUI_TEST_MAIN(CatalogueTest)
#include "test_catalogue.moc"

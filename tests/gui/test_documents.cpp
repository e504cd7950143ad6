// Opening documents as an operator does (QtTest, under xvfb-run): the
// unsaved-changes question comes once the new file has loaded, never for a file
// that cannot be read; a session whose cloud moved asks where it is; a cloud in
// millimetres opens in metres only when the operator says so (the command
// line's --scale 0.001), as one loading policy for both programs.
#include <QAction>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QTest>

#include <fstream>
#include <memory>

#include "app/panels/log_panel.h"
#include "app/workbench.h"
#include "core/cloud_io.h"
#include "gui/gui_support.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::answerNextFileDialog;
using seamline::testing::answerNextMessageBox;
using seamline::testing::sourcePath;
using seamline::testing::tempPath;
using seamline::testing::waitIdle;

namespace {
const char* kCorner = "data/samples/corner_kinect.pcd";
const char* kTJoint = "data/samples/tjoint_kinect.pcd";
}  // namespace

class DocumentsTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }

  void openAndDetect(const QString& path) {
    w().workbench()->documents()->openClouds({path});
    waitIdle(w());
    w().workbench()->detection()->detect();
    waitIdle(w());
    QVERIFY2(session().result(), qPrintable(w().lastError()));
    QVERIFY(session().isModified());
  }

 private slots:
  void init() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
  }

  void cleanup() { seamline::testing::closeMainWindow(window_); }

  // File > Open asked "save the changes?" before it knew the new file could be
  // read: a broken file cost the question and nothing else. Now the question
  // comes after the load, and only then.
  void theUnsavedQuestionComesOnceTheFileHasLoaded() {
    openAndDetect(sourcePath(kCorner));
    const auto cloud = session().cloud();
    const QString broken = tempPath("broken.pcd");
    std::ofstream(broken.toStdString()) << "VERSION 0.7\nFIELDS x y z\nPOINTS 100\nDATA binary\nxx";
    QString question;
    answerNextMessageBox("unsavedBox", QMessageBox::Cancel, &question);
    answerNextFileDialog(broken);
    w().action("actionOpenCloud")->trigger();
    waitIdle(w());
    QVERIFY2(question.isEmpty(), qPrintable("asked for a file that cannot be read: " + question));
    QVERIFY(w().lastError().contains("broken.pcd"));
    QCOMPARE(session().cloud(), cloud);
    // A good file: the question, Cancel keeps the session (and says so).
    answerNextFileDialog(sourcePath(kTJoint));
    w().action("actionOpenCloud")->trigger();
    waitIdle(w());
    QVERIFY(question.contains("unsaved"));
    QCOMPARE(session().cloud(), cloud);
    QVERIFY(w().logPanel()->text().contains("Not opened: the session stays as it was"));
    // Discard: replaced.
    answerNextMessageBox("unsavedBox", QMessageBox::Discard);
    answerNextFileDialog(sourcePath(kTJoint));
    w().action("actionOpenCloud")->trigger();
    waitIdle(w());
    QVERIFY(session().cloud() != cloud);
    QVERIFY(!session().result());
  }

  // A session whose cloud was moved: the operator is asked where it is; the
  // session opens with it, its lines back, and unsaved (the path changed).
  void aMissingCloudOfASessionIsLocatedByHand() {
    const QString folder = tempPath("moved");
    QDir().mkpath(folder);
    const QString cloud = folder + "/corner.pcd";
    QVERIFY(QFile::copy(sourcePath(kCorner), cloud));
    openAndDetect(cloud);
    const std::size_t lines = session().lines().size();
    const QString file = folder + "/corner.seamline";
    QVERIFY(w().workbench()->documents()->saveSession(file));
    const QString moved = folder + "/elsewhere.pcd";
    QVERIFY(QFile::rename(cloud, moved));
    seamline::testing::closeMainWindow(window_);
    window_ = seamline::testing::showMainWindow();
    answerNextFileDialog(moved);
    w().workbench()->documents()->openSession(file);
    waitIdle(w());
    QVERIFY2(session().result(), qPrintable(w().lastError()));
    QCOMPARE(session().sources().front().path, moved);
    QCOMPARE(session().lines().size(), lines);
    QVERIFY(session().isModified());
    QVERIFY(w().logPanel()->text().contains("is not where the session says"));
    // Not located (the dialog cancelled): the session does not open, and says which cloud.
    QVERIFY(QFile::rename(moved, folder + "/gone.pcd"));
    seamline::testing::closeMainWindow(window_);
    window_ = seamline::testing::showMainWindow();
    answerNextFileDialog(QString());
    w().workbench()->documents()->openSession(file);
    waitIdle(w());
    QVERIFY(!session().hasCloud());
    QVERIFY2(w().lastError().contains("corner.pcd"), qPrintable(w().lastError()));
  }

  // The workbench scaled millimetre clouds silently; the command line refuses
  // them without --scale 0.001. One policy: asked, and refused unless confirmed.
  void aMillimetreCloudOpensInMetresOnlyWhenConfirmed() {
    PointCloud mm = loadCloud(sourcePath(kCorner).toStdString());
    const PointCloud metres = mm;
    for (auto& p : mm.points) p *= 1000.0f;
    const QString file = tempPath("corner-mm.pcd");
    saveCloudPcd(mm, file.toStdString());
    QString why;
    answerNextMessageBox("scaleBox", QMessageBox::Cancel, &why);
    w().workbench()->documents()->openClouds({file});
    waitIdle(w());
    QVERIFY2(why.contains("millimetres"), qPrintable(why));
    QVERIFY(!session().hasCloud());
    QVERIFY(w().lastError().contains("corner-mm.pcd"));
    answerNextMessageBox("scaleBox", QMessageBox::Yes);
    w().workbench()->documents()->openClouds({file});
    waitIdle(w());
    QVERIFY2(session().hasCloud(), qPrintable(w().lastError()));
    for (std::size_t i = 0; i < metres.size(); i += 997)
      if (isFinite(metres.points[i])) QVERIFY((session().cloud()->points[i] - metres.points[i]).norm() < 1e-6f);
    QVERIFY(w().logPanel()->text().contains("scaled by 0.001"));
    // Without questions (--screenshot), refused as on the command line.
    w().setInteractiveErrors(false);
    w().workbench()->documents()->openClouds({file});
    waitIdle(w());
    QVERIFY2(w().lastError().contains("millimetres"), qPrintable(w().lastError()));
  }

  // A millimetre cloud opened in metres ("Yes, scale it") kept no scale in its
  // session: the saved session (and its recovery file) could not be opened
  // ("looks like it is in millimetres"). The scale is stored per cloud.
  void aMillimetreCloudsSessionReopensInMetres() {
    PointCloud mm = loadCloud(sourcePath(kCorner).toStdString());
    const PointCloud metres = mm;
    for (auto& p : mm.points) p *= 1000.0f;
    const QString file = tempPath("corner-mm.pcd");
    saveCloudPcd(mm, file.toStdString());
    answerNextMessageBox("scaleBox", QMessageBox::Yes);
    w().workbench()->documents()->openClouds({file});
    waitIdle(w());
    QVERIFY2(session().hasCloud(), qPrintable(w().lastError()));
    QCOMPARE(w().workbench()->documents()->sessionData().clouds.at(0).scale, 0.001);  // what the autosave writes
    const QString saved = tempPath("corner-mm.seamline");
    QVERIFY(w().workbench()->documents()->saveSession(saved));
    seamline::testing::closeMainWindow(window_);
    window_ = seamline::testing::showMainWindow();
    QString asked;
    answerNextMessageBox("scaleBox", QMessageBox::Cancel, &asked);
    w().workbench()->documents()->openSession(saved);
    waitIdle(w());
    QVERIFY2(w().lastError().isEmpty(), qPrintable(w().lastError()));
    QVERIFY2(asked.isEmpty(), qPrintable("asked again: " + asked));
    QVERIFY(session().hasCloud());
    QCOMPARE(session().cloud()->size(), metres.size());
    for (std::size_t i = 0; i < metres.size(); i += 997)
      if (isFinite(metres.points[i])) QVERIFY((session().cloud()->points[i] - metres.points[i]).norm() < 1e-6f);
    QCOMPARE(session().sources().at(0).scale, 0.001);  // and saved so again
  }

  // Two captures of one part that were not registered into one frame (the second
  // 3 m off the first) share almost nothing: the workbench warns of it in the log
  // and the status bar, as seamline-cli detect-edges does on stderr; the same
  // capture twice (registered) gives no warning.
  void unregisteredCloudsOpenedTogetherAreWarnedOf() {
    PointCloud moved = loadCloud(sourcePath(kCorner).toStdString());
    for (auto& p : moved.points) p.x() += 3.0f;
    const QString b = tempPath("unregistered.pcd");
    saveCloudPcd(moved, b.toStdString());
    w().workbench()->documents()->openClouds({sourcePath(kCorner), sourcePath(kCorner)});
    waitIdle(w());
    QVERIFY2(session().hasCloud(), qPrintable(w().lastError()));
    QVERIFY(!w().logPanel()->text().contains("overlaps the other clouds"));
    seamline::testing::closeMainWindow(window_);
    window_ = seamline::testing::showMainWindow();
    w().workbench()->documents()->openClouds({sourcePath(kCorner), b});
    waitIdle(w());
    QCOMPARE(session().sources().size(), std::size_t(2));
    QCOMPARE(session().sources().at(1).path, b);
    const QString warning = "'" + b + "' overlaps the other clouds in only 0 % of its";
    QVERIFY2(w().logPanel()->text().contains(warning), qPrintable(w().logPanel()->text()));
    QVERIFY2(w().statusText().contains(warning), qPrintable(w().statusText()));
    QVERIFY(w().statusText().contains("are the clouds registered into one frame?"));
  }
};

SEAMLINE_GUI_TEST_MAIN(DocumentsTest)
#include "test_documents.moc"

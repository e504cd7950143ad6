// The 3D view rendered and compared with committed baselines within a
// tolerance: the corner sample with its seams in RGB from the sensor, and by
// plane from the top. A fixed view size and camera; Mesa renders under Xvfb.
#include <QVTKOpenGLNativeWidget.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <memory>

#include "app/session.h"
#include "app/view/cloud_actor.h"
#include "app/view/scene_view.h"
#include "core/cloud_io.h"
#include "edges/edge_pipeline.h"
#include "edit/line_set.h"
#include "gui/gui_support.h"
#include "gui/image_compare.h"

using namespace seamline;
using namespace seamline::app;

class RenderingTest : public QObject {
  Q_OBJECT

  std::unique_ptr<Session> session_;
  std::unique_ptr<SceneView> view_;

  // A fresh session and a 640 x 480 view showing `cloud`.
  void showCloud(std::shared_ptr<PointCloud> cloud) {
    session_ = std::make_unique<Session>();
    view_ = std::make_unique<SceneView>(session_.get());
    view_->setFixedSize(640, 480);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    session_->setClouds({}, std::move(cloud));
  }

  // The sample and its detection put straight into a session (no jobs: only the view is under test).
  void load(const QString& relative) {
    auto cloud = std::make_shared<PointCloud>(loadCloud(testing::sourcePath(relative).toStdString()));
    showCloud(cloud);
    Detection d;
    d.result = std::make_shared<edges::EdgeResult>(edges::runEdgePipeline(*cloud, d.config.edges));
    d.lines = edit::LineSet::fromDetection(*d.result, {});
    session_->openDetection(d);
  }

  // `seams`: also the seam pixels on their own (the whole image's 1 % would
  // not notice them gone).
  void check(const QString& name, bool seams = false) {
    const QImage image = view_->grabView();
    QCOMPARE(image.size(), QSize(640, 480) * view_->devicePixelRatioF());
    const testing::ImageComparison c = testing::compareWithBaseline(image, name);
    QVERIFY2(c.ok, qPrintable(c.message));
    if (!seams || qEnvironmentVariableIsSet("SEAMLINE_UPDATE_BASELINES")) return;
    const testing::ImageComparison s = testing::compareSeamsWithBaseline(image, name);
    qInfo("%s", qPrintable(s.message));
    QVERIFY2(s.ok, qPrintable(s.message));
  }

 private slots:
  void cleanup() {
    view_.reset();
    session_.reset();
  }

  void cornerSeamsFromTheSensor() {
    load("data/samples/corner_kinect.pcd");
    view_->setColorMode(ColorMode::Rgb);
    view_->applyPreset(ViewPreset::Sensor);
    check("corner_rgb_sensor", true);
  }

  // The seam check sees what the whole-image one does not: the same view with
  // the seams, ends and corners hidden passes the whole-image comparison's 1 %
  // (they cover about 0.5 % of it) but not the seams' own.
  void seamCheckFailsWithTheSeamsHidden() {
    load("data/samples/corner_kinect.pcd");
    view_->setColorMode(ColorMode::Rgb);
    view_->applyPreset(ViewPreset::Sensor);
    view_->setLayerVisible(Layer::Lines, false);
    const QImage image = view_->grabView();
    const testing::ImageComparison whole = testing::compareWithBaseline(image, "corner_rgb_sensor");
    const testing::ImageComparison seams = testing::compareSeamsWithBaseline(image, "corner_rgb_sensor");
    qInfo("whole image: %.2f %% differ; %s", 100 * whole.different_fraction, qPrintable(seams.message));
    QVERIFY2(!seams.ok, qPrintable(seams.message));
  }

  void cornerPlanesFromTheTop() {
    load("data/samples/corner_kinect.pcd");
    view_->setColorMode(ColorMode::Plane);
    view_->applyPreset(ViewPreset::Top);
    check("corner_planes_top");
  }

  void cornerPlanePatchesFromTheSide() {
    load("data/samples/corner_kinect.pcd");
    view_->setLayerVisible(Layer::Planes, true);
    view_->setLayerVisible(Layer::Cloud, false);
    view_->applyPreset(ViewPreset::Side);
    check("corner_plane_patches_side");
  }

  // At rest the cloud is drawn in pieces that wait for each other (Mesa would
  // otherwise queue hundreds of MB of binned points); the picture must be the
  // one a single draw of every point gives: the subset, grown to the whole
  // cloud, is that single draw.
  void cloudDrawnInPiecesIsTheSinglePicture() {
    const auto cloud = std::make_shared<const PointCloud>(
        loadCloud(testing::sourcePath("data/samples/tjoint_kinect.pcd").toStdString()));
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetBackground(0.1, 0.1, 0.12);
    auto window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetSize(640, 480);
    window->AddRenderer(renderer);
    CloudActor actor(renderer);
    actor.setCloud(cloud);
    const std::size_t n = actor.pointCount();
    QVERIFY2(n > 3 * CloudActor::kPiecePoints, "the sample must make several pieces");
    renderer->ResetCamera();
    auto pixels = [&] {
      window->Render();
      auto data = vtkSmartPointer<vtkUnsignedCharArray>::New();
      window->GetPixelData(0, 0, 639, 479, 0, data);
      return data;
    };
    actor.setLod(false);
    const auto pieces = pixels();
    actor.setLodCount(n);
    QCOMPARE(actor.lodCount(), n);
    actor.setLod(true);
    const auto single = pixels();
    QCOMPARE(pieces->GetNumberOfValues(), single->GetNumberOfValues());
    long lit = 0, differ = 0;
    const unsigned char* a = pieces->GetPointer(0);
    const unsigned char* b = single->GetPointer(0);
    for (vtkIdType i = 0; i < pieces->GetNumberOfValues(); i += 3) {
      const bool background = b[i] < 40 && b[i + 1] < 40 && b[i + 2] < 45;
      lit += !background;
      differ += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
    }
    QVERIFY2(lit > 20000, qPrintable(QString("only %1 pixels show points").arg(lit)));
    QVERIFY2(differ == 0, qPrintable(QString("%1 of %2 lit pixels differ").arg(differ).arg(lit)));
  }

  // At rest the view draws the whole cloud in pieces across renders, taking
  // input between them (issue 26), and what it shows at the end is the picture
  // of one render: the pieces accumulate, the seams are drawn over them last.
  // Input in the middle abandons the drawing for the subset.
  void cloudDrawnAcrossRendersIsTheOnePicture() {
    load("data/samples/tjoint_kinect.pcd");
    QVERIFY(session_->lines().size() > 0);
    view_->applyPreset(ViewPreset::Sensor);
    vtkRenderWindow* window = view_->vtkWidget()->renderWindow();
    auto pixels = [&] {
      auto data = vtkSmartPointer<vtkUnsignedCharArray>::New();
      window->GetPixelData(0, 0, 639, 479, 0, data);
      return data;
    };
    view_->renderFull();
    const auto one = pixels();
    bool ranBetween = false;
    view_->renderAtRest(0.001);  // a piece a render, however fast the machine
    QVERIFY2(!view_->wholeCloudShown(), "the first render must not draw all of the cloud's pieces");
    QVERIFY2(!view_->vtkWidget()->updatesEnabled(), "the screen must keep its picture while the pieces accumulate");
    QTimer::singleShot(0, [&] { ranBetween = !view_->wholeCloudShown(); });
    QTRY_VERIFY(view_->wholeCloudShown());
    QVERIFY2(ranBetween, "no event was handled between the renders");
    QVERIFY2(view_->lastRestRenders() == static_cast<int>(view_->cloudActor()->pieceCount()),
             qPrintable(QString("%1 render(s)").arg(view_->lastRestRenders())));
    QVERIFY(view_->vtkWidget()->updatesEnabled());
    const auto accumulated = pixels();
    QCOMPARE(accumulated->GetNumberOfValues(), one->GetNumberOfValues());
    long differ = 0;
    for (vtkIdType i = 0; i < one->GetNumberOfValues(); ++i) differ += one->GetValue(i) != accumulated->GetValue(i);
    QVERIFY2(differ == 0, qPrintable(QString("%1 of %2 values differ").arg(differ).arg(one->GetNumberOfValues())));

    view_->renderAtRest(0.001);
    view_->setInteracting(true);  // the operator grabs the view mid-way
    QVERIFY(!view_->wholeCloudShown());
    QVERIFY(view_->cloudActor()->lod());
    view_->setInteracting(false);
    QTRY_VERIFY(view_->wholeCloudShown());
    QTRY_VERIFY(view_->vtkWidget()->updatesEnabled());

    // Someone else's render in the middle (a VTK widget's drag) gets the subset and the settle.
    view_->renderAtRest(0.001);
    window->Render();
    QVERIFY(view_->cloudActor()->lod());
    QVERIFY(view_->vtkWidget()->updatesEnabled());
    QTRY_VERIFY(view_->wholeCloudShown());

    // A cloud replaced while hidden: nothing is held, the new cloud is drawn when shown again.
    view_->renderAtRest(0.001);
    view_->hide();
    session_->setClouds({}, std::make_shared<PointCloud>(*session_->cloud()));
    QVERIFY(view_->vtkWidget()->updatesEnabled());
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    view_->requestRender();
    QTRY_VERIFY(view_->wholeCloudShown());
  }

  // Pixels where points show: those that differ from the view with the cloud
  // hidden (the background is a gradient).
  long covered() {
    const QImage with = view_->grabView();
    view_->setLayerVisible(Layer::Cloud, false);
    const QImage without = view_->grabView();
    view_->setLayerVisible(Layer::Cloud, true);
    long n = 0;
    for (int y = 0; y < with.height(); ++y)
      for (int x = 0; x < with.width(); ++x) {
        const QRgb a = with.pixel(x, y), b = without.pixel(x, y);
        n += std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))}) >
             30;
      }
    return n;
  }

  // A scan whose RGB field is all zero (many LiDAR and converted scans) would be
  // black points on the dark background: it is drawn by height.
  void allBlackRgbIsDrawnByHeight() {
    auto cloud =
        std::make_shared<PointCloud>(loadCloud(testing::sourcePath("data/samples/corner_kinect.pcd").toStdString()));
    QVERIFY(cloud->hasColor());
    for (Rgb& c : cloud->colors) c = Rgb{0, 0, 0};
    showCloud(cloud);
    view_->setColorMode(ColorMode::Rgb);
    view_->applyPreset(ViewPreset::Sensor);
    QVERIFY(!view_->cloudHasColor());
    QCOMPARE(view_->colorMode(), ColorMode::Height);
    const long shown = covered();
    QVERIFY2(shown > 30000, qPrintable(QString("only %1 pixels show points").arg(shown)));
  }

  // The sensor's view, closer by `factor`.
  void zoomIn(double factor) {
    view_->applyPreset(ViewPreset::Sensor);
    CameraState c = view_->cameraState();
    for (int k = 0; k < 3; ++k) c.position[k] = c.focal_point[k] + factor * (c.position[k] - c.focal_point[k]);
    view_->setCameraState(c);
  }

  // LiDAR-like rows about 14 mm apart (every 10th row of a Kinect capture): the
  // automatic point size grows with the spacing (4-5 mm, the area a point stands
  // for) so the parts read as surfaces,
  // while a dense capture keeps the 2 px of the baselines.
  void sparseScanGetsBiggerPoints() {
    const PointCloud dense = loadCloud(testing::sourcePath("data/samples/tjoint_kinect.pcd").toStdString());
    QVERIFY(dense.height > 1);
    auto rows = std::make_shared<PointCloud>();
    for (std::uint32_t v = 0; v < dense.height; v += 10)
      for (std::uint32_t u = 0; u < dense.width; ++u) {
        const std::size_t i = std::size_t(v) * dense.width + u;
        if (!isFinite(dense.points[i])) continue;
        rows->points.push_back(dense.points[i]);
        rows->colors.push_back(dense.colors[i]);
      }
    rows->width = static_cast<std::uint32_t>(rows->points.size());
    rows->height = 1;
    showCloud(std::make_shared<PointCloud>(dense));
    zoomIn(0.3);
    view_->grabView();
    QVERIFY(view_->automaticPointSize());
    QCOMPARE(view_->pointSize(), 2.0);
    showCloud(rows);
    zoomIn(0.3);
    const long automatic = covered();
    const double size = view_->pointSize();
    view_->setPointSize(2);
    const long fixed = covered();
    qInfo("automatic %.0f px: %ld pixels show points; 2 px: %ld", size, automatic, fixed);
    QVERIFY2(size >= 3, qPrintable(QString("%1 px").arg(size)));
    QVERIFY2(automatic > 1.5 * fixed, qPrintable(QString("%1 against %2 pixels").arg(automatic).arg(fixed)));
  }

  void tjointHeightWithoutLines() {
    load("data/samples/tjoint_kinect.pcd");
    view_->setColorMode(ColorMode::Height);
    view_->setLayerVisible(Layer::Lines, false);
    view_->applyPreset(ViewPreset::Front);
    check("tjoint_height_front");
  }
};

SEAMLINE_GUI_TEST_MAIN(RenderingTest)
#include "test_rendering.moc"

#include "app/part_report.h"

#include <QBuffer>
#include <QFileInfo>
#include <QPageSize>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextDocument>

#include <cmath>

#include "app/panels/joint_text.h"
#include "app/panels/torch_box.h"
#include "app/seam_paths.h"
#include "app/session.h"
#include "app/torch_check.h"
#include "core/errors.h"

namespace seamline::app {

namespace {

QString esc(const QString& s) { return s.toHtmlEscaped(); }
QString num(double v, int decimals = 1) { return QString::number(v, 'f', decimals); }

QString seamsTable(const ReportInput& in) {
  QString h =
      "<h2>Seams</h2><table border='1' cellspacing='0' cellpadding='3'><tr><th>Seam</th><th>Type</th>"
      "<th>Joint</th><th>Length mm</th><th>Fit-up</th><th>Clearance</th><th>Work / travel \u00b0</th></tr>";
  int kept = 0;
  for (const auto& l : in.session->lines().lines()) {
    if (!l.kept) continue;
    ++kept;
    const SeamTorch* t = in.torch ? in.torch->find(l.uid) : nullptr;
    const poses::SeamSettings s = in.session->weld().forSeam(l.uid);
    const QString clearance = t ? clearanceSummary(*t, in.torch->clearance) : QObject::tr("not checked");
    const bool flagged = t && t->checked && !t->clearance.flagged.empty();
    h += QString(
             "<tr><td>%1</td><td>%2</td><td>%3</td><td align='right'>%4</td><td>%5</td><td%6>%7</td>"
             "<td align='right'>%8 / %9</td></tr>")
             .arg(esc(QString::fromStdString(edit::lineLabel(l.uid))), esc(QString::fromStdString(edit::lineKind(l))),
                  esc(jointText(l)), num(l.length() * 1000), esc(fitUpText(l)), flagged ? " style='color:#a00000'" : "",
                  esc(clearance), num(s.pose.work_angle_deg), num(s.pose.travel_angle_deg));
  }
  int keptPaths = 0;
  for (const auto& p : in.session->paths()) {
    if (!p.kept) continue;
    ++keptPaths;
    const poses::SeamSettings s = in.session->weld().forSeam(pathSeamKey(p.id));
    const SeamTorch* t = in.torch ? in.torch->find(pathSeamKey(p.id)) : nullptr;
    const QString clearance = t ? clearanceSummary(*t, in.torch->clearance) : QObject::tr("not checked");
    const bool flagged = t && t->checked && !t->clearance.flagged.empty();
    h += QString(
             "<tr><td>%1</td><td>%2</td><td>%3</td><td align='right'>%4</td><td></td><td%5>%6</td>"
             "<td align='right'>%7 / %8</td></tr>")
             .arg(esc(QString::fromStdString(pathLabel(p))), esc(QString::fromStdString(pathKind(p))),
                  isCurve(p) ? QObject::tr("pipe to plate") : QObject::tr("colour-marked"),
                  num(pathLength(p.points) * 1000), flagged ? " style='color:#a00000'" : "", esc(clearance),
                  num(s.pose.work_angle_deg), num(s.pose.travel_angle_deg));
  }
  h += "</table>";
  h += QObject::tr("<p>Kept: %1 of the %2 lines found.</p>").arg(kept).arg(in.session->lines().size());
  if (!in.session->paths().empty())
    h += QObject::tr("<p>Kept: %1 of the %2 paths (curved seams, colour paths).</p>")
             .arg(keptPaths)
             .arg(in.session->paths().size());
  return h;
}

QString calibrationSection(const Session& s) {
  QString h = "<h2>Calibration</h2>";
  if (s.cloudInRobotFrame()) return h + QObject::tr("<p>The cloud is in the robot base (merged from robot poses).</p>");
  if (!s.calibration()) return h + QObject::tr("<p>None applied: the seams are in the sensor frame.</p>");
  const calib::CalibrationFile& c = *s.calibration();
  h += QObject::tr("<p>%1: rms %2 mm over a span of %3 mm, scale %4.</p>")
           .arg(esc(s.calibrationPath()), num(c.rms * 1000, 2), num(c.span * 1000, 0),
                QString::number(c.transform.scale, 'g', 8));
  if (c.pairs.empty()) return h;
  h += "<table border='1' cellspacing='0' cellpadding='3'><tr><th>Pair</th><th>Residual mm</th>"
       "<th>Leave-one-out mm</th><th></th></tr>";
  for (std::size_t i = 0; i < c.pairs.size(); ++i)
    h += QString("<tr><td>%1</td><td align='right'>%2</td><td align='right'>%3</td><td>%4</td></tr>")
             .arg(i + 1)
             .arg(num(c.pairs[i].error * 1000, 2), num(c.pairs[i].leave_one_out_error * 1000, 2),
                  c.pairs[i].suspicious ? QObject::tr("suspicious") : QString());
  return h + "</table>";
}

QString torchSection(const ReportInput& in) {
  const WeldSettings& w = in.session->weld();
  const TorchParams& t = in.session->config().torch;
  QString h = "<h2>Torch</h2>";
  h += QObject::tr(
           "<p>Every seam: work %1\u00b0, travel %2\u00b0, a pose every %3 mm, approach %4 mm, retreat %5 mm. "
           "%6 seams have settings of their own (listed above).</p>")
           .arg(num(w.defaults.work_angle_deg), num(w.defaults.travel_angle_deg), num(w.defaults.step * 1000),
                num(w.defaults.standoff * 1000), num(w.defaults.retreat() * 1000))
           .arg(w.seams.size());
  h += QObject::tr(
           "<p>Program: %1, tool %2, work object %3, weld speed %4 mm/s. Torch model: nozzle %5 mm across, "
           "%6 mm long, %7 mm from the tool centre point, body %8 mm across; clearance %9 mm.</p>")
           .arg(esc(QString::fromStdString(w.program.name)), esc(QString::fromStdString(w.program.tool)),
                esc(QString::fromStdString(w.program.wobj)), num(w.program.weld_speed * 1000),
                num(2 * t.nozzle_radius * 1000), num(t.nozzle_length * 1000), num(t.tip_distance * 1000),
                num(2 * t.body_radius * 1000), num(t.clearance * 1000));
  return h;
}

QByteArray png(const QImage& image) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  image.save(&buffer, "PNG");
  return bytes;
}

}  // namespace

QString reportHtml(const ReportInput& in, const QString& image_src) {
  const Session& s = *in.session;
  QString clouds;
  for (const auto& c : s.sources()) clouds += (clouds.isEmpty() ? "" : ", ") + esc(c.path);
  QString h = "<html><head><meta charset='utf-8'><title>Seamline part report</title></head><body>";
  h += QObject::tr("<h1>Seamline part report</h1><p>%1<br>Session: %2<br>Clouds: %3</p>")
           .arg(esc(in.created), s.filePath().isEmpty() ? QObject::tr("not saved") : esc(s.filePath()), clouds);
  if (!in.view.isNull()) h += QString("<p><img src='%1' width='640'></p>").arg(image_src);
  h += seamsTable(in) + calibrationSection(s) + torchSection(in);
  return h + "</body></html>";
}

void writeReport(const ReportInput& in, const QString& path) {
  if (!in.session || (in.session->lines().empty() && in.session->paths().empty()))
    throw Error("there is nothing to report: no seams were detected (Detect first)");
  if (path.trimmed().isEmpty()) throw Error("no file name was given for the report");
  QSaveFile file(path);  // atomic: an old report stays when anything fails
  if (!file.open(QIODevice::WriteOnly))
    throw Error("cannot write '" + path.toStdString() + "': " + file.errorString().toStdString());
  if (QFileInfo(path).suffix().compare("pdf", Qt::CaseInsensitive) == 0) {
    QTextDocument doc;
    doc.addResource(QTextDocument::ImageResource, QUrl("view.png"), in.view);
    doc.setHtml(reportHtml(in, "view.png"));
    QPdfWriter pdf(&file);
    pdf.setPageSize(QPageSize(QPageSize::A4));
    pdf.setResolution(150);
    pdf.setTitle("Seamline part report");
    doc.print(&pdf);
  } else {
    file.write(reportHtml(in, "data:image/png;base64," + QString::fromLatin1(png(in.view).toBase64())).toUtf8());
  }
  if (!file.commit()) throw Error("cannot write '" + path.toStdString() + "': " + file.errorString().toStdString());
}

}  // namespace seamline::app

// The catalogue of bad inputs (docs/failure-catalogue.md), command line part:
// one table, one row per case. Every case runs seamline-cli as a user would and
// checks what the catalogue promises: the exit code (1 for the input, 2 for the
// command line), a message that says what is wrong, no signal and no crash
// report, and every existing output exactly as it was (bytes and mtime), with
// no file left behind. A test also keeps the page and the table in step.
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/stat.h>
#include <utime.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "e2e/cli_run.h"

namespace {

using seamline::e2e::CliRun;
using seamline::e2e::slurp;
using seamline::e2e::write;

struct Case {
  std::string id;                            // the row of docs/failure-catalogue.md
  std::string args;                          // {D}: the case's folder, {S}: data/samples, {OUT}/{JSON}: guarded outputs
  std::map<std::string, std::string> files;  // made in {D} first; "@half:" + sample: its first half
  int exit;
  std::string message;  // a part of the message on stderr
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.id; }

const std::string kPcdHead =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n";
const std::string kHugeClaim =
    "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2000000000\nHEIGHT 1\nPOINTS 2000000000\n"
    "DATA binary\n0123456789";
const std::string kHugePly =
    "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\nproperty float z\n"
    "end_header\n1 2 3\n";
// A plate of 30 x 30 points 10 apart, 1000 away: a part measured in millimetres.
std::string millimetreGrid() {
  std::string s;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) s += std::to_string(i * 10) + " " + std::to_string(j * 10) + " 1000\n";
  return s;
}
const std::string kLinesHead = "# seamline lines v1\n# frame: sensor\n";
const std::string kRecordingYaml = "depth: {width: 4, height: 3, fx: 5, fy: 5, cx: 2, cy: 1.5}\ndepth_scale: 0.001\n";
// Hand-eye inputs (issue 25): pose pairs, flange poses, the hand-eye YAML.
const std::string kPoseRow = "0.5,0.1,0.4,1,0,0,0,0,0,0.5,1,0,0,0\n";
// Four flange poses turned about one axis (z) by 0, 20, 40, 60 deg.
const std::string kOneAxisPairs =
    "0.5,0.1,0.4,1,0,0,0,0,0,0.5,1,0,0,0\n0.5,0.1,0.4,0.984808,0,0,0.173648,0,0,0.5,1,0,0,0\n"
    "0.5,0.1,0.4,0.939693,0,0,0.342020,0,0,0.5,1,0,0,0\n0.5,0.1,0.4,0.866025,0,0,0.500000,0,0,0.5,1,0,0,0\n";
const std::string kFlange2 = "fx,fy,fz,fqw,fqx,fqy,fqz\n0.5,0.1,0.4,1,0,0,0\n0.6,0.1,0.4,1,0,0,0\n";
const std::string kEyeInHand =
    "kind: eye_in_hand\nrotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\ntranslation: [0, 0, 0.1]\n";
const std::string kColour640 = "width: 640\nheight: 480\nfx: 525\nfy: 525\ncx: 319.5\ncy: 239.5\n";
// A 4 x 4 grey PNG.
const std::string kTinyPng(
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x04\x00\x00\x00\x04\x08\x00\x00"
    "\x00\x00\x8c\x9a\xc1\xa2\x00\x00\x00\x0e\x49\x44\x41\x54\x78\x9c\x63\x68\x00\x02\x06\x54\x02\x00\x50\x14\x08"
    "\x01\x70\x25\xae\x3f\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82",
    71);

// clang-format off
const std::vector<Case> kCases = {
  // detect-edges: the cloud
  {"detect-edges/missing-cloud", "detect-edges {D}/none.pcd -o {OUT}", {}, 1, "cannot open"},
  {"detect-edges/empty-cloud", "detect-edges {D}/empty.pcd -o {OUT}", {{"empty.pcd", ""}}, 1, "empty"},
  {"detect-edges/garbage", "detect-edges {D}/g.pcd -o {OUT}", {{"g.pcd", "\x7f" "ELF garbage\n\x01\x02"}}, 1, "not a valid PCD"},
  {"detect-edges/truncated", "detect-edges {D}/t.pcd -o {OUT}", {{"t.pcd", "@half:tjoint_kinect.pcd"}}, 1, "cannot read"},
  {"detect-edges/huge-claim", "detect-edges {D}/h.pcd -o {OUT}", {{"h.pcd", kHugeClaim}}, 1, "claims 2000000000 points"},
  {"detect-edges/all-nan", "detect-edges {D}/n.pcd -o {OUT}", {{"n.pcd", kPcdHead + "nan nan nan\nnan nan nan\nnan nan nan\n"}}, 1, "no valid points"},
  {"detect-edges/no-plane", "detect-edges {D}/s.pcd -o {OUT}", {{"s.pcd", kPcdHead + "0 0 1\n0.01 0 1\n0 0.01 1\n"}}, 1, "no plane"},
  {"detect-edges/unknown-format", "detect-edges {D}/c.obj -o {OUT}", {{"c.obj", "v 0 0 0\n"}}, 1, "unknown cloud format"},
  {"detect-edges/cloud-is-folder", "detect-edges {D} -o {OUT}", {}, 1, "folder"},
  {"detect-edges/bad-ply", "detect-edges {D}/b.ply -o {OUT}", {{"b.ply", kHugePly}}, 1, "not a valid PLY file"},
  {"detect-edges/millimetres", "detect-edges {D}/mm.xyz -o {OUT}", {{"mm.xyz", millimetreGrid()}}, 1, "--scale 0.001"},
  // detect-edges: config and calibration
  {"detect-edges/config-missing", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --config {D}/none.yaml", {}, 1, "cannot open"},
  {"detect-edges/config-folder", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --config {D}", {}, 1, "is a folder"},
  {"detect-edges/config-not-yaml", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --config {D}/c.yaml", {{"c.yaml", "planes: [1, 2\n"}}, 1, "c.yaml"},
  {"detect-edges/config-wrong-type", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --config {D}/c.yaml", {{"c.yaml", "planes:\n  distance_threshold: thin\n"}}, 1, "planes.distance_threshold"},
  {"detect-edges/config-out-of-range", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --config {D}/c.yaml", {{"c.yaml", "merge:\n  min_overlap: -5\n"}}, 1, "merge.min_overlap"},
  {"detect-edges/config-section-as-value", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --config {D}/c.yaml", {{"c.yaml", "planes: 3\n"}}, 1, "planes"},
  {"detect-edges/config-inverted-range", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --config {D}/c.yaml", {{"c.yaml", "passthrough:\n  x: [0.5, -0.5]\n"}}, 1, "passthrough.x"},
  {"detect-edges/calibration-missing", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --calibration {D}/none.yaml", {}, 1, "cannot open"},
  {"detect-edges/calibration-not-rotation", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --calibration {D}/c.yaml",
   {{"c.yaml", "rotation:\n  - [1, 1, 0]\n  - [0, 1, 0]\n  - [0, 0, 1]\ntranslation: [0, 0, 0]\n"}}, 1, "rotation"},
  // detect-edges: outputs
  {"detect-edges/output-folder-missing", "detect-edges {S}/tjoint_kinect.pcd -o {D}/no/dir/l.txt --json {JSON}", {}, 1, "does not exist"},
  {"detect-edges/json-folder-missing", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --json {D}/no/dir/r.json", {}, 1, "does not exist"},
  {"detect-edges/output-is-folder", "detect-edges {S}/tjoint_kinect.pcd -o {D}", {}, 1, "is a folder"},
  {"detect-edges/output-is-input", "detect-edges {D}/in.xyz -o {D}/in.xyz", {{"in.xyz", "0 0 1\n"}}, 1, "own input"},
  {"detect-edges/two-outputs-one-file", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --json {OUT}", {}, 1, "same file"},
  // detect-edges: the command line
  {"detect-edges/no-output", "detect-edges {S}/tjoint_kinect.pcd", {}, 2, "-o"},
  {"detect-edges/unknown-option", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --fast", {}, 2, "--fast"},
  {"detect-edges/output-twice", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} -o {JSON}", {}, 2, "-o"},
  {"detect-edges/bad-scale", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --scale -1", {}, 2, "--scale"},
  // extract-seam
  {"extract-seam/no-colour", "extract-seam {D}/c.xyz -o {OUT}", {{"c.xyz", "0 0 1\n0.01 0 1\n0 0.01 1\n"}}, 1, "colour"},
  {"extract-seam/no-marker", "extract-seam {S}/tjoint_kinect.pcd -o {OUT} --hue 100:101 --sat 254:255", {}, 1, "no point has the marker's colour"},
  {"extract-seam/hue-not-a-range", "extract-seam {S}/usweep_d435.pcd -o {OUT} --hue red", {}, 2, "--hue"},
  {"extract-seam/inverted-sat", "extract-seam {S}/usweep_d435.pcd -o {OUT} --sat 200:100", {}, 2, "--sat"},
  {"extract-seam/hue-out-of-range", "extract-seam {S}/usweep_d435.pcd -o {OUT} --hue 0:400", {}, 2, "--hue"},
  {"extract-seam/json-folder-missing", "extract-seam {S}/usweep_d435.pcd -o {OUT} --json {D}/no/r.json --hue 30:50 --sat 80:255", {}, 1, "does not exist"},
  {"extract-seam/merged-with-calibration", "extract-seam {D}/m.pcd -o {OUT} --calibration {D}/c.yaml", {{"m.pcd", "# frame: robot\n" + kPcdHead + "0 0 1\n0.01 0 1\n0 0.01 1\n"}, {"c.yaml", "rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\ntranslation: [0, 0, 0]\n"}}, 1, "is in the robot base already"},
  // calibrate
  {"calibrate/missing-pairs", "calibrate {D}/none.csv -o {OUT}", {}, 1, "cannot open"},
  {"calibrate/two-pairs", "calibrate {D}/p.csv -o {OUT}", {{"p.csv", "0,0,1,1,2,3\n0.1,0,1,1.1,2,3\n"}}, 1, "at least 3 control points"},
  {"calibrate/collinear", "calibrate {D}/p.csv -o {OUT}", {{"p.csv", "0,0,1,1,2,3\n0.1,0,1,1.1,2,3\n0.2,0,1,1.2,2,3\n0.3,0,1,1.3,2,3\n"}}, 1, "collinear"},
  {"calibrate/not-a-number", "calibrate {D}/p.csv -o {OUT}", {{"p.csv", "0,0,1,1,2,3\n0,zero,1,1,2,3\n0.2,0,1,1.2,2,3\n"}}, 1, "line 2"},
  {"calibrate/json-folder-missing", "calibrate {D}/p.csv -o {OUT} --json {D}/no/r.json", {{"p.csv", "0,0,0,1,1,1\n1,0,0,2,1,1\n0,1,0,1,2,1\n0,0,1,1,1,2\n"}}, 1, "does not exist"},
  {"calibrate/no-output", "calibrate {D}/p.csv", {{"p.csv", "0,0,0,1,1,1\n"}}, 2, "-o"},
  // generate
  {"generate/unknown-scene", "generate teapot -o {OUT}", {}, 2, "teapot"},
  {"generate/negative-seed", "generate tjoint -o {OUT} --seed -5", {}, 2, "--seed"},
  {"generate/tiny-resolution", "generate tjoint -o {OUT} --resolution 10x10", {}, 2, "--resolution"},
  {"generate/elevation-out-of-range", "generate tjoint -o {OUT} --elevation 200", {}, 2, "--elevation"},
  {"generate/truth-folder-missing", "generate tjoint -o {OUT} --truth {D}/no/t.truth", {}, 1, "does not exist"},
  {"generate/config-out-of-range", "generate tjoint -o {OUT} --config {D}/c.yaml", {{"c.yaml", "sim:\n  outlier_rate: -3\n"}}, 1, "sim.outlier_rate"},
  // capture
  {"capture/no-backend", "capture -o {OUT}", {}, 2, "--backend"},
  {"capture/no-output", "capture --backend sim", {}, 2, "-o"},
  {"capture/zero-frames", "capture --backend sim --frames 0 -o {OUT}", {}, 2, "--frames"},
  {"capture/unknown-sim-scene", "capture --backend sim --device teapot -o {OUT}", {}, 1, "teapot"},
  {"capture/no-such-device", "capture --backend openni2 --device no-such-device -o {OUT}", {}, 1, "no-such-device"},
  {"capture/recording-missing", "capture --backend playback --input {D}/none -o {OUT}", {}, 1, "cannot open"},
  {"capture/recording-frame-missing", "capture --backend playback --input {D}/rec -o {OUT}",
   {{"rec/intrinsics.yaml", kRecordingYaml}, {"rec/associations.txt", "0.0 - depth/000000.png\n"}}, 1, "frame 1 of 1"},
  {"capture/recording-bad-index", "capture --backend playback --input {D}/rec -o {OUT}",
   {{"rec/intrinsics.yaml", kRecordingYaml}, {"rec/associations.txt", "zero\n"}}, 1, "bad line"},
  {"capture/record-not-empty", "capture --backend sim --frames 1 --record {D}/full -o {OUT}", {{"full/notes.txt", "mine\n"}}, 1, "not empty"},
  // poses
  {"poses/missing-input", "poses {D}/none.txt -o {OUT}", {}, 1, "cannot open"},
  {"poses/not-a-seam-file", "poses {D}/x.txt -o {OUT}", {{"x.txt", "ply\nformat ascii 1.0\n"}}, 1, "not a seamline lines, path or paths file"},
  {"poses/no-normals", "poses {D}/l.txt -o {OUT}", {{"l.txt", kLinesHead + "0 0 0 0.2 0 0\n"}}, 1, "no plane normals"},
  {"poses/nan", "poses {D}/l.txt -o {OUT}", {{"l.txt", kLinesHead + "0 0 0 nan 0 0 0 0 0 1 0 1 0 1 0.2\n"}}, 1, "not a number"},
  {"poses/unknown-format", "poses {D}/l.txt -o {OUT} --format kuka", {{"l.txt", kLinesHead}}, 2, "--format"},
  {"poses/step-zero", "poses {D}/l.txt -o {OUT} --step 0", {{"l.txt", kLinesHead}}, 2, "--step"},
  // handeye: pose pairs
  {"handeye/missing-pairs", "handeye --pairs {D}/none.csv -o {OUT}", {}, 1, "cannot open"},
  {"handeye/two-pairs", "handeye --pairs {D}/p.csv -o {OUT}", {{"p.csv", kPoseRow + kPoseRow}}, 1, "at least 3 pose pairs"},
  {"handeye/one-axis", "handeye --pairs {D}/p.csv -o {OUT}", {{"p.csv", kOneAxisPairs}}, 1, "two different axes"},
  {"handeye/no-rotation", "handeye --pairs {D}/p.csv -o {OUT}", {{"p.csv", kPoseRow + kPoseRow + kPoseRow}}, 1, "needs the flange to rotate"},
  {"handeye/non-unit-quaternion", "handeye --pairs {D}/p.csv -o {OUT}", {{"p.csv", "0.5,0.1,0.4,1.2,0,0,0,0,0,0.5,1,0,0,0\n"}}, 1, "quaternion has length 1.2"},
  {"handeye/nan", "handeye --pairs {D}/p.csv -o {OUT}", {{"p.csv", kPoseRow + "0.5,nan,0.4,1,0,0,0,0,0,0.5,1,0,0,0\n"}}, 1, "line 2: not a finite number"},
  {"handeye/wrong-columns", "handeye --pairs {D}/p.csv -o {OUT}", {{"p.csv", "0.5,0.1,0.4,1,0,0,0\n"}}, 1, "expected 14 columns"},
  {"handeye/millimetres", "handeye --pairs {D}/p.csv -o {OUT}", {{"p.csv", "500,100,400,1,0,0,0,0,0,0.5,1,0,0,0\n" + kOneAxisPairs}}, 1, "in metres"},
  {"handeye/output-is-input", "handeye --pairs {D}/p.csv -o {D}/p.csv", {{"p.csv", kOneAxisPairs}}, 1, "own input"},
  {"handeye/json-folder-missing", "handeye --pairs {D}/p.csv -o {OUT} --json {D}/no/r.json", {{"p.csv", kOneAxisPairs}}, 1, "does not exist"},
  // handeye: images
  {"handeye/images-folder-missing", "handeye --images {D}/none --flange-poses {D}/f.csv --intrinsics {D}/k.yaml -o {OUT}", {{"f.csv", kFlange2}, {"k.yaml", kColour640}}, 1, "is not a folder"},
  {"handeye/no-images", "handeye --images {D}/imgs --flange-poses {D}/f.csv --intrinsics {D}/k.yaml -o {OUT}", {{"imgs/notes.txt", "x\n"}, {"f.csv", kFlange2}, {"k.yaml", kColour640}}, 1, "has no images"},
  {"handeye/image-count-mismatch", "handeye --images {D}/imgs --flange-poses {D}/f.csv --intrinsics {D}/k.yaml -o {OUT}", {{"imgs/1.png", kTinyPng}, {"f.csv", kFlange2}, {"k.yaml", kColour640}}, 1, "has 1 images but"},
  {"handeye/no-intrinsics", "handeye --images {D}/imgs --flange-poses {D}/f.csv -o {OUT}", {{"imgs/1.png", kTinyPng}, {"f.csv", kFlange2}}, 1, "no intrinsics"},
  {"handeye/bad-intrinsics", "handeye --images {D}/imgs --flange-poses {D}/f.csv --intrinsics {D}/k.yaml -o {OUT}", {{"imgs/1.png", kTinyPng}, {"f.csv", kFlange2}, {"k.yaml", "fx: 525\n"}}, 1, "need width, height, fx"},
  {"handeye/image-not-an-image", "handeye --images {D}/imgs --flange-poses {D}/f.csv --intrinsics {D}/k.yaml -o {OUT}", {{"imgs/1.png", "garbage"}, {"imgs/2.png", kTinyPng}, {"f.csv", kFlange2}, {"k.yaml", kColour640}}, 1, "cannot read the image"},
  {"handeye/image-wrong-size", "handeye --images {D}/imgs --flange-poses {D}/f.csv --intrinsics {D}/k.yaml -o {OUT}", {{"imgs/1.png", kTinyPng}, {"imgs/2.png", kTinyPng}, {"f.csv", kFlange2}, {"k.yaml", kColour640}}, 1, "but the intrinsics are for 640x480"},
  {"handeye/board-in-too-few-images", "handeye --images {D}/imgs --flange-poses {D}/f.csv --intrinsics {D}/k.yaml -o {OUT}", {{"imgs/1.png", kTinyPng}, {"imgs/2.png", kTinyPng}, {"f.csv", kFlange2}, {"k.yaml", "{width: 4, height: 4, fx: 5, fy: 5, cx: 2, cy: 2}\n"}}, 1, "the board was found in 0 of 2 images"},
  // handeye: the command line
  {"handeye/no-input", "handeye -o {OUT}", {}, 2, "either --pairs"},
  {"handeye/pairs-and-images", "handeye --pairs {D}/p.csv --images {D} -o {OUT}", {}, 2, "either --pairs"},
  {"handeye/images-without-flange-poses", "handeye --images {D} -o {OUT}", {}, 2, "--images needs --flange-poses"},
  {"handeye/flange-poses-with-pairs", "handeye --pairs {D}/p.csv --flange-poses {D}/f.csv -o {OUT}", {}, 2, "--flange-poses goes with --images"},
  {"handeye/ambiguous-board", "handeye --images {D} --flange-poses {D}/f.csv --board 8x6:0.025 -o {OUT}", {}, 2, "180 deg"},
  {"handeye/unknown-method", "handeye --pairs {D}/p.csv -o {OUT} --method zhang", {}, 2, "--method"},
  {"handeye/no-output", "handeye --pairs {D}/p.csv", {}, 2, "-o"},
  // merge
  {"merge/missing-cloud", "merge {D}/a.pcd {D}/none.pcd --flange-poses {D}/f.csv --hand-eye {D}/h.yaml -o {OUT}", {{"a.pcd", kPcdHead + "0 0 1\n0.01 0 1\n0 0.01 1\n"}, {"f.csv", kFlange2}, {"h.yaml", kEyeInHand}}, 1, "cannot open"},
  {"merge/count-mismatch", "merge {D}/a.pcd --flange-poses {D}/f.csv --hand-eye {D}/h.yaml -o {OUT}", {{"a.pcd", kPcdHead + "0 0 1\n0.01 0 1\n0 0.01 1\n"}, {"f.csv", kFlange2}, {"h.yaml", kEyeInHand}}, 1, "1 clouds but"},
  {"merge/flange-poses-missing", "merge {D}/a.pcd --flange-poses {D}/none.csv --hand-eye {D}/h.yaml -o {OUT}", {{"a.pcd", kPcdHead + "0 0 1\n0.01 0 1\n0 0.01 1\n"}, {"h.yaml", kEyeInHand}}, 1, "cannot open"},
  {"merge/flange-non-unit-quaternion", "merge {D}/a.pcd --flange-poses {D}/f.csv --hand-eye {D}/h.yaml -o {OUT}", {{"a.pcd", kPcdHead + "0 0 1\n0.01 0 1\n0 0.01 1\n"}, {"f.csv", "0.5,0.1,0.4,0.5,0,0,0\n"}, {"h.yaml", kEyeInHand}}, 1, "quaternion has length 0.5"},
  {"merge/flange-nan", "merge {D}/a.pcd --flange-poses {D}/f.csv --hand-eye {D}/h.yaml -o {OUT}", {{"a.pcd", kPcdHead + "0 0 1\n0.01 0 1\n0 0.01 1\n"}, {"f.csv", "0.5,0.1,nan,1,0,0,0\n"}, {"h.yaml", kEyeInHand}}, 1, "line 1: not a finite number"},
  {"merge/not-a-hand-eye-file", "merge {D}/a.pcd --flange-poses {D}/f.csv --hand-eye {D}/h.yaml -o {OUT}", {{"a.pcd", kPcdHead + "0 0 1\n0.01 0 1\n0 0.01 1\n"}, {"f.csv", "0.5,0.1,0.4,1,0,0,0\n"}, {"h.yaml", "rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\ntranslation: [0, 0, 0]\n"}}, 1, "no hand-eye calibration"},
  {"merge/eye-to-hand", "merge {D}/a.pcd --flange-poses {D}/f.csv --hand-eye {D}/h.yaml -o {OUT}", {{"a.pcd", kPcdHead + "0 0 1\n0.01 0 1\n0 0.01 1\n"}, {"f.csv", "0.5,0.1,0.4,1,0,0,0\n"}, {"h.yaml", "kind: eye_to_hand\nrotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\ntranslation: [0, 0, 0]\n"}}, 1, "is an eye-to-hand calibration"},
  {"merge/already-merged", "merge {D}/m.pcd --flange-poses {D}/f.csv --hand-eye {D}/h.yaml -o {OUT}", {{"m.pcd", "VERSION 0.7\nFIELDS x y z vp_x vp_y vp_z\nSIZE 4 4 4 4 4 4\nTYPE F F F F F F\nCOUNT 1 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n0 0 1 0 0 0\n0 1 1 1 0 0\n"}, {"f.csv", "0.5,0.1,0.4,1,0,0,0\n"}, {"h.yaml", kEyeInHand}}, 1, "holds several views already"},
  {"merge/millimetres", "merge {D}/mm.xyz --flange-poses {D}/f.csv --hand-eye {D}/h.yaml -o {OUT}", {{"mm.xyz", millimetreGrid()}, {"f.csv", "0.5,0.1,0.4,1,0,0,0\n"}, {"h.yaml", kEyeInHand}}, 1, "--scale 0.001"},
  {"merge/output-is-input", "merge {D}/a.pcd --flange-poses {D}/f.csv --hand-eye {D}/h.yaml -o {D}/a.pcd", {{"a.pcd", kPcdHead + "0 0 1\n0.01 0 1\n0 0.01 1\n"}, {"f.csv", "0.5,0.1,0.4,1,0,0,0\n"}, {"h.yaml", kEyeInHand}}, 1, "own input"},
  {"merge/no-hand-eye", "merge {D}/a.pcd --flange-poses {D}/f.csv -o {OUT}", {}, 2, "--hand-eye"},
  {"merge/no-clouds", "merge --flange-poses {D}/f.csv --hand-eye {D}/h.yaml -o {OUT}", {}, 2, "CLOUD"},
  {"merge/bad-icp-distance", "merge {D}/a.pcd --flange-poses {D}/f.csv --hand-eye {D}/h.yaml -o {OUT} --refine --icp-distance 0", {}, 2, "--icp-distance"},
  {"detect-edges/merged-with-calibration", "detect-edges {D}/m.pcd -o {OUT} --calibration {D}/c.yaml", {{"m.pcd", "# frame: robot\n" + kPcdHead + "0 0 1\n0.01 0 1\n0 0.01 1\n"}, {"c.yaml", "rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\ntranslation: [0, 0, 0]\n"}}, 1, "is in the robot base already"},
  {"detect-edges/calibration-eye-in-hand", "detect-edges {S}/tjoint_kinect.pcd -o {OUT} --calibration {D}/h.yaml", {{"h.yaml", kEyeInHand}}, 1, "is an eye-in-hand calibration"},
  // no command at all
  {"cli/no-command", "", {}, 2, "subcommand"},
  {"cli/unknown-command", "detect-seams x -o {OUT}", {}, 2, "unknown command 'detect-seams'"},
};
// clang-format on

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::set<std::string> listTree(const std::string& folder, const std::string& prefix = "") {
  std::set<std::string> names;
  DIR* d = opendir(folder.c_str());
  if (!d) return names;
  while (const dirent* e = readdir(d)) {
    const std::string n = e->d_name;
    if (n == "." || n == "..") continue;
    names.insert(prefix + n);
    struct stat st {};
    if (stat((folder + "/" + n).c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      for (const auto& inner : listTree(folder + "/" + n, prefix + n + "/")) names.insert(inner);
  }
  closedir(d);
  return names;
}

struct Snapshot {
  std::string bytes;
  long long mtime_ns = 0;
};

Snapshot snapshot(const std::string& path) {
  struct stat st {};
  stat(path.c_str(), &st);
  return {slurp(path), static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec};
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// The "what the user sees" cell of the case's row of docs/failure-catalogue.md.
std::string pageMessage(const std::string& id) {
  static const std::string page = slurp(std::string(SEAMLINE_SOURCE_DIR) + "/docs/failure-catalogue.md");
  const std::size_t row = page.find("\n| `" + id + "` |");
  if (row == std::string::npos) return {};
  const std::string line = page.substr(row + 1, page.find('\n', row + 1) - row - 1);
  std::vector<std::string> cells(1);
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cells.back() += line[++i];  // a | inside a cell
    } else if (line[i] == '|') {
      cells.emplace_back();
    } else {
      cells.back() += line[i];
    }
  }
  return cells.size() > 3 ? trim(cells[3]) : std::string();
}

// When the cell starts with a quote, the message's words in the order the page
// gives them ("..." stands for what varies: a path, a count); else nothing (a
// cell that describes the message rather than quotes it).
std::vector<std::string> quotedPieces(const std::string& cell) {
  if (cell.empty() || cell[0] != '`') return {};
  const std::string quote = cell.substr(1, cell.find('`', 1) - 1);
  std::vector<std::string> pieces;
  for (std::size_t from = 0;;) {
    const std::size_t dots = quote.find("...", from);
    const std::string piece = trim(quote.substr(from, dots == std::string::npos ? std::string::npos : dots - from));
    if (!piece.empty()) pieces.push_back(piece);
    if (dots == std::string::npos) return pieces;
    from = dots + 3;
  }
}

class Catalogue : public ::testing::TestWithParam<Case> {};

TEST_P(Catalogue, ClearMessageNoSignalOutputsUntouched) {
  const Case& c = GetParam();
  const std::string folder = seamline::e2e::dir("seamline-catalogue-") + "/" + replaceAll(c.id, "/", "_");
  ASSERT_EQ(mkdir(folder.c_str(), 0755), 0) << folder;
  for (const auto& [name, contents] : c.files) {
    const std::string path = folder + "/" + name;
    if (name.find('/') != std::string::npos) mkdir((folder + "/" + name.substr(0, name.find('/'))).c_str(), 0755);
    if (contents.rfind("@half:", 0) == 0) {
      const std::string whole = slurp(std::string(SEAMLINE_SOURCE_DIR) + "/data/samples/" + contents.substr(6));
      write(path, whole.substr(0, whole.size() / 2));
    } else {
      write(path, contents);
    }
  }
  // Outputs from an earlier run, a day old: a failed run must not touch them.
  const std::string out = folder + "/out.txt", json = folder + "/out.json";
  for (const auto& p : {out, json}) {
    write(p, "precious " + p + "\n");
    const struct utimbuf old { 1000000000, 1000000000 };
    utime(p.c_str(), &old);
  }
  const Snapshot outBefore = snapshot(out), jsonBefore = snapshot(json);
  const std::set<std::string> filesBefore = listTree(folder);

  std::string args = replaceAll(c.args, "{D}", folder);
  args = replaceAll(args, "{S}", std::string(SEAMLINE_SOURCE_DIR) + "/data/samples");
  args = replaceAll(args, "{OUT}", out);
  args = replaceAll(args, "{JSON}", json);
  // The CLI's own output goes next to the folder, not into it.
  const CliRun r = seamline::e2e::runCli(seamline::e2e::dir("seamline-catalogue-"), args);

  EXPECT_LT(r.code, 128) << "ended by a signal: " << r.err;
  EXPECT_EQ(r.code, c.exit) << r.err;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << "stderr: " << r.err;
  // The page quotes what the program prints: each quoted piece, in order.
  std::size_t at = 0;
  for (const std::string& piece : quotedPieces(pageMessage(c.id))) {
    const std::size_t found = r.err.find(piece, at);
    EXPECT_NE(found, std::string::npos) << "docs/failure-catalogue.md quotes '" << piece << "' for " << c.id
                                        << ", which stderr does not have (after what came before it): " << r.err;
    if (found != std::string::npos) at = found + piece.size();
  }
  for (const char* crash : {"terminate called", "Sanitizer", "runtime error", "Aborted", "Segmentation"})
    EXPECT_EQ(r.err.find(crash), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty() || c.exit == 2) << "no summary for a failed run: " << r.out;
  const Snapshot outAfter = snapshot(out), jsonAfter = snapshot(json);
  EXPECT_EQ(outAfter.bytes, outBefore.bytes);
  EXPECT_EQ(outAfter.mtime_ns, outBefore.mtime_ns);
  EXPECT_EQ(jsonAfter.bytes, jsonBefore.bytes);
  EXPECT_EQ(jsonAfter.mtime_ns, jsonBefore.mtime_ns);
  EXPECT_EQ(listTree(folder), filesBefore) << "a failed run leaves no file behind";
}

INSTANTIATE_TEST_SUITE_P(Cli, Catalogue, ::testing::ValuesIn(kCases), [](const ::testing::TestParamInfo<Case>& i) {
  std::string name = i.param.id;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
});

// Each case of the table is a row of the page (and the page lists no case the
// table does not run); the GUI's cases are checked by tests/gui/test_catalogue.cpp.
TEST(CatalogueDoc, ListsEveryCommandLineCase) {
  const std::string page = slurp(std::string(SEAMLINE_SOURCE_DIR) + "/docs/failure-catalogue.md");
  ASSERT_FALSE(page.empty());
  std::set<std::string> ids;
  for (const auto& c : kCases) {
    EXPECT_TRUE(ids.insert(c.id).second) << "duplicate id " << c.id;
    EXPECT_NE(page.find("`" + c.id + "`"), std::string::npos) << c.id << " is not in docs/failure-catalogue.md";
  }
  // The first cell of a row is its case.
  for (std::size_t at = page.find("\n| `"); at != std::string::npos; at = page.find("\n| `", at + 4)) {
    const std::size_t end = page.find('`', at + 4);
    const std::string id = page.substr(at + 4, end - at - 4);
    if (id.rfind("workbench/", 0) == 0) continue;
    EXPECT_TRUE(ids.count(id)) << "the page lists '" << id << "', which the table does not run";
  }
}

}  // namespace

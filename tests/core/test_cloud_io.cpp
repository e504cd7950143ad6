#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <limits>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include "core/cloud_io.h"
#include "core/errors.h"

namespace seamline {
namespace {

std::string tmp(const std::string& name) { return ::testing::TempDir() + "/" + name; }

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

PointCloud smallOrganized(bool colour) {
  PointCloud c;
  c.width = 3;
  c.height = 2;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 6; ++i) {
    c.points.emplace_back(0.1f * i, -0.2f * i, 0.5f + 0.01f * i);
    if (colour) c.colors.push_back(Rgb{static_cast<std::uint8_t>(10 * i), 20, static_cast<std::uint8_t>(250 - i)});
  }
  c.points[4] = Eigen::Vector3f(nan, nan, nan);
  c.sensor_origin = Eigen::Vector3f(0.1f, 0.2f, 0.3f);
  return c;
}

TEST(CloudIo, BinaryPcdRoundTripKeepsOrganizationColourAndNaN) {
  const PointCloud c = smallOrganized(true);
  saveCloudPcd(c, tmp("rt.pcd"));
  const PointCloud r = loadCloud(tmp("rt.pcd"));
  EXPECT_EQ(r.width, 3u);
  EXPECT_EQ(r.height, 2u);
  ASSERT_TRUE(r.hasColor());
  EXPECT_EQ(countFinite(r), 5u);
  EXPECT_FALSE(isFinite(r.points[4]));
  EXPECT_EQ(r.points[5], c.points[5]);
  EXPECT_EQ(r.colors[3].r, 30);
  EXPECT_EQ(r.colors[3].b, 247);
  EXPECT_NEAR(r.sensor_origin.y(), 0.2f, 1e-6);
}

TEST(CloudIo, ReadsAsciiPcdWithoutColour) {
  writeText(tmp("a.pcd"),
            "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n");
  const PointCloud r = loadCloud(tmp("a.pcd"));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_FALSE(r.hasColor());
  EXPECT_FLOAT_EQ(r.points[1].z(), 6.f);
}

TEST(CloudIo, ReadsBinaryCompressedPcdFromPcl) {
  pcl::PointCloud<pcl::PointXYZRGB> pc(4, 2);
  for (std::size_t i = 0; i < pc.size(); ++i) {
    pc[i].x = 0.01f * i;
    pc[i].y = 0.02f;
    pc[i].z = 0.7f;
    pc[i].r = 200;
    pc[i].g = static_cast<std::uint8_t>(i);
    pc[i].b = 5;
  }
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(tmp("bc.pcd"), pc), 0);
  const PointCloud r = loadCloud(tmp("bc.pcd"));
  EXPECT_EQ(r.width, 4u);
  EXPECT_EQ(r.height, 2u);
  ASSERT_TRUE(r.hasColor());
  EXPECT_FLOAT_EQ(r.points[3].x(), 0.03f);
  EXPECT_EQ(r.colors[6].g, 6);
  EXPECT_EQ(r.colors[6].r, 200);
}

// PCL as an independent writer: our readers must read what it writes, every way.
TEST(CloudIo, ReadsEveryPclEncoding) {
  pcl::PointCloud<pcl::PointXYZRGB> pc(40, 30);
  for (std::size_t i = 0; i < pc.size(); ++i) {
    pc[i].x = 0.001f * i;
    pc[i].y = -0.5f + 0.0001f * (i % 7);
    pc[i].z = (i % 11 == 0) ? std::numeric_limits<float>::quiet_NaN() : 0.8f;
    pc[i].r = static_cast<std::uint8_t>(i % 256);
    pc[i].g = 17;
    pc[i].b = static_cast<std::uint8_t>(255 - i % 256);
  }
  pcl::PCDWriter w;
  ASSERT_EQ(w.writeASCII(tmp("pa.pcd"), pc), 0);
  ASSERT_EQ(w.writeBinary(tmp("pb.pcd"), pc), 0);
  ASSERT_EQ(w.writeBinaryCompressed(tmp("pc.pcd"), pc), 0);
  ASSERT_EQ(pcl::io::savePLYFileBinary(tmp("pb.ply"), pc), 0);
  ASSERT_EQ(pcl::io::savePLYFileASCII(tmp("pa.ply"), pc), 0);
  for (const char* f : {"pa.pcd", "pb.pcd", "pc.pcd", "pb.ply", "pa.ply"}) {
    SCOPED_TRACE(f);
    const PointCloud r = loadCloud(tmp(f));
    ASSERT_EQ(r.size(), pc.size());
    ASSERT_TRUE(r.hasColor());
    for (std::size_t i : {1u, 77u, 1199u}) {
      EXPECT_NEAR(r.points[i].x(), pc[i].x, 1e-6);
      EXPECT_NEAR(r.points[i].y(), pc[i].y, 1e-6);
      EXPECT_EQ(r.colors[i].r, pc[i].r);
      EXPECT_EQ(r.colors[i].b, pc[i].b);
    }
    if (std::string(f).find(".pcd") != std::string::npos) {
      EXPECT_EQ(r.width, 40u);
      EXPECT_EQ(r.height, 30u);
      EXPECT_FALSE(isFinite(r.points[11]));
    }
  }
}

TEST(CloudIo, CorruptCompressedBodyIsAnError) {
  pcl::PointCloud<pcl::PointXYZ> pc(100, 1);
  for (std::size_t i = 0; i < pc.size(); ++i) pc[i] = pcl::PointXYZ(0.01f * i, 0.f, 1.f);
  pcl::PCDWriter().writeBinaryCompressed(tmp("cc.pcd"), pc);
  std::ifstream in(tmp("cc.pcd"), std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t k = all.size() - 40; k < all.size(); ++k) all[k] = static_cast<char>(0xff);
  std::ofstream(tmp("cc-bad.pcd"), std::ios::binary) << all;
  EXPECT_THROW(loadCloud(tmp("cc-bad.pcd")), Error);
}

TEST(CloudIo, ReadsAsciiPlyWithColour) {
  writeText(tmp("p.ply"),
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"
            "0 0 1 255 0 0\n1 0 1 0 255 0\n0 1 1 0 0 255\n");
  const PointCloud r = loadCloud(tmp("p.ply"));
  ASSERT_EQ(r.size(), 3u);
  ASSERT_TRUE(r.hasColor());
  EXPECT_EQ(r.colors[0].r, 255);
  EXPECT_EQ(r.colors[2].b, 255);
}

TEST(CloudIo, ReadsXyzTextWithAndWithoutColour) {
  writeText(tmp("c.xyz"), "# comment\nx y z\n0 0 1\n1,0,1\n0 1 1  # trailing\n");
  EXPECT_EQ(loadCloud(tmp("c.xyz")).size(), 3u);
  writeText(tmp("c6.xyz"), "0 0 1 10 20 30\n1 0 1 40 50 60\n");
  const PointCloud r = loadCloud(tmp("c6.xyz"));
  ASSERT_TRUE(r.hasColor());
  EXPECT_EQ(r.colors[1].g, 50);
}

// Values no float or byte can hold. Converting them with a plain cast is
// undefined behaviour (the asan preset's float-cast-overflow check stops at
// it); the readers say which point and value instead, or, for a colour that is
// not a number (an invalid point's, as some writers put it), read black.
std::string pcdWith(const std::string& fields, const std::string& types, const std::string& rows,
                    const std::string& viewpoint = "0 0 0 1 0 0 0") {
  std::string sizes, counts;
  const std::size_t n = std::count(types.begin(), types.end(), ' ') + 1;
  for (std::size_t i = 0; i < n; ++i) {
    sizes += i ? " 4" : "4";
    counts += i ? " 1" : "1";
  }
  const std::size_t points = std::count(rows.begin(), rows.end(), '\n');
  return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types + "\nCOUNT " + counts + "\nWIDTH " +
         std::to_string(points) + "\nHEIGHT 1\nVIEWPOINT " + viewpoint + "\nDATA ascii\n" + rows;
}

std::string loadError(const std::string& name, const std::string& bytes) {
  std::ofstream(tmp(name), std::ios::binary) << bytes;
  try {
    loadCloud(tmp(name));
  } catch (const Error& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(CloudIo, ValuesBeyondTheFloatRangeAreErrors) {
  const std::string beyond = "is beyond the range of a float";
  EXPECT_NE(
      loadError("big-ascii.pcd", pcdWith("x y z", "F F F", "0 0 1\n1e39 0 1\n")).find("point 2: x = 1e+39 " + beyond),
      std::string::npos);
  EXPECT_NE(loadError("big-neg.pcd", pcdWith("x y z", "F F F", "0 -1e300 1\n")).find("y = -1e+300 " + beyond),
            std::string::npos);
  // A double field in a binary body.
  std::string binary =
      "VERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nDATA binary\n";
  const double xyz[3] = {0, 0, 1e300};
  binary.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  EXPECT_NE(loadError("big-binary.pcd", binary).find("z = 1e+300 " + beyond), std::string::npos);
  // Infinity and NaN are no range error: they mark a point the sensor missed.
  std::ofstream(tmp("inf.pcd")) << pcdWith("x y z", "F F F", "inf 0 1\nnan nan nan\n0 0 1\n");
  EXPECT_EQ(countFinite(loadCloud(tmp("inf.pcd"))), 1u);

  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
      "property double z\nend_header\n";
  EXPECT_NE(loadError("big.ply", ply + "0 4e38 1\n").find("vertex 0: y = 4e+38 " + beyond), std::string::npos);
  std::string plyBinary =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\n"
      "property double y\nproperty double z\nend_header\n";
  const double big[3] = {-1e200, 0, 1};
  plyBinary.append(reinterpret_cast<const char*>(big), sizeof big);
  EXPECT_NE(loadError("big-binary.ply", plyBinary).find("x = -1e+200 " + beyond), std::string::npos);
  EXPECT_NE(loadError("big.xyz", "0 0 1\n0 0 1e39\n").find("line 2: z " + beyond), std::string::npos);
}

TEST(CloudIo, AViewpointMustBeNumbersWithinRange) {
  const std::string rows = "0 0 1\n";
  EXPECT_NE(loadError("vp-word.pcd", pcdWith("x y z", "F F F", rows, "0 zero 0 1 0 0 0")).find("VIEWPOINT 'zero'"),
            std::string::npos);
  EXPECT_NE(loadError("vp-big.pcd", pcdWith("x y z", "F F F", rows, "0 0 1e39 1 0 0 0")).find("VIEWPOINT 1e+39"),
            std::string::npos);
  EXPECT_NE(loadError("vp-nan.pcd", pcdWith("x y z", "F F F", rows, "nan 0 0 1 0 0 0")).find("VIEWPOINT nan"),
            std::string::npos);
  std::ofstream(tmp("vp.pcd")) << pcdWith("x y z", "F F F", rows, "0.5 -2 3e3 1 0 0 0");
  EXPECT_EQ(loadCloud(tmp("vp.pcd")).sensor_origin, Eigen::Vector3f(0.5f, -2.f, 3000.f));
}

TEST(CloudIo, APackedRgbWrittenAsANumberMustBeOne) {
  // 0xff8000 as an unsigned number, and -1 (every bit set) as a signed one.
  std::ofstream(tmp("rgb-u.pcd")) << pcdWith("x y z rgb", "F F F U", "0 0 1 16744448\n0 0 1 nan\n");
  const PointCloud u = loadCloud(tmp("rgb-u.pcd"));
  ASSERT_TRUE(u.hasColor());
  EXPECT_EQ(u.colors[0].r, 255);
  EXPECT_EQ(u.colors[0].g, 128);
  EXPECT_EQ(u.colors[0].b, 0);
  EXPECT_EQ(u.colors[1].r + u.colors[1].g + u.colors[1].b, 0);  // NaN: black
  std::ofstream(tmp("rgb-i.pcd")) << pcdWith("x y z rgb", "F F F I", "0 0 1 -1\n");
  EXPECT_EQ(loadCloud(tmp("rgb-i.pcd")).colors[0].b, 255);
  for (const char* bad : {"-1", "4294967296", "1.5", "1e300", "inf"}) {
    SCOPED_TRACE(bad);
    EXPECT_NE(loadError("rgb-bad.pcd", pcdWith("x y z rgb", "F F F U", std::string("0 0 1 ") + bad + "\n"))
                  .find("is not a packed colour"),
              std::string::npos);
  }
  EXPECT_NE(
      loadError("rgb-i-bad.pcd", pcdWith("x y z rgb", "F F F I", "0 0 1 2147483648\n")).find("not a packed colour"),
      std::string::npos);
  // A float-packed rgb (PCL's) that no float can hold.
  EXPECT_NE(loadError("rgb-f-bad.pcd", pcdWith("x y z rgb", "F F F F", "0 0 1 1e39\n")).find("rgb 1e+39 is beyond"),
            std::string::npos);
}

TEST(CloudIo, AColourChannelThatIsNotANumberReadsBlack) {
  // An invalid point written with NaN everywhere, its colour too.
  std::ofstream(tmp("nan.ply")) << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                                   "property float z\nproperty float red\nproperty float green\nproperty float blue\n"
                                   "end_header\nnan nan nan nan nan nan\n0 0 1 1 0.5 nan\n";
  const PointCloud p = loadCloud(tmp("nan.ply"));
  ASSERT_TRUE(p.hasColor());
  EXPECT_EQ(p.colors[0].r + p.colors[0].g + p.colors[0].b, 0);
  EXPECT_EQ(p.colors[1].r, 255);
  EXPECT_EQ(p.colors[1].g, 127);
  EXPECT_EQ(p.colors[1].b, 0);
  std::ofstream(tmp("nan.xyz")) << "0 0 1 nan 300 -5\n";
  const PointCloud x = loadCloud(tmp("nan.xyz"));
  ASSERT_TRUE(x.hasColor());
  EXPECT_EQ(x.colors[0].r, 0);
  EXPECT_EQ(x.colors[0].g, 255);  // clamped, as before
  EXPECT_EQ(x.colors[0].b, 0);
}

TEST(CloudIo, HeaderNumbersBeyondIntAreErrors) {
  // atoi, which read these before, is undefined for a number beyond int.
  const std::string tail = "WIDTH 1\nHEIGHT 1\nDATA ascii\n0 0 1\n";
  EXPECT_NE(loadError("size-big.pcd", "FIELDS x y z\nSIZE 4 4 99999999999\nTYPE F F F\nCOUNT 1 1 1\n" + tail)
                .find("field size 99999999999"),
            std::string::npos);
  EXPECT_NE(loadError("count-big.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 99999999999\n" + tail)
                .find("COUNT 99999999999 of field z"),
            std::string::npos);
  // glibc's atoi wrapped this one to 1, and the file loaded.
  EXPECT_NE(loadError("count-wrap.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 4294967297\n" + tail)
                .find("COUNT 4294967297 of field z"),
            std::string::npos);
  EXPECT_NE(
      loadError("size-word.pcd", "FIELDS x y z\nSIZE 4 4 4x\nTYPE F F F\nCOUNT 1 1 1\n" + tail).find("field size 4x"),
      std::string::npos);
}

TEST(CloudIo, ConcatenationBecomesUnorganized) {
  std::vector<PointCloud> v{smallOrganized(true), smallOrganized(false)};
  const PointCloud c = concatenateClouds(v);
  EXPECT_EQ(c.size(), 12u);
  EXPECT_EQ(c.height, 1u);
  EXPECT_FALSE(c.hasColor());  // colour only when every input has it
}

TEST(CloudIo, BadFilesGiveClearErrors) {
  EXPECT_THROW(loadCloud(tmp("does-not-exist.pcd")), Error);
  writeText(tmp("empty.pcd"), "");
  try {
    loadCloud(tmp("empty.pcd"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos);
  }
  writeText(tmp("garbage.pcd"), "this is not a point cloud\n\x01\x02\x03");
  EXPECT_THROW(loadCloud(tmp("garbage.pcd")), Error);
  writeText(tmp("garbage.ply"), "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nend_header\n1\n");
  EXPECT_THROW(loadCloud(tmp("garbage.ply")), Error);
  writeText(tmp("noply.ply"), "solid cube\n");
  EXPECT_THROW(loadCloud(tmp("noply.ply")), Error);
  writeText(tmp("bad.xyz"), "0 0 1\n0 zero 1\n");
  EXPECT_THROW(loadCloud(tmp("bad.xyz")), Error);
  writeText(tmp("cloud.obj"), "v 0 0 0\n");
  EXPECT_THROW(loadCloud(tmp("cloud.obj")), Error);
  // Truncated binary body.
  saveCloudPcd(smallOrganized(false), tmp("full.pcd"));
  std::ifstream in(tmp("full.pcd"), std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(tmp("trunc.pcd"), std::ios::binary) << all.substr(0, all.size() - 30);
  EXPECT_THROW(loadCloud(tmp("trunc.pcd")), Error);
}

// A tiny file whose header claims billions of points, loaded in a child process:
// the child's peak memory and time, and what it said.
struct ChildLoad {
  bool error = false;  // loadCloud threw seamline::Error
  std::string message;
  double peak_mib = 0;
  double seconds = 0;
};

ChildLoad loadInChild(const std::string& path) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    int code = 3;  // loaded: the claim was believed
    std::string what;
    try {
      loadCloud(path);
    } catch (const Error& e) {
      code = 0;
      what = e.what();
    } catch (const std::bad_alloc&) {
      code = 2;
      what = "out of memory";
    }
    (void)!::write(fds[1], what.data(), what.size());
    _exit(code);
  }
  close(fds[1]);
  ChildLoad r;
  char buf[512];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) r.message.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.error = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  r.peak_mib = ru.ru_maxrss / 1024.0;  // kB on Linux
  return r;
}

std::string pcdHeader(const std::string& width, const std::string& height, const std::string& data) {
  return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + width + "\nHEIGHT " + height +
         "\nDATA " + data + "\n";
}

// 2^18 fields x y z f3 f4 ..., each SIZE 8 and COUNT 4096: 2^33 bytes a point.
std::string wideHeader(const std::string& data) {
  std::string fields = "FIELDS x y z", sizes = "SIZE", types = "TYPE", counts = "COUNT";
  for (int i = 0; i < (1 << 18); ++i) {
    if (i >= 3) fields += " f" + std::to_string(i);
    sizes += " 8";
    types += " F";
    counts += " 4096";
  }
  return "VERSION 0.7\n" + fields + "\n" + sizes + "\n" + types + "\n" + counts +
         "\nWIDTH 2147483648\nHEIGHT 1\nDATA " + data + "\n";
}

TEST(CloudIo, HeadersClaimingHugeCloudsFailFastWithLittleMemory) {
  std::string compressed = pcdHeader("100000000", "1", "binary_compressed");
  const std::uint32_t sizes[2] = {4, 1200000000u};  // 4 bytes said to unpack to 1.2 GB
  compressed.append(reinterpret_cast<const char*>(sizes), 8);
  compressed.append(
      "\x03"
      "abc",
      4);
  const std::string plyHeader =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n";
  const std::pair<std::string, std::string> files[] = {
      {"claim-compressed.pcd", compressed},
      {"claim-ascii.pcd", pcdHeader("2000000000", "1", "ascii") + "0 0 0\n"},
      {"claim-binary.pcd", pcdHeader("1000000000", "1", "binary") + std::string(24, '\0')},
      {"claim-overflow.pcd", pcdHeader("4294967296", "4294967296", "binary")},
      {"claim-binary.ply", plyHeader},
      {"claim-ascii.ply",
       "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n0 0 0\n"},
  };
  for (const auto& [name, bytes] : files) {
    std::ofstream(tmp(name), std::ios::binary) << bytes;
    const ChildLoad r = loadInChild(tmp(name));
    EXPECT_TRUE(r.error) << name << ": " << r.message;
    EXPECT_NE(r.message.find("cannot read"), std::string::npos) << name << ": " << r.message;
    EXPECT_LT(r.peak_mib, 200) << name;
    EXPECT_LT(r.seconds, 5) << name;
  }
}

TEST(CloudIo, APointSizeTimesTheCountThatWrapsIsStillAClaimTooLarge) {
  // 2^31 points of 2^33 bytes (2^18 fields of 4096 doubles): the product is
  // 2^64, which wrapped to 0 and passed the size check. The header alone is
  // 2.4 MB of words, so the limits are not the ones above (under ASan its parse
  // takes 9 s and 220 MiB); reading the claim would allocate 2^31 points, 24 GiB.
  const std::pair<std::string, std::string> files[] = {
      {"claim-wrap-binary.pcd", wideHeader("binary") + std::string(24, '\0')},
      {"claim-wrap-compressed.pcd", wideHeader("binary_compressed") + std::string(8, '\0')},
  };
  for (const auto& [name, bytes] : files) {
    std::ofstream(tmp(name), std::ios::binary) << bytes;
    const ChildLoad r = loadInChild(tmp(name));
    EXPECT_TRUE(r.error) << name << ": " << r.message;
    EXPECT_NE(r.message.find("cannot read"), std::string::npos) << name << ": " << r.message;
    EXPECT_LT(r.peak_mib, 1024) << name;
  }
}

TEST(CloudIo, AClaimTheDataCanHoldStillLoads) {
  // The bound is a lower limit on the bytes: a file at that limit is valid.
  writeText(tmp("tight.pcd"), pcdHeader("3", "1", "ascii") + "1 2 3\n4 5 6\n7 8 9");
  EXPECT_EQ(loadCloud(tmp("tight.pcd")).size(), 3u);
  writeText(tmp("tight.ply"),
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n1 2 3\n4 5 6\n");
  EXPECT_EQ(loadCloud(tmp("tight.ply")).size(), 2u);
}

}  // namespace
}  // namespace seamline

// Several outputs of one run: all replaced, or none (issue 13, defect 1).
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/output_set.h"

namespace seamline {
namespace {

std::string freshDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/seamline-outputs-" + std::to_string(getpid()) + "-" + name;
  // Emptied first: an earlier run's test under the same (reused) process id may
  // have left the folder behind.
  std::error_code ignored;
  std::filesystem::remove_all(d, ignored);
  mkdir(d.c_str(), 0755);
  return d;
}

void put(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = opendir(dir.c_str());
  while (const dirent* e = readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != "..") names.push_back(n);
  }
  closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

template <class F> std::string errorOf(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(OutputSet, AMissingFolderForTheSecondOutputTouchesNeitherFile) {
  const std::string d = freshDir("missing");
  put(d + "/lines.txt", "precious");
  OutputSet out;
  out.addFile(d + "/lines.txt", "-o");
  const std::string e = errorOf([&] { out.addFile(d + "/no/such/r.json", "--json"); });
  EXPECT_NE(e.find("--json"), std::string::npos) << e;
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
  EXPECT_EQ(readTextFile(d + "/lines.txt"), "precious");
}

TEST(OutputSet, AFailureWhileWritingTheSecondLeavesBothOldFilesAndNoTemporaries) {
  const std::string d = freshDir("fail");
  put(d + "/a.txt", "old a");
  put(d + "/b.txt", "old b");
  {
    OutputSet out;
    const auto a = out.addFile(d + "/a.txt", "-o");
    const auto b = out.addFile(d + "/b.txt", "--json");
    out.write(a, "new a");
    EXPECT_THROW(out.write(b,
                           [](std::ostream& o) {
                             o << "half";
                             throw Error("formatting failed");
                           }),
                 Error);
  }
  EXPECT_EQ(readTextFile(d + "/a.txt"), "old a");
  EXPECT_EQ(readTextFile(d + "/b.txt"), "old b");
  EXPECT_EQ(listing(d), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST(OutputSet, CommitReplacesAllAndKeepsPermissions) {
  const std::string d = freshDir("commit");
  put(d + "/a.txt", "old a");
  chmod((d + "/a.txt").c_str(), 0640);
  OutputSet out;
  const auto a = out.addFile(d + "/a.txt", "-o");
  const auto b = out.addFile(d + "/b.txt", "--json");
  out.write(a, "new a");
  out.write(b, "new b");
  out.commit();
  EXPECT_EQ(readTextFile(d + "/a.txt"), "new a");
  EXPECT_EQ(readTextFile(d + "/b.txt"), "new b");
  struct stat st {};
  ASSERT_EQ(stat((d + "/a.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(listing(d), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST(OutputSet, AnInputIsNeverAnOutputByNameLinkOrHardLink) {
  const std::string d = freshDir("input");
  put(d + "/cloud.pcd", "input");
  ASSERT_EQ(symlink((d + "/cloud.pcd").c_str(), (d + "/soft.pcd").c_str()), 0);
  ASSERT_EQ(link((d + "/cloud.pcd").c_str(), (d + "/hard.pcd").c_str()), 0);
  for (const std::string name : {"cloud.pcd", "soft.pcd", "hard.pcd"}) {
    OutputSet out;
    out.addInput(d + "/cloud.pcd");
    const std::string e = errorOf([&] { out.addFile(d + "/" + name, "-o"); });
    EXPECT_NE(e.find("its own input"), std::string::npos) << name << ": " << e;
  }
  // The input given through the link, the output by its real name.
  OutputSet out;
  out.addInput(d + "/soft.pcd");
  EXPECT_THROW(out.addFile(d + "/cloud.pcd", "-o"), Error);
  EXPECT_EQ(readTextFile(d + "/cloud.pcd"), "input");
}

TEST(OutputSet, TwoOutputsWithOneNameAreRefused) {
  const std::string d = freshDir("twice");
  OutputSet out;
  out.addFile(d + "/r.txt", "-o");
  const std::string e = errorOf([&] { out.addFile(d + "/./r.txt", "--json"); });
  EXPECT_NE(e.find("same file"), std::string::npos) << e;
}

TEST(OutputSet, ASymlinkedOutputStaysALink) {
  const std::string d = freshDir("link");
  mkdir((d + "/real").c_str(), 0755);
  put(d + "/real/lines.txt", "old");
  ASSERT_EQ(symlink("real/lines.txt", (d + "/lines.txt").c_str()), 0);
  writeFileAtomically(d + "/lines.txt", [](std::ostream& o) { o << "new"; });
  struct stat st {};
  ASSERT_EQ(lstat((d + "/lines.txt").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the link was replaced by a file";
  EXPECT_EQ(readTextFile(d + "/real/lines.txt"), "new");
  EXPECT_EQ(listing(d + "/real"), (std::vector<std::string>{"lines.txt"}));
}

TEST(OutputSet, FoldersAndDevicesAreNoOutputFiles) {
  const std::string d = freshDir("kinds");
  OutputSet out;
  EXPECT_NE(errorOf([&] { out.addFile(d, "-o"); }).find("is a folder"), std::string::npos);
  EXPECT_NE(errorOf([&] { out.addFile("/dev/null", "-o"); }).find("not a regular file"), std::string::npos);
  EXPECT_THROW(out.addFile("", "-o"), Error);
}

TEST(OutputSet, ARecordingFolderIsReplacedOnlyWhenAskedAndOnlyIfItIsOne) {
  const std::string d = freshDir("folders");
  const std::string rec = d + "/rec";
  mkdir(rec.c_str(), 0755);
  put(rec + "/associations.txt", "old");
  put(rec + "/stray.png", "old frame");
  {
    OutputSet out;
    const std::string e = errorOf([&] { out.addFolder(rec, "--record", false, "associations.txt"); });
    EXPECT_NE(e.find("--overwrite"), std::string::npos) << e;
  }
  {
    OutputSet out;  // not committed: the old recording stays, the new one goes
    const std::string tmp = out.addFolder(rec, "--record", true, "associations.txt");
    put(tmp + "/associations.txt", "new");
  }
  EXPECT_EQ(readTextFile(rec + "/associations.txt"), "old");
  EXPECT_EQ(listing(d), (std::vector<std::string>{"rec"}));
  {
    OutputSet out;
    const std::string tmp = out.addFolder(rec, "--record", true, "associations.txt");
    put(tmp + "/associations.txt", "new");
    out.commit();
  }
  EXPECT_EQ(listing(rec), (std::vector<std::string>{"associations.txt"})) << "no stray frames of the old recording";
  EXPECT_EQ(readTextFile(rec + "/associations.txt"), "new");
  EXPECT_EQ(listing(d), (std::vector<std::string>{"rec"}));
  // A folder of other files is never emptied, --overwrite or not.
  const std::string docs = d + "/docs";
  mkdir(docs.c_str(), 0755);
  put(docs + "/thesis.tex", "years of work");
  OutputSet out;
  const std::string e = errorOf([&] { out.addFolder(docs, "--record", true, "associations.txt"); });
  EXPECT_NE(e.find("holds no recording"), std::string::npos) << e;
  EXPECT_EQ(readTextFile(docs + "/thesis.tex"), "years of work");
}

// What a run killed outright leaves (SIGKILL: no destructor runs) is removed by
// the next run of the same output; a run writing it right now keeps its files.
TEST(OutputSet, TheNextRunRemovesStaleTemporariesButNotALiveRunsOnes) {
  const std::string d = freshDir("stale");
  put(d + "/lines.txt", "old");
  // Left by a killed run: nobody holds them locked.
  put(d + "/lines.txt.tmp-AbC123", "half");
  put(d + "/lines.txt.old-XyZ789", "old");
  mkdir((d + "/rec.tmp-Qw12Er").c_str(), 0755);
  put(d + "/rec.tmp-Qw12Er/associations.txt", "");
  put(d + "/.seamline-probe-a1b2c3", "");
  // Look-alikes of other names stay.
  put(d + "/lines.txt.tmp-toolong1", "mine");
  put(d + "/other.txt.tmp-AbC123", "mine");
  {
    OutputSet live;  // a run of the same output, writing right now
    const std::size_t f = live.addFile(d + "/lines.txt", "-o");
    live.write(f, "new");
    OutputSet next;
    next.addFile(d + "/lines.txt", "-o");
    next.addFolder(d + "/rec", "--record", false, "associations.txt");
    const std::vector<std::string> after = listing(d);
    int liveTemporaries = 0;
    for (const auto& n : after) liveTemporaries += n.rfind("lines.txt.tmp-", 0) == 0 && n != "lines.txt.tmp-toolong1";
    EXPECT_EQ(liveTemporaries, 1) << "the live run's temporary stays";
    EXPECT_EQ(std::count(after.begin(), after.end(), "lines.txt.tmp-AbC123"), 0);
    EXPECT_EQ(std::count(after.begin(), after.end(), "lines.txt.old-XyZ789"), 0);
    EXPECT_EQ(std::count(after.begin(), after.end(), "rec.tmp-Qw12Er"), 0);
    EXPECT_EQ(std::count(after.begin(), after.end(), ".seamline-probe-a1b2c3"), 0);
    EXPECT_EQ(std::count(after.begin(), after.end(), "lines.txt.tmp-toolong1"), 1);
    EXPECT_EQ(std::count(after.begin(), after.end(), "other.txt.tmp-AbC123"), 1);
    live.commit();
  }
  EXPECT_EQ(readTextFile(d + "/lines.txt"), "new");
  EXPECT_EQ(listing(d), (std::vector<std::string>{"lines.txt", "lines.txt.tmp-toolong1", "other.txt.tmp-AbC123"}));
}

}  // namespace
}  // namespace seamline

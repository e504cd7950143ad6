#include <gtest/gtest.h>

#include <sys/stat.h>
#include <fstream>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace seamline {
namespace {

TEST(AtomicFile, FailedWriteKeepsTheOldFile) {
  const std::string path = ::testing::TempDir() + "/keep.txt";
  std::ofstream(path) << "old content";
  EXPECT_THROW(writeFileAtomically(path,
                                   [](std::ostream& o) {
                                     o << "half";
                                     throw Error("boom");
                                   }),
               Error);
  EXPECT_EQ(readTextFile(path), "old content");
  writeFileAtomically(path, [](std::ostream& o) { o << "new"; });
  EXPECT_EQ(readTextFile(path), "new");
  struct stat st {};
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_NE(st.st_mode & 0044, 0u) << "the result must be readable like a normal file";
}

TEST(AtomicFile, ReadingAFolderIsAnErrorNotAnEmptyFile) {
  try {
    readTextFile(::testing::TempDir());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, UnwritableFolderIsAClearError) {
  EXPECT_THROW(writeFileAtomically("/nonexistent-folder/x.txt", [](std::ostream& o) { o << "x"; }), Error);
}

}  // namespace
}  // namespace seamline

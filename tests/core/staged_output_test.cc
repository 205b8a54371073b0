#include "core/staged_output.h"

#include <fstream>

#include <gtest/gtest.h>

#include "tests/util/test_data.h"

namespace canyon {
namespace {

TEST(StagedOutput, NothingAppearsUntilCommit) {
  const auto dir = test::TempDir("staged") / "out";
  {
    auto out = StagedOutput::Begin(dir);
    ASSERT_TRUE(out.ok());
    std::ofstream(out->Path("gnss/rover.obs")) << "x";
    EXPECT_FALSE(std::filesystem::exists(dir / "gnss/rover.obs"));
    // Dropped without commit: the staging folder disappears, the destination stays empty.
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  {
    auto out = StagedOutput::Begin(dir);
    ASSERT_TRUE(out.ok());
    std::ofstream(out->Path("gnss/rover.obs")) << "y";
    ASSERT_TRUE(out->Commit().ok());
  }
  auto content = ReadFile(dir / "gnss/rover.obs");
  ASSERT_TRUE(content.ok());
  EXPECT_EQ(*content, "y");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

// Staged symbolic links (to a file and to a folder outside) are moved as links, into the
// destination: fs::relative resolved them and moved them beside their targets (session 14).
TEST(StagedOutput, SymbolicLinksMoveAsLinks) {
  namespace fs = std::filesystem;
  const auto root = test::TempDir("staged_links");
  const auto src = root / "src";
  fs::create_directories(src / "folder");
  std::ofstream(src / "file.txt") << "f";
  std::ofstream(src / "folder" / "inner.txt") << "i";
  const auto dir = root / "out";
  {
    auto out = StagedOutput::Begin(dir);
    ASSERT_TRUE(out.ok());
    fs::create_directories(out->Path("sub"));
    fs::create_symlink(src / "file.txt", out->Path("sub/file.txt"));
    fs::create_symlink(src / "folder", out->Path("folder"));
    ASSERT_TRUE(out->Commit().ok());
  }
  EXPECT_TRUE(fs::is_symlink(dir / "sub/file.txt"));
  EXPECT_EQ(*ReadFile(dir / "sub/file.txt"), "f");
  EXPECT_TRUE(fs::is_symlink(dir / "folder"));
  EXPECT_EQ(*ReadFile(dir / "folder/inner.txt"), "i");
  // The sources are untouched and nothing landed beside them.
  EXPECT_FALSE(fs::is_symlink(src / "file.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(src), {}), 2);
  EXPECT_EQ(std::distance(fs::directory_iterator(root), {}), 2);
}

TEST(StagedOutput, AtomicWriteReplacesWholeFile) {
  const auto dir = test::TempDir("atomic");
  ASSERT_TRUE(WriteFileAtomic(dir / "a.json", "{}").ok());
  ASSERT_TRUE(WriteFileAtomic(dir / "a.json", "{\"x\":1}").ok());
  EXPECT_EQ(*ReadFile(dir / "a.json"), "{\"x\":1}");
  EXPECT_FALSE(ReadFile(dir / "missing").ok());
}

}  // namespace
}  // namespace canyon

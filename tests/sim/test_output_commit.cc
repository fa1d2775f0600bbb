// The output protocol (sim/io/output_commit.h): an output appears whole or not at all, earlier
// results survive every failure, a second writer is refused, nothing temporary stays behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/io/io_error.h"
#include "sim/io/output_commit.h"

namespace mocaman {
namespace {

namespace fs = std::filesystem;

std::string freshDir(const std::string& name) {
  const std::string d = (fs::path(::testing::TempDir()) / ("output_commit_" + name)).lexically_normal().string();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }
std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
std::set<std::string> entries(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

TEST(OutputCommit, ANewDirectoryAppearsOnlyOnCommitAndLeavesNothingElse) {
  const std::string root = freshDir("new"), out = root + "/run";
  {
    OutputCommit c(out, OutputKind::kDirectory, false);
    EXPECT_FALSE(c.replacesEarlier());
    EXPECT_TRUE(fs::is_directory(c.staging()));
    EXPECT_EQ(fs::path(c.staging()).parent_path(), fs::path(root));
    writeText(c.staging() + "/a.csv", "1\n");
    EXPECT_FALSE(fs::exists(out));
    c.commit();
  }
  EXPECT_EQ(readText(out + "/a.csv"), "1\n");
  EXPECT_EQ(entries(root), std::set<std::string>{"run"});  // no staging path, no lock file
}

TEST(OutputCommit, EarlierResultsAreRefusedWithoutForceAndUntouched) {
  const std::string root = freshDir("refuse"), out = root + "/run";
  fs::create_directories(out);
  writeText(out + "/a.csv", "old\n");
  try {
    OutputCommit c(out, OutputKind::kDirectory, false);
    ADD_FAILURE() << "accepted earlier results without force";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(out + ": holds earlier results"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readText(out + "/a.csv"), "old\n");
  EXPECT_EQ(entries(root), std::set<std::string>{"run"});
}

TEST(OutputCommit, ForceReplacesOnlyOnCommitAndAFailureKeepsTheEarlierOutput) {
  const std::string root = freshDir("force"), out = root + "/run";
  fs::create_directories(out);
  writeText(out + "/a.csv", "old\n");
  writeText(out + "/stale.txt", "x");
  {
    OutputCommit c(out, OutputKind::kDirectory, true);
    EXPECT_TRUE(c.replacesEarlier());
    writeText(c.staging() + "/a.csv", "half");
    // destroyed without commit: an error or an interrupt
  }
  EXPECT_EQ(readText(out + "/a.csv"), "old\n");
  EXPECT_EQ(entries(root), std::set<std::string>{"run"});
  {
    OutputCommit c(out, OutputKind::kDirectory, true);
    writeText(c.staging() + "/a.csv", "new\n");
    EXPECT_EQ(readText(out + "/a.csv"), "old\n");
    c.commit();
  }
  EXPECT_EQ(readText(out + "/a.csv"), "new\n");
  EXPECT_FALSE(fs::exists(out + "/stale.txt"));  // the directory is replaced as a whole
  EXPECT_EQ(entries(root), std::set<std::string>{"run"});
}

TEST(OutputCommit, FilesFollowTheSameProtocol) {
  const std::string root = freshDir("file"), out = root + "/clip.mp4";
  writeText(out, "old");
  EXPECT_THROW(OutputCommit(out, OutputKind::kFile, false), std::runtime_error);
  {
    OutputCommit c(out, OutputKind::kFile, true);
    writeText(c.staging(), "new");
    EXPECT_EQ(readText(out), "old");
    c.commit();
  }
  EXPECT_EQ(readText(out), "new");
  EXPECT_EQ(entries(root), std::set<std::string>{"clip.mp4"});
  try {
    OutputCommit c(root + "/nowhere/x.mcap", OutputKind::kFile, false);
    ADD_FAILURE() << "a file in a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere/x.mcap: cannot write here"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root + "/nowhere"));
  EXPECT_THROW(OutputCommit(root, OutputKind::kFile, true), std::runtime_error);  // a directory is not a file
}

TEST(OutputCommit, ASecondWriterOfOnePathIsRefusedNamingThePid) {
  const std::string root = freshDir("lock"), out = root + "/run";
  OutputCommit first(out, OutputKind::kDirectory, false);
  try {
    OutputCommit second(out, OutputKind::kDirectory, true);
    ADD_FAILURE() << "two writers of one output";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("in use by pid " + std::to_string(::getpid())), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(first.staging()));  // the refused writer left the first one's staging alone
  OutputCommit other(root + "/run2", OutputKind::kDirectory, false);  // another output is free
}

TEST(OutputCommit, StagingPathsOfDeadWritersAreRemovedNotOthers) {
  const std::string root = freshDir("stale"), out = root + "/run";
  fs::create_directories(root + "/.run.tmp.99999999");
  fs::create_directories(root + "/.run.tmp.x");  // not a staging path's name
  fs::create_directories(root + "/.run2.tmp.99999999");
  OutputCommit c(out, OutputKind::kDirectory, false);
  EXPECT_FALSE(fs::exists(root + "/.run.tmp.99999999"));
  EXPECT_TRUE(fs::exists(root + "/.run.tmp.x"));
  EXPECT_TRUE(fs::exists(root + "/.run2.tmp.99999999"));
}

TEST(OutputCommit, AnOutputMayNotReplaceWhatTheCommandReads) {
  const std::string root = freshDir("overlap");
  fs::create_directories(root + "/run");
  EXPECT_THROW(refuseOverlap(root + "/run", root + "/run"), std::runtime_error);
  EXPECT_THROW(refuseOverlap(root + "/run", root + "/run/"), std::runtime_error);
  EXPECT_THROW(refuseOverlap(root + "/run", root), std::runtime_error);  // the parent holds it
  EXPECT_NO_THROW(refuseOverlap(root + "/run", root + "/run/page"));
  EXPECT_NO_THROW(refuseOverlap(root + "/run", root + "/run_page"));
}

TEST(OutputCommit, DiskFullIsNamedAsSuch) {
  EXPECT_EQ(ioErrorText("a/b.csv", ENOSPC), "disk full writing a/b.csv");
  EXPECT_EQ(ioErrorText("a/b.csv", EFBIG), "file size limit reached writing a/b.csv");
  EXPECT_NE(ioErrorText("a/b.csv", EACCES).find("a/b.csv: Permission denied"), std::string::npos);
}

}  // namespace
}  // namespace mocaman

// BackgroundCsv against formatting in the caller's thread: the same bytes, in order, across the
// ring's wrap-around (more blocks than the ring holds, so the loop waits on the writer), a partial
// last block, and no file at all when a run never commits.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "sim/io/background_csv.h"
#include "sim/io/csv_row.h"

namespace mocaman {
namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(BackgroundCsv, WritesTheSameBytesAsFormattingInTheLoop) {
  const std::string path = ::testing::TempDir() + "/mocaman_background.csv";
  std::filesystem::remove(path);
  constexpr int kColumns = 7;
  const int rows = BackgroundCsv::kRowsPerBlock * (2 * BackgroundCsv::kBlocks + 1) + 37;
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0.0, 50.0);
  std::string expected = "a,b,c,d,e,f,g\n", line;
  {
    BackgroundCsv csv(path, "a,b,c,d,e,f,g\n", kColumns);
    for (int r = 0; r < rows; ++r) {
      line.clear();
      CsvRow direct(line);
      for (int c = 0; c < kColumns; ++c) {
        // whole numbers, negative zero, tiny and large values: every branch of the formatting
        const double v = c == 0 ? r : c == 1 ? -0.0 : c == 2 ? 1e-300 * n(rng) : c == 3 ? 1e12 * n(rng) : n(rng);
        direct.add(v);
        csv.values().push_back(v);
      }
      expected += line + "\n";
      csv.endRow();
    }
    EXPECT_FALSE(std::filesystem::exists(path));  // nothing in place before the commit
    csv.commit();
  }
  EXPECT_EQ(readAll(path), expected);
}

TEST(BackgroundCsv, AnUncommittedFileIsRemoved) {
  const std::string path = ::testing::TempDir() + "/mocaman_background_uncommitted.csv";
  std::filesystem::remove(path);
  {
    BackgroundCsv csv(path, "x\n", 1);
    for (int r = 0; r < 3 * BackgroundCsv::kRowsPerBlock; ++r) {
      csv.values().push_back(r);
      csv.endRow();
    }
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  for (const auto& e : std::filesystem::directory_iterator(::testing::TempDir()))
    EXPECT_EQ(e.path().string().find("mocaman_background_uncommitted.csv.tmp"), std::string::npos);
}

}  // namespace
}  // namespace mocaman

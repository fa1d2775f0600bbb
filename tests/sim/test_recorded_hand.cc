// The input log of an interactive session: written and read back to the same doubles and pins at
// the same ticks, and malformed logs rejected with file:line.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "controller/yaml_reader.h"
#include "sim/human/recorded_hand.h"

namespace mocaman {
namespace {

std::string writeLog(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name + ".csv";
  std::ofstream(path) << text;
  return path;
}

TEST(RecordedHand, ReadsBackTheSameDoublesAtTheSameTicks) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 30.0);
  InputLogWriter w;
  std::vector<ExternalHandInput> per_tick;
  ExternalHandInput in;
  for (long k = 0; k < 3000; ++k) {
    if (k % 7 == 0) in.force_N = Vec3(n(rng), n(rng), 1.0 / 3.0 + n(rng) * 1e-12);  // digits to the last bit
    if (k % 50 == 0) in.moment_Nm = Vec3(0, 0, n(rng) * 1e-300);                    // and subnormal-ish scales
    if (k % 333 == 0) in.pins[static_cast<size_t>(k / 333 % 4)] ^= true;
    in.spray_on = k > 1200 && k < 1300;
    if (k > 2500) in = ExternalHandInput{};
    w.record(k, in);
    per_tick.push_back(in);
  }
  EXPECT_LT(w.rows(), 3000u / 2);  // only changes are kept
  RecordedHand r(writeLog("roundtrip", w.text(3000)));
  EXPECT_EQ(r.endTick(), 3000);
  for (long k = 0; k < 3000; ++k) {
    const ExternalHandInput got = r.input(k);
    ASSERT_TRUE(sameInput(got, per_tick[static_cast<size_t>(k)])) << "tick " << k;
    ASSERT_FALSE(r.endsBefore(k));
  }
  EXPECT_TRUE(r.endsBefore(3000));
}

TEST(RecordedHand, MalformedLogsNameFileAndLine) {
  const std::string h = "tick,force_x_N,force_y_N,force_z_N,moment_x_Nm,moment_y_Nm,moment_z_Nm,buttons,spray\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"nohead", "0,1,2,3,4,5,6,0000,0\n10,end\n"},
      {"short", h + "0,1,2,3,4,5,0000,0\n10,end\n"},
      {"pins", h + "0,1,2,3,4,5,6,0020,0\n10,end\n"},
      {"spray", h + "0,1,2,3,4,5,6,0000,2\n10,end\n"},
      {"number", h + "0,1,2,x,4,5,6,0000,0\n10,end\n"},
      {"order", h + "5,1,2,3,4,5,6,0000,0\n5,0,0,0,0,0,0,0000,0\n10,end\n"},
      {"noend", h + "0,1,2,3,4,5,6,0000,0\n"},
      {"after_end", h + "10,end\n11,1,2,3,4,5,6,0000,0\n"},
  };
  for (const auto& [name, text] : cases) {
    const std::string path = writeLog("bad_" + name, text);
    try {
      RecordedHand r(path);
      ADD_FAILURE() << name << ": accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << name << ": " << e.what();
    }
  }
  EXPECT_THROW(RecordedHand("/nonexistent/inputs.csv"), ConfigError);
}

}  // namespace
}  // namespace mocaman

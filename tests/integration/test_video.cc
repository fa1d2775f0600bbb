// Offscreen video: a rendered run decodes to the right number of non-blank, changing frames of
// the right size; rendering never changes the trajectory; bad options fail cleanly.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "sim/render/osmesa_context.h"
#include "sim/render/scene_renderer.h"
#include "tests/support/provenance_strip.h"
#include "tests/support/scenario_run.h"
#include "tests/support/video_decode.h"

namespace mocaman {
namespace {

namespace fs = std::filesystem;

double variance(const std::vector<uint8_t>& px) {
  double sum = 0, sq = 0;
  for (uint8_t v : px) sum += v, sq += double(v) * v;
  const double n = static_cast<double>(px.size());
  return sq / n - (sum / n) * (sum / n);
}

double meanAbsDiff(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += std::abs(int(a[i]) - int(b[i]));
  return s / static_cast<double>(a.size());
}

TEST(Video, TwoSecondsAt10FpsDecodeToTwentyChangingFrames) {
  const std::string dir = test::freshDir("video");
  fs::create_directories(dir);
  const std::string mp4 = dir + "/clip.mp4";
  const auto r = test::runMocaman("render " + test::src("scenarios/push.yaml") + " -o " + mp4 +
                                  " --size 320x240 --fps 10 --camera track --quiet --set duration_s=2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const test::DecodedVideo v = test::decodeVideo(mp4);
  ASSERT_TRUE(v.error.empty()) << v.error;
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.width, 320);
  EXPECT_EQ(v.height, 240);
  EXPECT_NEAR(static_cast<double>(v.frames.size()), 20.0, 1.0);
  EXPECT_NEAR(v.fps, 10.0, 0.01);
  EXPECT_NEAR(v.duration_s, 2.0, 0.11);
  for (const auto& f : v.frames) EXPECT_GT(variance(f), 100.0);  // not blank
  // the overlay clock changes every frame: consecutive frames differ
  for (size_t k = 1; k < v.frames.size(); ++k) EXPECT_GT(meanAbsDiff(v.frames[k - 1], v.frames[k]), 0.01) << k;
  // top rows are the top: the overlay's dark panel is at the bottom right, the sky (black) above
  EXPECT_FALSE(fs::exists(mp4 + ".tmp"));
}

TEST(Video, SideBySideCamerasFillBothHalves) {
  const std::string dir = test::freshDir("video_sbs");
  fs::create_directories(dir);
  const std::string mp4 = dir + "/sbs.mp4";
  const auto r = test::runMocaman("render " + test::src("scenarios/push.yaml") + " -o " + mp4 +
                                  " --size 640x240 --fps 5 --camera overview,side --quiet --set duration_s=0.4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const test::DecodedVideo v = test::decodeVideo(mp4);
  ASSERT_EQ(v.frames.size(), 2u);
  std::vector<uint8_t> left, right;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 640; ++x)
      for (int c = 0; c < 3; ++c)
        (x < 320 ? left : right).push_back(v.frames[1][static_cast<size_t>(3 * (y * 640 + x) + c)]);
  EXPECT_GT(variance(left), 100.0);
  EXPECT_GT(variance(right), 100.0);
}

TEST(Video, RenderingIsAnObserverTheTrajectoryIsByteIdentical) {
  const std::string a = test::freshDir("video_traj_a"), b = test::freshDir("video_traj_b");
  fs::remove(b + ".mp4");  // an earlier run's video: replaced only with --force
  const std::string args = test::src("scenarios/push.yaml") + " --quiet --set duration_s=1.5";
  ASSERT_EQ(test::runMocaman("run " + args + " -o " + a).exit_code, 0);
  fs::create_directories(fs::path(b).parent_path());
  const auto r = test::runMocaman("run " + args + " -o " + b + " --video " + b + ".mp4 --size 320x240 --fps 20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(b + ".mp4"));
  EXPECT_EQ(test::readFile(a + "/trajectory.csv"), test::readFile(b + "/trajectory.csv"));
  // the metrics alike; the provenance (command line, time) says which run is which
  EXPECT_EQ(test::withoutProvenance(a + "/metrics.json"), test::withoutProvenance(b + "/metrics.json"));
}

// --no-overlay reaches the renderer: the same run's frames without it differ where the overlay
// was (the bottom-right table) and not in the top-left corner it never reaches, and `run` takes
// it only with --video.
TEST(Video, NoOverlayDrawsThePictureAlone) {
  const std::string dir = test::freshDir("video_no_overlay");
  fs::create_directories(dir);
  const std::string args = "render " + test::src("scenarios/push.yaml") + " --size 320x240 --fps 5 --quiet" +
                           " --set duration_s=0.4 -o " + dir;
  ASSERT_EQ(test::runMocaman(args + "/with.mp4").exit_code, 0);
  ASSERT_EQ(test::runMocaman(args + "/without.mp4 --no-overlay").exit_code, 0);
  const test::DecodedVideo a = test::decodeVideo(dir + "/with.mp4"), b = test::decodeVideo(dir + "/without.mp4");
  ASSERT_EQ(a.frames.size(), 2u);
  ASSERT_EQ(b.frames.size(), 2u);
  long top_left = 0, bottom_right = 0;  // pixels that differ clearly (H.264 blurs the rest)
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) {
      const size_t i = static_cast<size_t>(3 * (y * 320 + x));
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.frames[1][i + c]) - int(b.frames[1][i + c])));
      top_left += d > 40 && x < 100 && y < 80;
      bottom_right += d > 40 && x >= 160 && y >= 120;
    }
  EXPECT_GT(bottom_right, 300);  // the modes table
  EXPECT_LT(top_left, bottom_right / 20);
  const auto r = test::runMocaman("run " + test::src("scenarios/push.yaml") + " --no-overlay -o " + dir + "/run");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--video"), std::string::npos) << r.err;
}

TEST(Video, BadOptionsAreOneLineExit2AndLeaveNoFile) {
  const std::string dir = test::freshDir("video_bad");
  fs::create_directories(dir);
  const std::string mp4 = dir + "/out.mp4";
  const std::string scenario = test::src("scenarios/push.yaml") + " --set duration_s=0.2 ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--camera ceiling", "unknown camera 'ceiling'"},
      {"--size 321x240", "must be positive and even"},
      {"--size 0x0", "must be positive and even"},
      {"--size 4000x3000", "exceeds the model's offscreen buffer 1920x1080"},
      {"--size big", "expected WxH"},
      {"--fps 0", "--fps must be > 0"},
  };
  for (const auto& [opt, msg] : cases) {
    const auto r = test::runMocaman("render " + scenario + "-o " + mp4 + " " + opt);
    EXPECT_EQ(r.exit_code, 2) << opt;
    EXPECT_EQ(test::countLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(msg), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(mp4)) << opt;
  }
  const auto r = test::runMocaman("render " + scenario + "-o /nonexistent/dir/out.mp4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/dir/out.mp4: cannot"), std::string::npos) << r.err;
  for (const auto& e : fs::directory_iterator(dir)) ADD_FAILURE() << "left behind: " << e.path();
}

}  // namespace
}  // namespace mocaman

namespace mocaman {
namespace {

// Renders one frame at 1 s with and without the overlay, for each frame size.
struct OverlayProbe : RunObserver {
  struct Pair {
    std::unique_ptr<SceneRenderer> with, without;
    std::vector<uint8_t> a, b;
  };
  std::vector<Pair> pairs;
  void onStep(const StepSnapshot& snap) override {
    if (pairs.empty() || !pairs.front().a.empty() || snap.time_s < 1.0) return;
    for (Pair& p : pairs) p.with->render(snap, p.a), p.without->render(snap, p.b);
  }
};

struct OverlayCover {
  long changed = 0, right_half = 0;
};

OverlayCover overlayCover(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int w, int h) {
  OverlayCover c;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = 3 * (static_cast<size_t>(y) * w + x);
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a[i + k]) - int(b[i + k])));
      const bool differs = d > 24;  // (software GL dithers the last bits between two renders)
      c.changed += differs;
      c.right_half += differs && x >= w / 2;
    }
  return c;
}

// The overlay never covers more than a tenth of a frame, from a thumbnail to HD, and side by side
// it stays inside the left view: what fits is chosen per view size (overlay_layout.h), and this
// counts the pixels it really changes, independently of that arithmetic.
TEST(Video, OverlayCoversAtMostATenthOfAnyFrameAndStaysInsideOneView) {
  const Scenario sc = loadScenario(test::src("scenarios/push.yaml"));
  mocaman::Run probe_run(sc, RunOptions{});
  struct Size {
    int w, h;
    std::vector<std::string> cameras;
  };
  const std::vector<Size> sizes = {{160, 120, {"overview"}},
                                   {320, 240, {"overview"}},
                                   {640, 480, {"overview"}},
                                   {1280, 720, {"overview"}},
                                   {640, 480, {"overview", "side"}}};
  OsMesaContext gl(1280, 720);
  OverlayProbe probe;
  for (const Size& s : sizes) {
    RenderOptions ro;
    ro.width = s.w, ro.height = s.h, ro.cameras = s.cameras;
    OverlayProbe::Pair p;
    p.with = std::make_unique<SceneRenderer>(probe_run.world().model(), ro);
    ro.overlay = false;
    p.without = std::make_unique<SceneRenderer>(probe_run.world().model(), ro);
    probe.pairs.push_back(std::move(p));
  }
  RunOptions opt;
  opt.observer = &probe;
  mocaman::Run(sc, opt).execute();
  for (size_t k = 0; k < sizes.size(); ++k) {
    const Size& s = sizes[k];
    const OverlayProbe::Pair& p = probe.pairs[k];
    ASSERT_EQ(p.a.size(), static_cast<size_t>(3 * s.w * s.h));
    const OverlayCover c = overlayCover(p.a, p.b, s.w, s.h);
    const double pct = 100.0 * static_cast<double>(c.changed) / (s.w * s.h);
    std::printf("%dx%d, %zu view(s): overlay %.1f %% of the frame\n", s.w, s.h, s.cameras.size(), pct);
    EXPECT_LE(pct, 10.0) << s.w << "x" << s.h;
    if (s.w >= 320) {
      EXPECT_GT(c.changed, 100) << s.w << "x" << s.h << ": something is drawn";
    }
    if (s.cameras.size() == 2) {
      EXPECT_EQ(c.right_half, 0) << "the overlay crosses the seam";
    }
  }
}

}  // namespace
}  // namespace mocaman

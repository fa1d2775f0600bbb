// The overlay's layout, on a font of known metrics: it never asks for more than its budget, it
// shows everything when there is room, and a bigger view never shows less.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "sim/render/overlay_layout.h"

namespace mocaman {
namespace {

struct MonoFont {
  std::array<int, 127> widths{};
  FontMetrics metrics(int w_px, int h_px) {
    widths.fill(w_px);
    return FontMetrics{widths.data(), h_px};
  }
};

int shown(const OverlayLayout& l) {
  int n = 0;
  for (bool b : l.line) n += b;
  return n;
}

// The box arithmetic follows mjr_overlay: a column of n lines of height h is 5 + n h + 5 (n - 1)
// pixels high and 5 + widest + 8 wide.
TEST(OverlayLayout, ColumnBoxesFollowMujocosPadding) {
  MonoFont f;
  const FontMetrics m = f.metrics(7, 13);
  EXPECT_EQ(overlayColumnWidth_px("abc\nde", m), 5 + 21 + 8);
  EXPECT_EQ(overlayColumnHeight_px("abc\nde", m), 5 + 2 * 13 + 5);
  EXPECT_EQ(overlayColumnHeight_px("SPRAY", m), 5 + 13);
}

TEST(OverlayLayout, NeverOverTheBudgetAndNeverLessInABiggerView) {
  MonoFont f;
  for (auto [cw, ch] : {std::pair{5, 9}, {7, 13}, {10, 19}}) {
    const FontMetrics m = f.metrics(cw, ch);
    int last_shown = 0;
    for (int w = 40; w <= 2000; w += 20) {
      const int h = w * 3 / 4;
      const OverlayLayout l = layoutRunOverlay(w, h, m);
      EXPECT_LE(l.covered_fraction, kOverlayMaxFraction) << w << "x" << h;
      // What the layout says it covers is what its parts cover.
      std::string labels, values;
      overlayTableText(l, overlayWidestValues(m), labels, values);
      if (!values.empty()) {
        double table =
            double(overlayColumnWidth_px(values, m) + (l.labels ? overlayColumnWidth_px(labels, m) - 2 : 0)) *
            overlayColumnHeight_px(values, m);
        EXPECT_LE(table / (double(w) * h), l.covered_fraction + 1e-12);
      }
      EXPECT_GE(shown(l), last_shown) << w << "x" << h << ": a bigger view shows fewer lines";
      last_shown = shown(l);
    }
  }
}

TEST(OverlayLayout, EverythingWithLabelsInABigViewAndNothingInATinyOne) {
  MonoFont f;
  const FontMetrics m = f.metrics(7, 13);
  const OverlayLayout big = layoutRunOverlay(1280, 720, m);
  EXPECT_EQ(shown(big), kOverlayLines);
  EXPECT_TRUE(big.labels && big.buttons && big.spray);
  const OverlayLayout tiny = layoutRunOverlay(40, 30, m);
  EXPECT_EQ(shown(tiny), 0);
  EXPECT_FALSE(tiny.buttons || tiny.spray);
  EXPECT_EQ(tiny.covered_fraction, 0.0);
  // A budget of a tenth still leaves the most needed line at a thumbnail: admittance first.
  const OverlayLayout small = layoutRunOverlay(320, 240, m);
  EXPECT_TRUE(small.line[kLineAdmittance]);
  EXPECT_LE(small.covered_fraction, kOverlayMaxFraction);
}

}  // namespace
}  // namespace mocaman

// Which parts of a run's 2-D overlay fit in a view: the modes table (with or without its label
// column, as many of its lines as fit), the button board, the spray flag. The overlay never covers
// more than a tenth of the view (a small video keeps the robot visible): the parts are added in
// order of what a reader needs most and each is kept only while the covered area stays inside
// that budget. Pure arithmetic on the font's metrics, so it is decided once per view size and
// tested without a GL context.
#pragma once
#include <array>
#include <string>

namespace mocaman {

// The modes table's lines, in display order.
enum OverlayLine { kLineTime, kLineAdmittance, kLineBehaviour, kLinePriority, kLineGripper, kLineForce, kOverlayLines };

struct FontMetrics {
  const int* char_width_px = nullptr;  // 127 entries (mjrContext::charWidth)
  int char_height_px = 0;
};

struct OverlayLayout {
  std::array<bool, kOverlayLines> line{};  // which lines the table shows
  bool labels = false;                     // the label column beside the values
  bool buttons = false;                    // the four button squares and their numbers
  int button_px = 0, button_gap_px = 0;
  bool spray = false;             // the SPRAY flag while the tool sprays
  double covered_fraction = 0.0;  // pixels the drawn boxes cover over the view's, worst case
};

constexpr double kOverlayMaxFraction = 0.10;

OverlayLayout layoutRunOverlay(int view_width_px, int view_height_px, const FontMetrics& font,
                               double max_fraction = kOverlayMaxFraction);

// The table's label and value columns ('\n'-separated) for the lines shown; `values` holds one
// string per line (the values of this frame).
void overlayTableText(const OverlayLayout& layout, const std::array<std::string, kOverlayLines>& values,
                      std::string& labels_out, std::string& values_out);

// The widest value each line can show in this font (the layout is sized for it, so it never
// changes from one frame to the next).
std::array<std::string, kOverlayLines> overlayWidestValues(const FontMetrics& font);

// The box MuJoCo's mjr_overlay draws for `text` in one column (its padding: 5 px, 8 px right).
int overlayColumnWidth_px(const std::string& text, const FontMetrics& font);
int overlayColumnHeight_px(const std::string& text, const FontMetrics& font);

}  // namespace mocaman

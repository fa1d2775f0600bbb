#include "sim/render/overlay_layout.h"

#include <algorithm>
#include <vector>

namespace mocaman {
namespace {

constexpr int kPad_px = 5;  // mjr_overlay's padding inside a column and from the view's edge

const std::array<const char*, kOverlayLines> kLabels = {"Time",     "Admittance", "Behaviour",
                                                        "Priority", "Gripper",    "Human force"};
// What matters most when little fits: is the robot following, how hard is the worker pushing,
// who moves (arm or base), then the rest.
const std::array<OverlayLine, kOverlayLines> kKeepOrder = {kLineAdmittance, kLineForce,   kLinePriority,
                                                           kLineBehaviour,  kLineGripper, kLineTime};

double boxArea(int w, int h) { return static_cast<double>(w) * h; }

struct Cover {
  double area_px2 = 0.0;
  int table_w_px = 0, table_h_px = 0;
};

Cover tableCover(const OverlayLayout& l, const FontMetrics& font) {
  std::string labels, values;
  overlayTableText(l, overlayWidestValues(font), labels, values);
  Cover c;
  if (values.empty()) return c;
  c.table_w_px = overlayColumnWidth_px(values, font);
  // A second column starts 2 px inside the first (mjr_overlay's skip = W - 2).
  if (l.labels) c.table_w_px += overlayColumnWidth_px(labels, font) - 2;
  c.table_h_px = overlayColumnHeight_px(values, font);
  c.area_px2 = boxArea(c.table_w_px, c.table_h_px);
  return c;
}

double buttonsArea(const OverlayLayout& l, const FontMetrics& font) {
  if (!l.buttons) return 0.0;
  const int digit_w = font.char_width_px['1'];
  return 4.0 * (boxArea(l.button_px, l.button_px) + boxArea(digit_w, font.char_height_px));
}

double sprayArea(const OverlayLayout& l, const FontMetrics& font) {
  return l.spray ? boxArea(overlayColumnWidth_px("SPRAY", font), overlayColumnHeight_px("SPRAY", font)) : 0.0;
}

bool fits(OverlayLayout& l, int w, int h, const FontMetrics& font, double max_fraction) {
  const Cover t = tableCover(l, font);
  if (t.table_w_px + 2 * kPad_px > w || t.table_h_px + 2 * kPad_px > h) return false;
  // The buttons sit bottom left, the table bottom right: they must not overlap.
  const int buttons_w = l.buttons ? 4 * l.button_px + 5 * l.button_gap_px : 0;
  if (buttons_w + t.table_w_px + 2 * kPad_px > w) return false;
  const double area = t.area_px2 + buttonsArea(l, font) + sprayArea(l, font);
  if (area > max_fraction * boxArea(w, h)) return false;
  l.covered_fraction = area / boxArea(w, h);
  return true;
}

}  // namespace

std::array<std::string, kOverlayLines> overlayWidestValues(const FontMetrics& font) {
  // Every text a line can show (time and force at their widest digits): capitals are wide, so
  // "admittance ON" outruns "admittance off".
  static const std::array<std::vector<const char*>, kOverlayLines> variants = {{
      {"9999.99 s"},
      {"admittance ON", "admittance off"},
      {"low", "medium", "high"},
      {"locomotion", "manipulation"},
      {"gripper open", "gripper closed", "gripper closed (holding)"},
      {"9999.9 N"},
  }};
  std::array<std::string, kOverlayLines> widest;
  for (size_t i = 0; i < widest.size(); ++i)
    for (const char* v : variants[i])
      if (overlayColumnWidth_px(v, font) > overlayColumnWidth_px(widest[i], font)) widest[i] = v;
  return widest;
}

int overlayColumnWidth_px(const std::string& text, const FontMetrics& font) {
  int widest = 0, line = 0;
  for (char ch : text) {
    if (ch == '\n') {
      line = 0;
      continue;
    }
    line += font.char_width_px[static_cast<unsigned char>(ch) & 0x7f];
    widest = std::max(widest, line);
  }
  return kPad_px + widest + 8;
}

int overlayColumnHeight_px(const std::string& text, const FontMetrics& font) {
  const int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  return kPad_px + lines * font.char_height_px + (lines - 1) * kPad_px;
}

void overlayTableText(const OverlayLayout& layout, const std::array<std::string, kOverlayLines>& values,
                      std::string& labels_out, std::string& values_out) {
  labels_out.clear(), values_out.clear();
  for (int i = 0; i < kOverlayLines; ++i) {
    if (!layout.line[static_cast<size_t>(i)]) continue;
    if (!values_out.empty()) labels_out += '\n', values_out += '\n';
    labels_out += kLabels[static_cast<size_t>(i)];
    values_out += values[static_cast<size_t>(i)];
  }
}

OverlayLayout layoutRunOverlay(int w, int h, const FontMetrics& font, double max_fraction) {
  // The most that fits: every line with labels, then without labels, then fewer lines; the
  // buttons and the spray flag only beside a table that fits with them.
  for (int n = kOverlayLines; n >= 1; --n)
    for (bool extras : {true, false})
      for (bool labels : {true, false}) {
        OverlayLayout l;
        for (int k = 0; k < n; ++k) l.line[static_cast<size_t>(kKeepOrder[static_cast<size_t>(k)])] = true;
        l.labels = labels;
        l.buttons = l.spray = extras;
        l.button_px = std::max(6, h / 24), l.button_gap_px = std::max(2, l.button_px / 3);
        if (fits(l, w, h, font, max_fraction)) return l;
      }
  return OverlayLayout{};  // nothing fits: a clean frame
}

}  // namespace mocaman

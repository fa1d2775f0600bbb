#include "sim/io/csv_row.h"

#include <charconv>
#include <cmath>

namespace mocaman {

void CsvRow::add(double v) {
  char buf[32];
  char* p = buf;
  if (!s_.empty()) *p++ = ',';
  // Flags, modes and counters are whole numbers: integer digits are the same text, ten times faster.
  if (std::abs(v) < 1e9 && v == std::trunc(v) && !(v == 0.0 && std::signbit(v)))
    p = std::to_chars(p, buf + sizeof buf, static_cast<long>(v)).ptr;
  else
    p = std::to_chars(p, buf + sizeof buf, v, std::chars_format::general, 9).ptr;
  s_.append(buf, static_cast<size_t>(p - buf));
  ++n_;
}

}  // namespace mocaman

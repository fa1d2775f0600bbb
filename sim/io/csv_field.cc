#include "sim/io/csv_field.h"

#include <stdexcept>

namespace mocaman {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

bool readCsvRecord(std::istream& in, std::vector<std::string>& fields, const std::string& where, long& line,
                   std::string* raw) {
  fields.clear();
  if (raw) raw->clear();
  if (in.peek() == std::char_traits<char>::eof()) return false;
  ++line;
  const long first_line = line;
  std::string field;
  bool quoted = false, was_quoted = false;
  for (int ch; (ch = in.get()) != std::char_traits<char>::eof();) {
    const char c = static_cast<char>(ch);
    if (quoted) {
      if (c == '"' && in.peek() == '"') {
        field += '"';
        in.get();
        if (raw) *raw += "\"\"";
        continue;
      }
      if (c == '"')
        quoted = false;
      else
        field += c, line += c == '\n';
      if (raw) *raw += c;
      continue;
    }
    if (c == '\r' && in.peek() == '\n') continue;  // CRLF ends a record like LF
    if (c == '\n') {
      fields.push_back(field);
      return true;
    }
    if (raw) *raw += c;
    if (c == ',') {
      fields.push_back(field);
      field.clear();
      was_quoted = false;
    } else if (c == '"' && field.empty() && !was_quoted) {
      quoted = was_quoted = true;
    } else {
      field += c;
    }
  }
  if (quoted) throw std::runtime_error(where + ":" + std::to_string(first_line) + ": unterminated quoted field");
  fields.push_back(field);
  return true;
}

}  // namespace mocaman

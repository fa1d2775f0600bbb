// RFC 4180 text fields: written quoted when they hold a comma, quote, CR or LF (quotes doubled),
// read back record by record (a quoted field may span lines). The format of results.csv,
// runs.csv and events.csv, whatever strings a run's parameters or events carry.
#pragma once
#include <istream>
#include <string>
#include <vector>

namespace mocaman {

std::string csvField(const std::string& text);

// Reads the next record of `in` into `fields`; false at the end of the input. `raw` (if given)
// gets the record's text as it stood, without its line end. Throws std::runtime_error
// "<where>:<line>: unterminated quoted field" for a quote left open at the end.
bool readCsvRecord(std::istream& in, std::vector<std::string>& fields, const std::string& where, long& line,
                   std::string* raw = nullptr);

}  // namespace mocaman

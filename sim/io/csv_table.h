// A numeric CSV table with a header row (the trajectory and sweep-results format).
#pragma once
#include <string>
#include <vector>

namespace mocaman {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 if absent
};

// Reads `path`. Throws std::runtime_error "<path>: <reason>" for a missing or empty file, a row
// with the wrong number of fields, or a field that is not a number ("nan" is read as NaN).
CsvTable readCsvTable(const std::string& path);

}  // namespace mocaman

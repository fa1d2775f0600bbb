// RFC 4180 fields (sim/io/csv_field.h): hostile strings survive a write and a read back, record by
// record, whatever commas, quotes and line ends they carry.
#include <gtest/gtest.h>

#include <sstream>

#include "sim/io/csv_field.h"

namespace mocaman {
namespace {

TEST(CsvField, HostileStringsRoundTrip) {
  const std::vector<std::vector<std::string>> records = {
      {"0", "plain", ""},          {"1", "a,b", "say \"hi\""},     {"2", "two\nlines", "\"\""},
      {"3", "cr\r\nlf", ",\",\n"}, {"4", " spaces ", "trailing,"},
  };
  std::string text;
  for (const auto& r : records) {
    for (size_t i = 0; i < r.size(); ++i) text += (i ? "," : "") + csvField(r[i]);
    text += "\n";
  }
  std::istringstream in(text);
  std::vector<std::string> fields;
  long line = 0;
  for (const auto& r : records) {
    ASSERT_TRUE(readCsvRecord(in, fields, "t.csv", line));
    EXPECT_EQ(fields, r);
  }
  EXPECT_FALSE(readCsvRecord(in, fields, "t.csv", line));
  EXPECT_EQ(line, 8);  // physical lines: two records spanned two lines each
}

TEST(CsvField, OnlyFieldsThatNeedItAreQuoted) {
  EXPECT_EQ(csvField("1.5"), "1.5");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("q\"q"), "\"q\"\"q\"");
}

TEST(CsvField, RawTextIsTheRecordAsWrittenAndAnOpenQuoteIsAnError) {
  std::istringstream in("1,\"x,\n\"\"y\"\"\"\r\n2,\"open\n");
  std::vector<std::string> fields;
  std::string raw;
  long line = 0;
  ASSERT_TRUE(readCsvRecord(in, fields, "t.csv", line, &raw));
  EXPECT_EQ(raw, "1,\"x,\n\"\"y\"\"\"");
  EXPECT_EQ(fields[1], "x,\n\"y\"");
  try {
    readCsvRecord(in, fields, "t.csv", line);
    ADD_FAILURE() << "an open quote was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "t.csv:3: unterminated quoted field");
  }
}

}  // namespace
}  // namespace mocaman

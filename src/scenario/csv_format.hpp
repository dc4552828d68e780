#pragma once
// log.csv's lines, shared by RunLog::write_csv and CsvStream so that both write the same bytes.
// Internal header.

#include <charconv>
#include <cstddef>
#include <string>
#include <vector>

namespace uvms::detail {

// the longest shortest form of a double has 24 characters
inline constexpr std::size_t kCsvMaxNumber = 32;

// the header line: the column names separated by commas
inline std::string csv_header(const std::vector<std::string>& names) {
  std::string line;
  for (std::size_t c = 0; c < names.size(); ++c) (line += c ? "," : "") += names[c];
  return line + '\n';
}

// room for one formatted row of `columns` numbers
inline std::size_t csv_row_bytes(int columns) {
  return static_cast<std::size_t>(columns) * (kCsvMaxNumber + 1) + 1;
}

// one row at p (csv_row_bytes(columns) free), each value in the shortest form that reads back to
// the same double (std::to_chars: exact, and several times faster than printf's %.17g); returns
// the end
inline char* format_csv_row(const double* v, int columns, char* p) {
  for (int c = 0; c < columns; ++c) {
    if (c) *p++ = ',';
    p = std::to_chars(p, p + kCsvMaxNumber, v[c]).ptr;
  }
  *p++ = '\n';
  return p;
}

}  // namespace uvms::detail

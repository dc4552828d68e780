#pragma once
// The CSV of runs.csv (uvms/campaign/campaign_folder.hpp): fields quoted only where they must be,
// numbers in their shortest round-trip form, nan and inf by name.
#include <string>
#include <vector>

namespace uvms::detail {

/// `s` as a CSV field: quoted (with doubled quotes) if it holds a comma, a quote or a newline.
std::string csv_field(const std::string& s);
/// The fields of one CSV line, unquoted.
std::vector<std::string> split_csv(const std::string& line);
/// Fields joined by commas, each quoted where needed, with a newline.
std::string csv_line(const std::vector<std::string>& fields);
/// The shortest text that reads back as `x`; nan, inf, -inf.
std::string csv_number(double x);
/// The inverse of csv_number; nan for an empty field or one that is not a number.
double parse_csv_number(const std::string& s);

}  // namespace uvms::detail

#pragma once
// Command-line values "X", ranges "START:STOP:STEP" (STOP included when the steps reach it) and
// lists "X,Y,Z".
#include <string>
#include <vector>

namespace propload {

// Throws InputError naming the option on a malformed, non-finite or empty range.
std::vector<double> parse_value_range(const std::string& text, const std::string& option);
double parse_finite(const std::string& text, const std::string& option);
// "X,Y,Z": finite numbers separated by commas.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

} // namespace propload

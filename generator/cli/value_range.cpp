#include "value_range.hpp"

#include "../io/input_error.hpp"

#include <charconv>
#include <cmath>

namespace propload {

double parse_finite(const std::string& text, const std::string& option) {
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value)) {
        throw InputError("--" + option + ": '" + excerpt(text) + "' is not a finite number");
    }
    return value;
}

std::vector<double> parse_value_range(const std::string& text, const std::string& option) {
    const auto first = text.find(':');
    if (first == std::string::npos) return {parse_finite(text, option)};
    const auto second = text.find(':', first + 1);
    if (second == std::string::npos)
        throw InputError("--" + option + ": a range is START:STOP:STEP, got '" + text + "'");
    const double start = parse_finite(text.substr(0, first), option);
    const double stop = parse_finite(text.substr(first + 1, second - first - 1), option);
    const double step = parse_finite(text.substr(second + 1), option);
    if (!(step > 0.0) || stop < start) {
        throw InputError("--" + option + ": range '" + text + "' needs STEP > 0 and STOP >= START");
    }
    const double count = std::floor((stop - start) / step + 1e-9);
    if (count > 1e6)
        throw InputError("--" + option + ": range '" + text + "' has more than a million values");
    std::vector<double> values;
    for (long i = 0; i <= static_cast<long>(count); ++i)
        values.push_back(start + static_cast<double>(i) * step);
    return values;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
    std::vector<double> values;
    std::size_t start = 0;
    for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
        values.push_back(parse_finite(text.substr(start, comma - start), option));
    values.push_back(parse_finite(text.substr(start), option));
    return values;
}

} // namespace propload

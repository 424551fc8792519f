#include "number_table.hpp"

#include "input_error.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace propload {

namespace {
std::string_view trim(std::string_view s) {
    const auto begin = s.find_first_not_of(" \t\r");
    if (begin == std::string_view::npos) return {};
    return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}
} // namespace

NumberTable parse_number_table(std::string_view text, TableShape shape, const std::string& source,
                               long first_line, const std::string& field) {
    bool header_possible = shape.header_allowed;
    NumberTable table;
    long line_number = first_line;
    while (!text.empty()) {
        const auto end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
        const long this_line = line_number++;
        if (const auto hash = line.find('#'); hash != std::string_view::npos)
            line = line.substr(0, hash);
        line = trim(line);
        if (line.empty()) continue;
        if (header_possible && std::isalpha(static_cast<unsigned char>(line[0]))) {
            header_possible = false;
            continue;
        }
        header_possible = false;
        std::vector<double> row;
        while (!line.empty()) {
            const auto stop = line.find_first_of(" \t,");
            const std::string_view token = line.substr(0, stop);
            double value = 0.0;
            const auto [ptr, ec] =
                std::from_chars(token.data(), token.data() + token.size(), value);
            if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(value)) {
                throw InputError(
                    located(source, this_line,
                            field + ": '" + excerpt(token) + "' is not a finite number"));
            }
            row.push_back(value);
            line =
                stop == std::string_view::npos ? std::string_view{} : trim(line.substr(stop + 1));
        }
        if (row.size() < shape.min_columns || row.size() > shape.max_columns) {
            const std::string expected = shape.min_columns == shape.max_columns
                                             ? std::to_string(shape.min_columns)
                                             : "at least " + std::to_string(shape.min_columns);
            throw InputError(located(source, this_line,
                                     field + ": expected " + expected + " columns, found " +
                                         std::to_string(row.size())));
        }
        row.resize(shape.min_columns);
        table.rows.push_back(std::move(row));
        table.lines.push_back(this_line);
    }
    return table;
}

void require_increasing_first_column(const NumberTable& table, const std::string& source,
                                     const std::string& field) {
    for (std::size_t i = 1; i < table.rows.size(); ++i) {
        if (!(table.rows[i][0] > table.rows[i - 1][0])) {
            throw InputError(located(source, table.lines[i],
                                     field + ": first column must increase strictly (" +
                                         std::to_string(table.rows[i][0]) + " after " +
                                         std::to_string(table.rows[i - 1][0]) + ")"));
        }
    }
}

} // namespace propload

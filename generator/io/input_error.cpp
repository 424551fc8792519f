#include "input_error.hpp"

namespace propload {

std::string located(const std::string& file, long line, const std::string& what) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what;
}

std::string excerpt(std::string_view token) {
    constexpr std::size_t shown = 40;
    if (token.size() <= shown) return std::string(token);
    return std::string(token.substr(0, shown)) + "... (" + std::to_string(token.size()) +
           " characters)";
}

} // namespace propload

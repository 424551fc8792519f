#pragma once
// Errors in user input (case files, polar files, grids, command-line values). The message names
// the file, the line where known, and the field: "case.xml:12: ChordTable: ...". The CLI turns
// it into exit code 2.
#include <stdexcept>
#include <string>
#include <string_view>

namespace propload {

class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// "file:line: what" (line 0 is left out).
std::string located(const std::string& file, long line, const std::string& what);

// A token of the input for a message, cut to its first 40 characters when longer (a message
// never echoes megabytes of input).
std::string excerpt(std::string_view token);

} // namespace propload

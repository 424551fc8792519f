#pragma once
// The file propload generate writes.
#include "../io/input_error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

namespace propload {

// Over an existing file the table is written beside it and renamed into place once complete, so
// that a failed or killed run never damages the table at the output path; a new file is written
// in place, so that an interrupted run can be resumed there. A failed replacement leaves nothing.
class OutputFile {
  public:
    OutputFile(const std::string& output, bool resume, bool renames)
        : output_(output), replacing_(!resume && std::filesystem::exists(output)),
          renames_(renames) {}
    const std::string& path() const { return replacing_ ? partial_ : output_; }
    // The message of a failed write: what failed, and what became of the files.
    InputError failure(const std::string& what, const char* how_to_resume) const {
        return InputError(path() + ": " + what +
                          (replacing_
                               ? "; " + output_ + " is left as it was (" + partial_ + " is removed)"
                               : std::string("; ") + how_to_resume));
    }
    void commit() {
        if (replacing_ && renames_ && std::rename(partial_.c_str(), output_.c_str()) != 0)
            throw InputError(output_ + ": cannot replace it with the new table " + partial_ + ": " +
                             std::strerror(errno));
        committed_ = true;
    }
    ~OutputFile() {
        if (replacing_ && renames_ && !committed_) std::remove(partial_.c_str());
    }
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

  private:
    std::string output_, partial_ = output_ + ".partial";
    bool replacing_, renames_, committed_ = false;
};

} // namespace propload

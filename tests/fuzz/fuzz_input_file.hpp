#pragma once
// The fuzz input as a file, for the readers that take a path: written once per input to a file
// of this process in $PROPLOAD_FUZZ_DIR (default /tmp; the seed polars are there, so that the
// case files find theirs), removed with the object.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace propload::fuzz {

class InputFile {
  public:
    InputFile(const std::uint8_t* data, std::size_t size, const char* suffix)
        : path_(directory() + "/propload_fuzz_" + std::to_string(getpid()) + suffix) {
        if (std::FILE* f = std::fopen(path_.c_str(), "wb")) {
            std::fwrite(data, 1, size, f);
            std::fclose(f);
        }
    }
    ~InputFile() { std::remove(path_.c_str()); }
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;
    const std::string& path() const { return path_; }

  private:
    static std::string directory() {
        const char* d = std::getenv("PROPLOAD_FUZZ_DIR");
        return d && *d ? d : "/tmp";
    }
    std::string path_;
};

} // namespace propload::fuzz

#include "text_file.hpp"

#include "input_error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace propload {

std::string read_text_file(const std::string& path, const std::string& what) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(located(path, 0, "cannot open " + what + ": " + std::strerror(errno)));
    // Read in pieces up to the limit, so that /dev/zero or a FIFO costs bounded memory and time.
    std::string text;
    char piece[65536];
    while (in.read(piece, sizeof piece) || in.gcount() > 0) {
        text.append(piece, static_cast<std::size_t>(in.gcount()));
        if (text.size() > max_text_file_bytes)
            throw InputError(located(path, 0,
                                     what + " larger than " +
                                         std::to_string(max_text_file_bytes >> 20) + " MiB"));
    }
    if (in.bad()) throw InputError(located(path, 0, "cannot read " + what));
    return text;
}

void write_text_file_atomically(const std::string& path, const std::string& contents) {
    const std::string temporary = path + ".partial";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << contents;
        out.flush();
        if (!out) {
            const std::string reason = std::strerror(errno);
            std::remove(temporary.c_str()); // no stale .partial file
            throw InputError(located(path, 0, "cannot write: " + reason));
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::remove(temporary.c_str());
        throw InputError(located(path, 0, "cannot write: " + std::string(std::strerror(errno))));
    }
}

} // namespace propload

#include "table_file.hpp"

#include "file_digest.hpp"
#include "rt_binary.hpp"
#include "table_limits.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace propload::rt {

namespace {

// HDF5 looks for its signature at 0, 512, 1024, 2048, ... (after a user block).
bool signature_in(std::ifstream& in, std::uintmax_t size) {
    constexpr unsigned char signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    for (std::uintmax_t offset = 0; offset + 8 <= size; offset = offset ? 2 * offset : 512) {
        unsigned char head[8];
        in.seekg(static_cast<std::streamoff>(offset));
        if (!in.read(reinterpret_cast<char*>(head), sizeof head)) return false;
        if (std::memcmp(head, signature, sizeof signature) == 0) return true;
    }
    return false;
}

} // namespace

bool has_hdf5_signature(const std::string& path) {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error); // regular files only
    if (error) return false;
    std::ifstream in(path, std::ios::binary);
    return in && signature_in(in, size);
}

std::string load_table_file(const std::string& path, TableSet& set) {
    // A regular file of bounded size: not /dev/zero, a FIFO or a directory.
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (error || !std::filesystem::exists(status)) return path + ": cannot open";
    if (!std::filesystem::is_regular_file(status)) return path + ": not a regular file";
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error) return path + ": cannot open";
    if (size > max_table_file_bytes)
        return path + ": larger than " + std::to_string(max_table_file_bytes >> 30) + " GiB";
    std::ifstream in(path, std::ios::binary);
    if (!in) return path + ": cannot open";
    if (signature_in(in, size)) {
        const FileDigest digest = check_file_digest(path);
        if (digest == FileDigest::differs)
            return path + ": checksum mismatch: the file's SHA-256 is not the one stored when it "
                          "was completed (corrupted)";
        if (digest == FileDigest::unreadable) return path + ": cannot read";
        const auto problem = load_hdf5_table(path, set, digest == FileDigest::matches);
        return problem.empty() ? problem : path + ": " + problem;
    }
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    in.clear();
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
        return path + ": cannot read";
    if (!looks_like_rt_binary(bytes.data(), bytes.size())) {
        return path + ": neither a propload HDF5 table nor an rt-binary table";
    }
    const auto problem = from_rt_binary(bytes.data(), bytes.size(), set);
    return problem.empty() ? problem : path + ": " + problem;
}

} // namespace propload::rt

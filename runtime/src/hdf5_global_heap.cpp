#include "hdf5_global_heap.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace propload::rt {

namespace {

// HDF5 file format 3.0, "Global Heap Collection", with 8-byte lengths (propload's files, and
// HDF5's default): "GCOL", version 1, 3 reserved bytes, the collection size, then objects of a
// 16-byte header (index u16, reference count u16, 4 reserved, size u64) and data padded to 8.
constexpr char signature[4] = {'G', 'C', 'O', 'L'};
constexpr std::uint64_t header_bytes = 16, object_header_bytes = 16;
constexpr std::uint64_t max_collection_bytes = std::uint64_t{64} << 20; // propload writes < 17 MiB

std::uint64_t little_endian(const unsigned char* p, int bytes) {
    std::uint64_t v = 0;
    for (int i = bytes - 1; i >= 0; --i)
        v = (v << 8) | p[i];
    return v;
}

// The walk HDF5's H5HG__cache_heap_deserialize makes, which checks neither that it advances nor
// that an object lies inside its collection (H5HG_read then copies from beyond it): the reason
// the walk would go wrong, or empty.
std::string walk_problem(const std::vector<unsigned char>& c) {
    const std::uint64_t size = c.size();
    std::uint64_t p = header_bytes;
    while (p < size) {
        if (p + object_header_bytes > size) return ""; // the rest is free space
        const std::uint64_t index = little_endian(&c[p], 2), object = little_endian(&c[p + 8], 8);
        // Free space (index 0) counts its header in its size; any other object does not.
        if (object > size - p - (index > 0 ? object_header_bytes : 0))
            return "an object larger than its collection";
        const std::uint64_t need = index > 0 ? object_header_bytes + (object + 7) / 8 * 8 : object;
        if (need == 0) return "an object of size 0";
        if (need >= size - p) return "";
        p += need;
    }
    return "";
}

} // namespace

std::string global_heap_problem(const std::string& path) {
    std::error_code error; // the walk reads to the end: never /dev/zero or a FIFO
    const auto status = std::filesystem::status(path, error);
    if (!std::filesystem::exists(status)) return ""; // HDF5 says it cannot open it
    if (!std::filesystem::is_regular_file(status)) return "not a regular file";
    std::ifstream in(path, std::ios::binary);
    std::ifstream collection_in(path, std::ios::binary);
    if (!in || !collection_in) return "";
    std::vector<char> piece(std::size_t{1} << 20);
    std::uint64_t offset = 0; // of piece[0] in the file
    std::size_t kept = 0;     // bytes carried over from the previous piece
    while (true) {
        in.read(piece.data() + kept, static_cast<std::streamsize>(piece.size() - kept));
        const std::size_t size = kept + static_cast<std::size_t>(in.gcount());
        if (size < sizeof signature) break;
        for (std::size_t i = 0; i + sizeof signature <= size; ++i) {
            if (std::memcmp(&piece[i], signature, sizeof signature) != 0) continue;
            unsigned char header[header_bytes];
            collection_in.clear();
            collection_in.seekg(static_cast<std::streamoff>(offset + i));
            if (!collection_in.read(reinterpret_cast<char*>(header), sizeof header)) continue;
            const std::uint64_t bytes = little_endian(header + 8, 8);
            if (header[4] != 1 || bytes < header_bytes || bytes > max_collection_bytes) continue;
            std::vector<unsigned char> c(bytes);
            collection_in.seekg(static_cast<std::streamoff>(offset + i));
            if (!collection_in.read(reinterpret_cast<char*>(c.data()),
                                    static_cast<std::streamsize>(bytes)))
                continue; // truncated: HDF5 reports that itself
            if (const auto problem = walk_problem(c); !problem.empty())
                return "damaged global heap at byte " + std::to_string(offset + i) + " (" +
                       problem + ")";
        }
        if (!in) break;
        kept = sizeof signature - 1; // a signature across the boundary is found next time
        std::memmove(piece.data(), piece.data() + size - kept, kept);
        offset += size - kept;
    }
    return "";
}

} // namespace propload::rt

#include "file_digest.hpp"

#include "sha256.hpp"

#include <cstring>
#include <fstream>
#include <vector>

namespace propload::rt {

namespace {

constexpr char magic[] = "propload-sha256 ";
constexpr std::size_t magic_size = sizeof magic - 1, hex_size = 64;

// SHA-256 of everything after the block; empty when the file cannot be read to its end.
std::string digest_after_block(std::ifstream& in) {
    in.seekg(static_cast<std::streamoff>(digest_block_bytes));
    Sha256 digest;
    std::vector<char> piece(std::size_t{1} << 20);
    while (in.read(piece.data(), static_cast<std::streamsize>(piece.size())) || in.gcount() > 0)
        digest.update(reinterpret_cast<const unsigned char*>(piece.data()),
                      static_cast<std::size_t>(in.gcount()));
    return in.bad() ? std::string() : digest.hex_digest();
}

} // namespace

FileDigest check_file_digest(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char block[magic_size + hex_size];
    if (!in) return FileDigest::unreadable;
    if (!in.read(block, sizeof block) || std::memcmp(block, magic, magic_size) != 0)
        return FileDigest::absent;
    const std::string stored(block + magic_size, hex_size);
    const std::string actual = digest_after_block(in);
    if (actual.empty()) return FileDigest::unreadable;
    return actual == stored ? FileDigest::matches : FileDigest::differs;
}

std::string store_file_digest(const std::string& path) {
    std::fstream file(path, std::ios::binary | std::ios::in | std::ios::out);
    if (!file) return "cannot reopen the file to store its digest";
    std::ifstream in(path, std::ios::binary);
    const std::string digest = digest_after_block(in);
    if (digest.empty()) return "cannot read the file back to compute its digest";
    const std::string line = magic + digest + "\n";
    file.write(line.data(), static_cast<std::streamsize>(line.size()));
    file.flush();
    return file ? "" : "cannot write the digest";
}

} // namespace propload::rt

#pragma once
// The digest of a whole table file, kept in its HDF5 user block (schemas/table-v1.md): the first
// 512 bytes of the file hold "propload-sha256 ", 64 hex digits of the SHA-256 of every byte after
// the block, a newline and zeros. HDF5 ignores the block; the runtime checks it before HDF5 reads
// anything, so that a damaged file (a bit flipped in an axis, an attribute, a link name or an
// index) is refused before its structures are parsed. Standard library only.
#include <cstddef>
#include <string>

namespace propload::rt {

inline constexpr std::size_t digest_block_bytes = 512;

enum class FileDigest {
    absent,     // no digest block (tables of propload 0.1, or an unfinished table)
    matches,    // the stored digest is the file's
    differs,    // the file was changed after its digest was written
    unreadable, // the file cannot be read
};

FileDigest check_file_digest(const std::string& path);
// Writes the digest of the file into its (zeroed, 512-byte) user block; empty, or the reason.
std::string store_file_digest(const std::string& path);

} // namespace propload::rt

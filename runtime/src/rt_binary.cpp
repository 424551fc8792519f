#include "rt_binary.hpp"

#include "table_limits.hpp"

#include <cstdint>
#include <cstring>

namespace propload::rt {

namespace {

constexpr char magic[8] = {'P', 'L', 'R', 'T', 'B', 'I', 'N', '\0'};
constexpr std::uint32_t endianness = 0x01020304;

std::uint64_t fnv1a(const unsigned char* data, std::size_t size) {
    std::uint64_t h = 1469598103934665603ull;
    for (std::size_t i = 0; i < size; ++i) {
        h ^= data[i];
        h *= 1099511628211ull;
    }
    return h;
}

class Writer {
  public:
    template <class T>
    void put(const T& v) {
        const auto* p = reinterpret_cast<const unsigned char*>(&v);
        bytes.insert(bytes.end(), p, p + sizeof(T));
    }
    void pad8() {
        while (bytes.size() % 8)
            bytes.push_back(0);
    }
    std::vector<unsigned char> bytes;
};

class Reader {
  public:
    Reader(const unsigned char* d, std::size_t n) : data_(d), size_(n) {}
    template <class T>
    bool get(T& v) {
        if (size_ - pos_ < sizeof(T)) return false;
        std::memcpy(&v, data_ + pos_, sizeof(T));
        pos_ += sizeof(T);
        return true;
    }
    bool skip(std::size_t n) {
        if (size_ - pos_ < n) return false;
        pos_ += n;
        return true;
    }
    std::size_t position() const { return pos_; }
    std::size_t remaining() const { return size_ - pos_; }

  private:
    const unsigned char* data_;
    std::size_t size_, pos_ = 0;
};

} // namespace

bool looks_like_rt_binary(const unsigned char* data, std::size_t size) {
    return size >= sizeof magic && std::memcmp(data, magic, sizeof magic) == 0;
}

std::vector<unsigned char> to_rt_binary(const TableSet& set) {
    Writer w;
    w.bytes.insert(w.bytes.end(), magic, magic + sizeof magic);
    w.put(static_cast<std::uint32_t>(set.frame));
    w.put(endianness);
    const std::size_t size_offset = w.bytes.size();
    w.put(std::uint64_t{0});
    std::uint32_t count = 0;
    for (const auto& t : set.tables)
        count += t ? 1 : 0;
    w.put(count);
    w.put(std::uint32_t{0});
    for (unsigned k = 0; k < table_kind_count; ++k) {
        const auto& t = set.tables[k];
        if (!t) continue;
        w.put(std::uint32_t{k});
        w.put(static_cast<std::uint32_t>(t->components));
        for (std::size_t a = 0; a < axis_count; ++a)
            w.put(static_cast<std::uint32_t>(a < t->dimensions ? t->axes[a].size() : 0));
        w.put(std::uint32_t{0});
        for (std::size_t a = 0; a < t->dimensions; ++a) {
            for (const double b : t->axes[a].breakpoints())
                w.put(b);
        }
        w.bytes.insert(w.bytes.end(), t->status.begin(), t->status.end());
        w.pad8();
        for (std::size_t p = 0; p < t->status.size(); ++p) // every component, stored or not
            for (std::size_t c = 0; c < t->components; ++c)
                w.put(t->value(p, c));
    }
    const std::uint64_t total = w.bytes.size() + sizeof(std::uint64_t);
    std::memcpy(w.bytes.data() + size_offset, &total, sizeof total);
    w.put(fnv1a(w.bytes.data(), w.bytes.size()));
    return w.bytes;
}

std::string from_rt_binary(const unsigned char* data, std::size_t size, TableSet& set) {
    if (!looks_like_rt_binary(data, size)) return "not an rt-binary table (bad magic)";
    Reader r(data, size);
    r.skip(sizeof magic);
    std::uint32_t file_version = 0, marker = 0, count = 0, reserved = 0;
    std::uint64_t total = 0;
    if (!r.get(file_version) || !r.get(marker) || !r.get(total) || !r.get(count) ||
        !r.get(reserved)) {
        return "truncated header";
    }
    if (file_version != 1 && file_version != 2)
        return "unsupported rt-binary version " + std::to_string(file_version) +
               " (this runtime reads 1 and 2)";
    if (marker != endianness) return "written on a machine of other byte order";
    if (total != size)
        return "truncated or padded: header says " + std::to_string(total) + " bytes, got " +
               std::to_string(size);
    std::uint64_t stored = 0;
    std::memcpy(&stored, data + size - sizeof stored, sizeof stored);
    if (stored != fnv1a(data, size - sizeof stored)) return "checksum mismatch (corrupted)";
    if (count == 0 || count > table_kind_count) return "bad table count";
    TableSet result;
    result.frame = file_version == 2 ? TableFrame::cross_flow : TableFrame::angles;
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint32_t kind = 0, components = 0, pad = 0;
        std::uint32_t sizes[axis_count] = {};
        if (!r.get(kind) || !r.get(components)) return "truncated table header";
        for (auto& s : sizes) {
            if (!r.get(s)) return "truncated table header";
        }
        if (!r.get(pad) || kind >= table_kind_count || result.tables[kind])
            return "bad table header";
        if (components != (kind == 0 ? 6u : 12u)) return "bad component count";
        LookupTable t;
        t.components = components;
        t.dimensions = result.frame == TableFrame::cross_flow && kind == 0 ? 3 : 4;
        if (t.dimensions == 3 && sizes[3] != 0) return "bad axis size";
        // Sizes are checked against the bytes present before anything is allocated.
        std::size_t points = 1;
        for (std::size_t a = 0; a < t.dimensions; ++a) {
            if (sizes[a] == 0 || sizes[a] > max_axis_points) return "bad axis size";
            if (r.remaining() / sizeof(double) < sizes[a]) return "truncated axes";
            std::vector<double> b(sizes[a]);
            for (auto& v : b)
                r.get(v);
            points *= sizes[a]; // at most max_table_points * max_axis_points: no overflow
            if (points > max_table_points) return "table too large";
            t.axes[a] = GridAxis(std::move(b));
        }
        if (r.remaining() < points) return "truncated status";
        t.status.resize(points);
        for (auto& s : t.status)
            r.get(s);
        if (!r.skip((8 - r.position() % 8) % 8)) return "truncated status";
        if (r.remaining() / sizeof(double) / components < points) return "truncated values";
        t.values.resize(points * components);
        for (auto& v : t.values)
            r.get(v);
        result.tables[kind] = std::move(t);
    }
    if (r.position() + sizeof(std::uint64_t) != size) return "trailing bytes";
    if (auto problem = validate(result); !problem.empty()) return problem;
    prepare(result);
    set = std::move(result);
    return "";
}

} // namespace propload::rt

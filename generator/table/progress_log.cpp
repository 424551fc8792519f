#include "progress_log.hpp"

#include "../io/input_error.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace propload {

namespace {

constexpr char magic[8] = {'P', 'L', 'V', '2', 'P', 'R', 'O', 'G'};
constexpr std::uint8_t steady_record = 1, unsteady_record = 2;
constexpr std::uint32_t max_frequencies = 100000;

std::string header_of(const std::string& identity) {
    return std::string(magic, sizeof magic) + identity + "\n";
}

template <class T>
void put(std::vector<unsigned char>& out, const T& value) {
    const std::size_t at = out.size();
    out.resize(at + sizeof(T));
    std::memcpy(out.data() + at, &value, sizeof(T));
}

class Reader {
  public:
    Reader(const std::vector<unsigned char>& bytes, std::size_t at) : bytes_(bytes), at_(at) {}
    template <class T>
    bool get(T& value) {
        if (bytes_.size() - at_ < sizeof(T)) return false;
        std::memcpy(&value, bytes_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return true;
    }
    std::size_t position() const { return at_; }

  private:
    const std::vector<unsigned char>& bytes_;
    std::size_t at_;
};

} // namespace

ProgressLog::ProgressLog(std::string path, const std::string& identity, bool resume, bool writable)
    : path_(std::move(path)) {
    if (path_.empty()) return; // in memory only
    const std::string header = header_of(identity);
    bool keep = false;
    std::size_t whole_records_end = 0;
    if (resume) {
        std::ifstream in(path_, std::ios::binary);
        const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                               std::istreambuf_iterator<char>());
        keep = bytes.size() >= header.size() &&
               std::memcmp(bytes.data(), header.data(), header.size()) == 0;
        Reader r(bytes, keep ? header.size() : bytes.size());
        for (std::uint8_t kind = 0; keep && r.get(kind);) {
            NodeKey key{};
            if (!r.get(key)) break;
            if (kind == steady_record) {
                ReferenceSample s;
                std::uint8_t converged = 0, stalled = 0;
                if (!r.get(s.coefficients) || !r.get(converged) || !r.get(stalled)) break;
                s.converged = converged != 0;
                s.stalled = stalled != 0;
                steady_[key] = s;
            } else if (kind == unsteady_record) {
                std::uint32_t n = 0;
                if (!r.get(n) || n > max_frequencies) break;
                UnsteadyNode node;
                node.d_alpha.resize(6 * n);
                node.d_beta.resize(6 * n);
                node.status.resize(n);
                bool whole = true;
                for (auto* d : {&node.d_alpha, &node.d_beta})
                    for (auto& c : *d) {
                        double re = 0.0, im = 0.0;
                        whole = whole && r.get(re) && r.get(im);
                        c = {re, im};
                    }
                for (auto& s : node.status)
                    whole = whole && r.get(s);
                if (!whole) break;
                unsteady_[key] = std::move(node);
            } else {
                break; // damaged: what came before stands
            }
            ++records_read_;
            whole_records_end = r.position();
        }
        if (keep && whole_records_end == 0) whole_records_end = header.size();
    }
    if (!writable) {
        path_.clear(); // never written nor removed here
        return;
    }
    if (keep) {
        // Appended to, after the last whole record (a record cut by the kill is dropped).
        std::error_code error;
        std::filesystem::resize_file(path_, whole_records_end, error);
        file_ = error ? nullptr : std::fopen(path_.c_str(), "ab");
    } else {
        file_ = std::fopen(path_.c_str(), "wb");
    }
    if (!file_)
        throw InputError(path_ + ": cannot write the progress log: " + std::strerror(errno));
    if (!keep) write(std::vector<unsigned char>(header.begin(), header.end()));
}

ProgressLog::~ProgressLog() {
    if (file_) std::fclose(file_);
}

void ProgressLog::write(const std::vector<unsigned char>& record) {
    if (!file_) return;
    if (std::fwrite(record.data(), 1, record.size(), file_) != record.size() ||
        std::fflush(file_) != 0)
        throw InputError(path_ + ": cannot write the progress log: " + std::strerror(errno) +
                         "; what it holds is kept: make room and rerun with --resume");
}

void ProgressLog::append(const NodeKey& key, const ReferenceSample& sample) {
    std::vector<unsigned char> record;
    put(record, steady_record);
    put(record, key);
    put(record, sample.coefficients);
    put(record, static_cast<std::uint8_t>(sample.converged));
    put(record, static_cast<std::uint8_t>(sample.stalled));
    const std::lock_guard guard(lock_);
    steady_[key] = sample;
    write(record);
}

void ProgressLog::append(const NodeKey& key, const UnsteadyNode& node) {
    std::vector<unsigned char> record;
    put(record, unsteady_record);
    put(record, key);
    put(record, static_cast<std::uint32_t>(node.status.size()));
    for (const auto* d : {&node.d_alpha, &node.d_beta})
        for (const auto& c : *d) {
            put(record, c.real());
            put(record, c.imag());
        }
    for (const std::uint8_t s : node.status)
        put(record, s);
    const std::lock_guard guard(lock_);
    unsteady_[key] = node;
    write(record);
}

void ProgressLog::remove() {
    if (file_) std::fclose(file_);
    file_ = nullptr;
    if (!path_.empty()) std::remove(path_.c_str());
}

} // namespace propload

#pragma once
// An allocator for the integrators' vectors of components (the unsteady integrand: one vector of
// 12 complex values per frequency at every node, and the adaptive rules' temporaries). They are
// allocated and freed by the thousand per evaluation, all of one size; past the C library's
// per-thread cache (1032 bytes: six frequencies and more) each allocation took its slow path. The
// blocks of the size last freed are kept per thread (at most block_cache_capacity, about 1.4 MB
// with seven frequencies) and handed out again. Under AddressSanitizer, plain new and delete (a
// kept block would hide a use after free).
#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace propload {

namespace detail {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool keep_freed_blocks = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool keep_freed_blocks = false;
#else
inline constexpr bool keep_freed_blocks = true;
#endif
#else
inline constexpr bool keep_freed_blocks = true;
#endif

inline constexpr std::size_t block_cache_capacity = 1024;

class BlockCache {
  public:
    ~BlockCache() { release(); }
    void* take(std::size_t bytes) {
        if (bytes == bytes_ && !blocks_.empty()) {
            void* block = blocks_.back();
            blocks_.pop_back();
            return block;
        }
        return ::operator new(bytes);
    }
    void give(void* block, std::size_t bytes) {
        if (bytes != bytes_) {
            release();
            bytes_ = bytes;
        }
        if (blocks_.size() < block_cache_capacity) {
            if (blocks_.capacity() == 0) blocks_.reserve(block_cache_capacity);
            blocks_.push_back(block);
        } else {
            ::operator delete(block);
        }
    }

  private:
    void release() {
        for (void* block : blocks_)
            ::operator delete(block);
        blocks_.clear();
    }
    std::size_t bytes_ = 0;
    std::vector<void*> blocks_;
};

inline BlockCache& block_cache() {
    thread_local BlockCache cache;
    return cache;
}

} // namespace detail

template <class T>
struct IntegrandAllocator {
    using value_type = T;
    IntegrandAllocator() = default;
    template <class U>
    IntegrandAllocator(const IntegrandAllocator<U>&) {}

    T* allocate(std::size_t n) {
        if constexpr (!detail::keep_freed_blocks) return std::allocator<T>{}.allocate(n);
        return static_cast<T*>(detail::block_cache().take(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) {
        if constexpr (!detail::keep_freed_blocks) return std::allocator<T>{}.deallocate(p, n);
        detail::block_cache().give(p, n * sizeof(T));
    }
    template <class U>
    bool operator==(const IntegrandAllocator<U>&) const {
        return true;
    }
};

} // namespace propload

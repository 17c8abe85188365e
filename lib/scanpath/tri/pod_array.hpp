// pod_array.hpp: a growable array of trivially copyable values for the triangulation's hot
// arrays — no value-initialisation on growth, growth by realloc (large blocks move by
// remapping, not copying), and transparent huge pages requested for large blocks (on Linux
// with THP in "madvise" mode this removes most page faults and TLB misses of the walks).
//
// Large blocks are anonymous mappings grown by mremap: reserving generously costs address
// space only.
// Semantics: like a minimal std::vector<T> (size, capacity, push_back, resize, operator[]);
// new elements from resize() are uninitialised unless a fill value is given. Copyable.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace scanpath::tri {

// Ask the kernel for huge pages on the 2 MiB-aligned part of [p, p + bytes).
inline void advise_huge_pages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
    if (bytes < 2 * kHuge)
        return;
    const auto b = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t lo = (b + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t hi = (b + bytes) & ~(kHuge - 1);
    if (hi > lo)
        madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#else
    (void)p;
    (void)bytes;
#endif
}

template <class T> class PodArray {
    static_assert(std::is_trivially_copyable_v<T>, "PodArray holds trivially copyable values");

public:
    PodArray() = default;
    PodArray(const PodArray& o) { *this = o; }
    PodArray(PodArray&& o) noexcept { swap(o); }
    PodArray& operator=(const PodArray& o) {
        if (this != &o) {
            resize(o.n_);
            if (o.n_)
                std::memcpy(p_, o.p_, o.n_ * sizeof(T));
        }
        return *this;
    }
    PodArray& operator=(PodArray&& o) noexcept {
        if (this != &o) {
            PodArray t(std::move(o));
            swap(t);
        }
        return *this;
    }
    ~PodArray() { release(); }
    void swap(PodArray& o) noexcept {
        std::swap(p_, o.p_);
        std::swap(n_, o.n_);
        std::swap(cap_, o.cap_);
        std::swap(mapped_, o.mapped_);
    }

    std::size_t size() const { return n_; }
    bool empty() const { return n_ == 0; }
    T* data() { return p_; }
    const T* data() const { return p_; }
    T& operator[](std::size_t i) { return p_[i]; }
    const T& operator[](std::size_t i) const { return p_[i]; }
    T& back() { return p_[n_ - 1]; }
    const T* begin() const { return p_; }
    const T* end() const { return p_ + n_; }

    void reserve(std::size_t c) {
        if (c <= cap_)
            return;
        grow_to(c);
    }
    void resize(std::size_t n) {
        if (n > cap_)
            grow_to(std::max(n, cap_ + cap_ / 2 + 16));
        n_ = n;
    }
    void resize(std::size_t n, const T& fill) {
        const std::size_t old = n_;
        resize(n);
        for (std::size_t i = old; i < n; ++i)
            p_[i] = fill;
    }
    void push_back(const T& v) {
        if (n_ == cap_)
            grow_to(cap_ + cap_ / 2 + 16);
        p_[n_++] = v;
    }
    void pop_back() { --n_; }
    void clear() { n_ = 0; }
    void release() {
        free_block(p_, cap_ * sizeof(T), mapped_);
        p_ = nullptr;
        n_ = cap_ = 0;
        mapped_ = false;
    }

private:
    // Blocks from 1 MiB up are private anonymous mappings, grown with mremap (no copy, and
    // untouched capacity costs no memory); smaller ones come from malloc.
    static constexpr std::size_t kMapFrom = std::size_t{1} << 20;
    static void free_block(void* p, std::size_t bytes, bool mapped) {
        if (!p)
            return;
#if defined(__linux__)
        if (mapped) {
            munmap(p, bytes);
            return;
        }
#else
        (void)bytes;
        (void)mapped;
#endif
        std::free(p);
    }
    void grow_to(std::size_t c) {
        const std::size_t bytes = c * sizeof(T);
#if defined(__linux__)
        if (bytes >= kMapFrom) {
            void* q = nullptr;
            if (mapped_) {
                q = mremap(p_, cap_ * sizeof(T), bytes, MREMAP_MAYMOVE);
            } else {
                q = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1,
                         0);
                if (q != MAP_FAILED && n_)
                    std::memcpy(q, p_, n_ * sizeof(T));
                if (q != MAP_FAILED)
                    std::free(p_);
            }
            if (q == MAP_FAILED)
                throw std::bad_alloc();
            p_ = static_cast<T*>(q);
            cap_ = c;
            mapped_ = true;
            advise_huge_pages(p_, bytes);
            return;
        }
#endif
        void* q = std::realloc(p_, bytes);
        if (!q)
            throw std::bad_alloc();
        p_ = static_cast<T*>(q);
        cap_ = c;
    }

    T* p_ = nullptr;
    std::size_t n_ = 0, cap_ = 0;
    bool mapped_ = false;
};

} // namespace scanpath::tri

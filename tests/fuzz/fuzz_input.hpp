// fuzz_input.hpp: helpers shared by the libFuzzer targets — the fuzzer's bytes as a
// LineReader (fmemopen, no file), and a little decoder of bytes into numbers.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/io/line_reader.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace scanpath::fuzz {

// The bytes as an open stream; null for empty input (fmemopen refuses size 0).
struct MemoryFile {
    MemoryFile(const std::uint8_t* data, std::size_t size)
        : f(size ? ::fmemopen(const_cast<std::uint8_t*>(data), size, "rb") : nullptr) {}
    ~MemoryFile() {
        if (f)
            std::fclose(f);
    }
    MemoryFile(const MemoryFile&) = delete;
    MemoryFile& operator=(const MemoryFile&) = delete;
    std::FILE* f;
};

// Reads numbers off the fuzzer's bytes; zeros once they run out.
class ByteSource {
public:
    ByteSource(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}
    bool empty() const { return p_ == end_; }
    std::uint8_t byte() { return p_ == end_ ? 0 : *p_++; }
    std::int16_t int16() {
        const unsigned lo = byte();
        return static_cast<std::int16_t>(lo | (static_cast<unsigned>(byte()) << 8));
    }

private:
    const std::uint8_t* p_;
    const std::uint8_t* end_;
};

// Bits 2-3 of a flag byte as a feature kind (1 upper, 2 lower, else none).
inline FeatureKind feature_of(std::uint8_t flags) {
    const int fk = (flags >> 2) & 3;
    return fk == 1 ? FeatureKind::Upper : fk == 2 ? FeatureKind::Lower : FeatureKind::None;
}

// Aborts (a finding) unless every face and edge index is in range and no face repeats a
// vertex.
inline void check_mesh(const MeshData& m) {
    const std::size_t n = m.vertices.size();
    for (const auto& f : m.faces)
        if (f[0] >= n || f[1] >= n || f[2] >= n || f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
            std::abort();
    for (const auto& e : m.edges)
        if (e.a >= n || e.b >= n)
            std::abort();
}

} // namespace scanpath::fuzz

// fuzz_input.hpp: helpers shared by the libFuzzer targets — the fuzzer's bytes as a
// LineReader (fmemopen, no file), and a little decoder of bytes into numbers.
#pragma once

#include "scanpath/io/line_reader.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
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

} // namespace scanpath::fuzz

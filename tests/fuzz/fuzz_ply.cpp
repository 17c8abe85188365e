// fuzz_ply: the PLY mesh stream reader on arbitrary bytes. Errors must be InputError; a mesh
// it accepts must have faces and edges whose indices are in range.
#include "scanpath/core/errors.hpp"
#include "scanpath/io/ply.hpp"

#include <cstdlib>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scanpath;
    fuzz::MemoryFile mf(data, size);
    if (!mf.f)
        return 0;
    io::LineReader in(mf.f, "<fuzz>", 4096);
    try {
        const MeshData m = io::read_ply(in);
        const std::size_t n = m.vertices.size();
        for (const auto& f : m.faces)
            for (auto v : f)
                if (v >= n)
                    std::abort();
        for (const auto& e : m.edges)
            if (e.a >= n || e.b >= n)
                std::abort();
    } catch (const InputError&) {
    }
    return 0;
}

// fuzz_points: the raw points reader (xyz / CSV) on arbitrary bytes, with the default columns
// and with a column list (the mesh-segment control points and mesh-compare's point sets use
// the same reader). Errors must be InputError; every point read must be finite and in range.
#include "scanpath/core/errors.hpp"
#include "scanpath/io/points_reader.hpp"

#include <cmath>
#include <cstdlib>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scanpath;
    for (int variant = 0; variant < 2; ++variant) {
        fuzz::MemoryFile mf(data, size);
        if (!mf.f)
            return 0;
        io::LineReader in(mf.f, "<fuzz>", 4096);
        io::PointsReadOptions opt;
        if (variant == 1)
            opt.columns = {"id", "x", "y", "z", "i"};
        try {
            const auto r = io::read_points(in, opt);
            for (const auto& p : r.points)
                for (double v : p)
                    if (!std::isfinite(v) || std::fabs(v) > io::kMaxCoordinate)
                        std::abort(); // the reader let a value through it promises to refuse
        } catch (const InputError&) {
        }
    }
    return 0;
}

// fuzz_path_stream: the path stream reader on arbitrary bytes; what it accepts is written
// back (PathWriter) and read again, which must give the same paths (lossless numbers) and
// pass the end-line check of the stream it wrote.
#include "scanpath/core/errors.hpp"
#include "scanpath/io/output.hpp"
#include "scanpath/io/path_stream.hpp"

#include <cstdlib>
#include <cstring>
#include <unistd.h>

#include "fuzz_input.hpp"

namespace {

std::vector<scanpath::Path> read_paths(const std::uint8_t* data, std::size_t size,
                                       scanpath::StreamHeader& header) {
    scanpath::fuzz::MemoryFile mf(data, size);
    if (!mf.f)
        return {};
    scanpath::io::LineReader in(mf.f, "<fuzz>", 4096);
    scanpath::io::PathReader r(in);
    auto paths = r.read_all();
    header = r.header();
    return paths;
}

bool same(const scanpath::PathPoint& a, const scanpath::PathPoint& b) {
    auto eq = [](double u, double v) { return u == v; }; // -0 is written 0: == holds
    return eq(a.x, b.x) && eq(a.y, b.y) && eq(a.z, b.z) && a.inf == b.inf &&
           a.feature == b.feature && eq(a.value, b.value) && a.steiner == b.steiner;
}

// Writes `paths` as a stream and returns its text.
std::string write_paths(const std::vector<scanpath::Path>& paths,
                        const scanpath::StreamHeader& header) {
    static const std::string name = "/tmp/fuzz_path_stream." + std::to_string(::getpid());
    {
        scanpath::io::Output out(name);
        scanpath::io::PathWriter w(out, header);
        for (const auto& p : paths)
            w.write(p);
        w.finish();
        out.commit();
    }
    std::string text;
    if (std::FILE* f = std::fopen(name.c_str(), "rb")) {
        char buf[65536];
        std::size_t n;
        while ((n = std::fread(buf, 1, sizeof buf, f)) > 0)
            text.append(buf, n);
        std::fclose(f);
    }
    ::unlink(name.c_str());
    return text;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace scanpath;
    StreamHeader header;
    std::vector<Path> paths;
    try {
        paths = read_paths(data, size, header);
    } catch (const InputError&) {
        return 0;
    }
    if (!header.ours)
        header.columns = {"x", "y", "z"};
    const std::string text = write_paths(paths, header);
    StreamHeader again_header;
    const auto again = read_paths(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(),
                                  again_header); // must not throw
    if (again.size() != paths.size())
        std::abort();
    for (std::size_t k = 0; k < paths.size(); ++k) {
        if (again[k].points.size() != paths[k].points.size())
            std::abort();
        for (std::size_t i = 0; i < paths[k].points.size(); ++i)
            if (!same(again[k].points[i], paths[k].points[i]))
                std::abort();
    }
    return 0;
}

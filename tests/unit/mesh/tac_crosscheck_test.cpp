// Acceptance (issue 7): mesh-info's TAC equals path-triangulate's report. Runs the real
// path-triangulate (when it is built next to the tests) on a small scan and compares its
// --report energies with compute_mesh_info on the mesh it wrote.
#include "scanpath/io/line_reader.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/stages/mesh_info.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace scanpath;

namespace {

// The number after "key": in a JSON text (first occurrence inside "energy").
double json_number(const std::string& text, const std::string& key) {
    const auto e = text.find("\"energy\"");
    const auto k = text.find("\"" + key + "\":", e == std::string::npos ? 0 : e);
    if (k == std::string::npos)
        return std::nan("");
    return std::strtod(text.c_str() + k + key.size() + 3, nullptr);
}

// A roof scanned by 9 wavy paths with x-y jitter: no three points collinear, so no sliver
// triangles (on slivers — nearly collinear neighbours — K⁺ is ill-conditioned and any two
// implementations may differ by rounding).
void write_scan(const std::string& name) {
    std::ofstream f(name);
    f.precision(17);
    f << "# scanpath-paths v1\n# columns: x y z\n# stats: units=mm\n";
    auto jitter = [](unsigned a, unsigned b) {
        const unsigned h = (a * 2654435761u) ^ (b * 2246822519u) ^ ((a + b) * 3266489917u);
        return static_cast<double>(h % 10007u) / 10007.0 - 0.5;
    };
    for (unsigned j = 0; j < 9; ++j) {
        f << "> path=" << j << "\n";
        for (unsigned i = 0; i < 25; ++i) {
            const double x = 0.5 * i + 0.13 * (j % 3) + 0.12 * jitter(i, j);
            const double y = 0.6 * j + 0.15 * std::sin(0.7 * i + j) + 0.08 * jitter(j + 50, i);
            const double z =
                4 - 0.7 * std::fabs(x - 6) + 0.3 * std::sin(y) + 0.02 * jitter(i + 100, j + 7);
            f << x << " " << y << " " << z << "\n";
        }
    }
}

} // namespace

TEST_CASE("mesh_info: TAC and ABN equal path-triangulate's report", "[mesh]") {
    const std::string exe = std::string(SCANPATH_BINARY_DIR) + "/path-triangulate";
    if (::access(exe.c_str(), X_OK) != 0) {
        WARN("path-triangulate not built: cross-check skipped");
        return;
    }
    const std::string base = "/tmp/scanpath_taccheck_" + std::to_string(::getpid());
    write_scan(base + ".txt");
    for (const char* crit : {"delaunay", "tac", "abn"}) {
        INFO(crit);
        const std::string cmd = exe + " " + base + ".txt --criterion " + crit + " -o " + base +
                                ".ply --report " + base + ".json -q";
        REQUIRE(std::system(cmd.c_str()) == 0);
        std::ifstream rf(base + ".json");
        std::stringstream ss;
        ss << rf.rdbuf();
        const double tac = json_number(ss.str(), "tac"), abn = json_number(ss.str(), "abn");
        REQUIRE(std::isfinite(tac));
        io::LineReader in(base + ".ply");
        const auto info = compute_mesh_info(io::read_ply(in));
        CHECK(info.tac.total == Approx(tac).epsilon(1e-9));
        CHECK(info.abn.untagged == Approx(abn).epsilon(1e-9));
    }
    for (const char* ext : {".txt", ".ply", ".json"})
        std::remove((base + ext).c_str());
}

#include "scanpath/fit/cad_common.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::fit {

void append_cad_real(std::string& out, double v) {
    SCANPATH_ASSERT(std::isfinite(v), "append_cad_real: non-finite number");
    std::string s;
    io::append_number(s, v);
    const auto e = s.find('e');
    std::string mant = e == std::string::npos ? s : s.substr(0, e);
    if (mant.find('.') == std::string::npos)
        mant += ".0";
    out += mant;
    if (e != std::string::npos) {
        out += 'E';
        out.append(s, e + 1, std::string::npos);
    }
}

std::string cad_real(double v) {
    std::string s;
    append_cad_real(s, v);
    return s;
}

double max_coordinate(const Surface& s) {
    double m = 1e-300;
    for (const auto& c : s.ctrl)
        m = std::max({m, std::abs(c.x), std::abs(c.y), std::abs(c.z)});
    return m;
}

CadUnit cad_unit(const std::string& u) {
    if (u == "mm")
        return {2, "MM", ".MILLI.", 1.0, ""};
    if (u == "um")
        return {9, "UM", ".MICRO.", 1e-3, ""};
    if (u == "m")
        return {6, "M", "$", 1000.0, ""};
    if (u == "in")
        return {1, "IN", "", 25.4, "INCH"};
    if (u == "ft")
        return {4, "FT", "", 304.8, "FOOT"};
    throw UsageError("--units: unknown unit '" + u + "' (mm, um, m, in, ft)");
}

} // namespace scanpath::fit

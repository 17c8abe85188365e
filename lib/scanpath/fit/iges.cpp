#include "scanpath/fit/iges.hpp"

#include "scanpath/core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace scanpath::fit {

namespace {

std::string right(const std::string& s, std::size_t width) {
    return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

std::string hollerith(const std::string& s) {
    return std::to_string(s.size()) + "H" + s;
}

// Fields (each with its delimiter) packed into records of at most `width` columns, never
// splitting a field.
std::vector<std::string> pack_fields(const std::vector<std::string>& fields, std::size_t width) {
    std::vector<std::string> lines(1);
    for (const auto& f : fields) {
        SCANPATH_ASSERT(f.size() <= width, "IGES field longer than a record: " + f);
        if (lines.back().size() + f.size() > width)
            lines.emplace_back();
        lines.back() += f;
    }
    return lines;
}

// fields with "," between them and ";" after the last one.
std::vector<std::string> delimited(std::vector<std::string> fields) {
    for (std::size_t k = 0; k < fields.size(); ++k)
        fields[k] += k + 1 < fields.size() ? "," : ";";
    return fields;
}

void add_record(std::string& out, const std::string& body, char section, int seq) {
    SCANPATH_ASSERT(body.size() <= 72, "IGES record longer than 72 columns");
    std::string line = body;
    line.resize(72, ' ');
    out += line;
    out += section;
    out += right(std::to_string(seq), 7);
    out += '\n';
}

std::vector<std::string> global_fields(const Surface& s, const CadUnit& unit,
                                       const std::string& name) {
    const std::string date = hollerith("19700101.000000");
    const double size = max_coordinate(s);
    return {hollerith(","),
            hollerith(";"),
            hollerith(name),
            hollerith(name + ".igs"),
            hollerith("scanpath"),
            hollerith("scanpath surface-fit"),
            "32",
            "38",
            "6",
            "308",
            "17",
            hollerith(name),
            "1.0",
            std::to_string(unit.iges_flag),
            hollerith(unit.iges_name),
            "1",
            "1.0",
            date,
            cad_real(1e-10 * size),
            cad_real(max_coordinate(s)),
            hollerith("scanpath"),
            hollerith("scanpath"),
            "11",
            "0",
            date};
}

std::vector<std::string> entity_128_fields(const Surface& s) {
    std::vector<std::string> f{"128",
                               std::to_string(s.n - 1),
                               std::to_string(s.m - 1),
                               std::to_string(s.p),
                               std::to_string(s.q),
                               "0",
                               "0",
                               s.rational() ? "0" : "1",
                               "0",
                               "0"};
    for (double k : s.U)
        f.push_back(cad_real(k));
    for (double k : s.V)
        f.push_back(cad_real(k));
    for (int j = 0; j < s.m; ++j)
        for (int i = 0; i < s.n; ++i) {
            const double w = s.w[static_cast<std::size_t>(i * s.m + j)];
            SCANPATH_ASSERT(w > 0 && std::isfinite(w), "IGES: weight must be > 0");
            f.push_back(cad_real(w));
        }
    for (int j = 0; j < s.m; ++j)
        for (int i = 0; i < s.n; ++i) {
            const Vec3& c = s.ctrl[static_cast<std::size_t>(i * s.m + j)];
            f.push_back(cad_real(c.x));
            f.push_back(cad_real(c.y));
            f.push_back(cad_real(c.z));
        }
    for (const char* r : {"0.0", "1.0", "0.0", "1.0"})
        f.emplace_back(r);
    return f;
}

std::string directory_field(const std::string& s) {
    return right(s, 8);
}

} // namespace

std::string write_iges(const Surface& s, const CadUnit& unit, const std::string& name) {
    std::string out;
    add_record(out, "scanpath surface-fit: one B-spline surface, entity 128, IGES 5.3", 'S', 1);
    const auto global = pack_fields(delimited(global_fields(s, unit, name)), 72);
    for (std::size_t k = 0; k < global.size(); ++k)
        add_record(out, global[k], 'G', static_cast<int>(k + 1));
    const auto params = pack_fields(delimited(entity_128_fields(s)), 64);
    const std::string de1 = directory_field("128") + directory_field("1") + directory_field("0") +
                            directory_field("0") + directory_field("0") + directory_field("0") +
                            directory_field("0") + directory_field("0") + "00000000";
    const std::string de2 = directory_field("128") + directory_field("0") + directory_field("0") +
                            directory_field(std::to_string(params.size())) + directory_field("0") +
                            directory_field("") + directory_field("") +
                            directory_field("BSPLSURF") + directory_field("0");
    add_record(out, de1, 'D', 1);
    add_record(out, de2, 'D', 2);
    for (std::size_t k = 0; k < params.size(); ++k) {
        std::string body = params[k];
        body.resize(64, ' ');
        add_record(out, body + " " + right("1", 7), 'P', static_cast<int>(k + 1));
    }
    const std::string term = "S" + right("1", 7) + "G" + right(std::to_string(global.size()), 7) +
                             "D" + right("2", 7) + "P" + right(std::to_string(params.size()), 7);
    add_record(out, term, 'T', 1);
    return out;
}

} // namespace scanpath::fit

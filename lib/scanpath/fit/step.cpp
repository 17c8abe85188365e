#include "scanpath/fit/step.hpp"

#include "scanpath/core/errors.hpp"

#include <cmath>
#include <vector>

namespace scanpath::fit {

namespace {

// Distinct knots and their multiplicities.
void knot_runs(const std::vector<double>& k, std::string& mults, std::string& values) {
    mults = "(";
    values = "(";
    for (std::size_t a = 0; a < k.size();) {
        std::size_t b = a;
        while (b < k.size() && k[b] == k[a])
            ++b;
        if (a) {
            mults += ',';
            values += ',';
        }
        mults += std::to_string(b - a);
        append_cad_real(values, k[a]);
        a = b;
    }
    mults += ')';
    values += ')';
}

class Entities {
public:
    int add(const std::string& body) {
        text_ += "#" + std::to_string(++last_) + "=" + body + ";\n";
        return last_;
    }
    std::string ref(int id) const { return "#" + std::to_string(id); }
    const std::string& text() const { return text_; }
    int next() const { return last_ + 1; }

private:
    std::string text_;
    int last_ = 0;
};

// The length unit entity (and what it needs); returns its id.
int length_unit(Entities& e, const CadUnit& unit) {
    if (unit.conversion_name.empty())
        return e.add("(LENGTH_UNIT()NAMED_UNIT(*)SI_UNIT(" + unit.si_prefix + ",.METRE.))");
    const int mm = e.add("(LENGTH_UNIT()NAMED_UNIT(*)SI_UNIT(.MILLI.,.METRE.))");
    const int measure = e.add("LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(" +
                              cad_real(unit.mm_per_unit) + ")," + e.ref(mm) + ")");
    const int dims = e.add("DIMENSIONAL_EXPONENTS(1.0,0.0,0.0,0.0,0.0,0.0,0.0)");
    return e.add("(CONVERSION_BASED_UNIT('" + unit.conversion_name + "'," + e.ref(measure) +
                 ")LENGTH_UNIT()NAMED_UNIT(" + e.ref(dims) + "))");
}

// The representation context; returns its id.
int geometric_context(Entities& e, const CadUnit& unit, double size) {
    const int len = length_unit(e, unit);
    const int angle = e.add("(NAMED_UNIT(*)PLANE_ANGLE_UNIT()SI_UNIT($,.RADIAN.))");
    const int solid = e.add("(NAMED_UNIT(*)SI_UNIT($,.STERADIAN.)SOLID_ANGLE_UNIT())");
    const int unc = e.add("UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(" + cad_real(1e-10 * size) +
                          ")," + e.ref(len) + ",'distance_accuracy_value','confusion accuracy')");
    return e.add("(GEOMETRIC_REPRESENTATION_CONTEXT(3)GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((" +
                 e.ref(unc) + "))GLOBAL_UNIT_ASSIGNED_CONTEXT((" + e.ref(len) + "," + e.ref(angle) +
                 "," + e.ref(solid) + "))REPRESENTATION_CONTEXT('',''))");
}

// The control points (one entity each) and the surface; returns the surface's id.
int surface_entity(Entities& e, const Surface& s) {
    std::string net = "(";
    for (int i = 0; i < s.n; ++i) {
        net += i ? ",(" : "(";
        for (int j = 0; j < s.m; ++j) {
            const Vec3& c = s.ctrl[static_cast<std::size_t>(i * s.m + j)];
            const int id = e.add("CARTESIAN_POINT('',(" + cad_real(c.x) + "," + cad_real(c.y) +
                                 "," + cad_real(c.z) + "))");
            net += (j ? "," : "") + e.ref(id);
        }
        net += ")";
    }
    net += ")";
    std::string mu, ku, mv, kv;
    knot_runs(s.U, mu, ku);
    knot_runs(s.V, mv, kv);
    const std::string deg = std::to_string(s.p) + "," + std::to_string(s.q);
    if (!s.rational())
        return e.add("B_SPLINE_SURFACE_WITH_KNOTS(''," + deg + "," + net +
                     ",.UNSPECIFIED.,.F.,.F.,.F.," + mu + "," + mv + "," + ku + "," + kv +
                     ",.UNSPECIFIED.)");
    std::string w = "(";
    for (int i = 0; i < s.n; ++i) {
        w += i ? ",(" : "(";
        for (int j = 0; j < s.m; ++j) {
            const double wij = s.w[static_cast<std::size_t>(i * s.m + j)];
            SCANPATH_ASSERT(wij > 0 && std::isfinite(wij), "STEP: weight must be > 0");
            w += (j ? "," : "") + cad_real(wij);
        }
        w += ")";
    }
    w += ")";
    return e.add("(BOUNDED_SURFACE()B_SPLINE_SURFACE(" + deg + "," + net +
                 ",.UNSPECIFIED.,.F.,.F.,.F.)B_SPLINE_SURFACE_WITH_KNOTS(" + mu + "," + mv + "," +
                 ku + "," + kv +
                 ",.UNSPECIFIED.)GEOMETRIC_REPRESENTATION_ITEM()"
                 "RATIONAL_B_SPLINE_SURFACE(" +
                 w + ")REPRESENTATION_ITEM('')SURFACE())");
}

} // namespace

std::string write_step(const Surface& s, const CadUnit& unit, const std::string& name) {
    Entities e;
    const int app = e.add("APPLICATION_CONTEXT('automotive design')");
    e.add("APPLICATION_PROTOCOL_DEFINITION('international standard','automotive_design',2000," +
          e.ref(app) + ")");
    const int pctx = e.add("PRODUCT_CONTEXT(''," + e.ref(app) + ",'mechanical')");
    const int prod = e.add("PRODUCT('" + name + "','" + name + "',''," + "(" + e.ref(pctx) + "))");
    const int form = e.add("PRODUCT_DEFINITION_FORMATION('',''," + e.ref(prod) + ")");
    const int dctx =
        e.add("PRODUCT_DEFINITION_CONTEXT('part definition'," + e.ref(app) + ",'design')");
    const int pdef =
        e.add("PRODUCT_DEFINITION('design',''," + e.ref(form) + "," + e.ref(dctx) + ")");
    const int shape =
        e.add("PRODUCT_DEFINITION_SHAPE(''," + std::string("''") + "," + e.ref(pdef) + ")");
    const int gctx = geometric_context(e, unit, max_coordinate(s));
    const int surf = surface_entity(e, s);
    const int set = e.add("GEOMETRIC_SET('',(" + e.ref(surf) + "))");
    const int rep = e.add("GEOMETRICALLY_BOUNDED_SURFACE_SHAPE_REPRESENTATION('" + name + "',(" +
                          e.ref(set) + ")," + e.ref(gctx) + ")");
    e.add("SHAPE_DEFINITION_REPRESENTATION(" + e.ref(shape) + "," + e.ref(rep) + ")");
    std::string out = "ISO-10303-21;\nHEADER;\n";
    out += "FILE_DESCRIPTION(('scanpath surface-fit: one B-spline surface'),'2;1');\n";
    out += "FILE_NAME('" + name +
           ".step','1970-01-01T00:00:00',('scanpath'),('scanpath'),"
           "'scanpath surface-fit','scanpath','');\n";
    out += "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n";
    out += e.text();
    out += "ENDSEC;\nEND-ISO-10303-21;\n";
    return out;
}

} // namespace scanpath::fit

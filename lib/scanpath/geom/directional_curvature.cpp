#include "scanpath/geom/directional_curvature.hpp"

#include "scanpath/core/errors.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::geom {

namespace {

using V3 = std::array<double, 3>;

V3 sub(const PathPoint& a, const PathPoint& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 cross(const V3& a, const V3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const V3& a, const V3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm(const V3& a) {
    return std::sqrt(dot(a, a));
}
double angle_to(const V3& unit, const V3& u) {
    return std::acos(std::clamp(dot(unit, u), -1.0, 1.0));
}

} // namespace

std::vector<double> directional_curvature(const MeshData& mesh, std::array<double, 3> up,
                                          const std::vector<std::uint8_t>& face_ok) {
    const double ul = norm(up);
    SCANPATH_ASSERT(ul > 0 && std::isfinite(ul), "up vector must be non-zero");
    for (auto& c : up)
        c /= ul;
    const auto& P = mesh.vertices;
    const std::size_t nv = P.size();
    SCANPATH_ASSERT(face_ok.empty() || face_ok.size() == mesh.faces.size(), "face mask size");
    auto usable = [&](std::size_t f, V3& n, double& len) {
        if (!face_ok.empty() && !face_ok[f])
            return false;
        const auto& t = mesh.faces[f];
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            return false;
        n = cross(sub(P[t[1]], P[t[0]]), sub(P[t[2]], P[t[0]]));
        len = norm(n);
        return len > 0 && std::isfinite(len);
    };
    // Pass 1: area-weighted vertex normals (the cross product's length is twice the area).
    std::vector<V3> vn(nv, V3{0, 0, 0});
    V3 n{};
    double len = 0;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        if (!usable(f, n, len))
            continue;
        for (auto v : mesh.faces[f])
            for (int c = 0; c < 3; ++c)
                vn[v][static_cast<std::size_t>(c)] += n[static_cast<std::size_t>(c)];
    }
    // The vertex normal's angle to u, reused for every incident face; NaN when undefined.
    std::vector<double> vang(nv);
    for (std::size_t v = 0; v < nv; ++v) {
        const double l = norm(vn[v]);
        if (l > 0) {
            const V3 un{vn[v][0] / l, vn[v][1] / l, vn[v][2] / l};
            vang[v] = angle_to(un, up);
        } else {
            vang[v] = std::nan("");
        }
    }
    std::vector<V3>().swap(vn);
    // Pass 2: weighted sums.
    std::vector<double> num(nv, 0.0), den(nv, 0.0);
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        if (!usable(f, n, len))
            continue;
        const V3 un{n[0] / len, n[1] / len, n[2] / len};
        const double fang = angle_to(un, up);
        const auto& t = mesh.faces[f];
        const V3 c{(P[t[0]].x + P[t[1]].x + P[t[2]].x) / 3, (P[t[0]].y + P[t[1]].y + P[t[2]].y) / 3,
                   (P[t[0]].z + P[t[1]].z + P[t[2]].z) / 3};
        for (auto v : t) {
            if (std::isnan(vang[v]))
                continue;
            const V3 d{c[0] - P[v].x, c[1] - P[v].y, c[2] - P[v].z};
            const double dl = norm(d);
            if (!(dl > 0))
                continue;
            // sign(u·v) with |u·v| ≤ 1e-9 |v| taken as 0: a face level with P (a flat cap's
            // rim) gives 0 whatever the rounding of its centroid (scaled or moved meshes).
            const double s = dot(up, d);
            const double sg = s > 1e-9 * dl ? 1.0 : s < -1e-9 * dl ? -1.0 : 0.0;
            num[v] += (vang[v] - fang) * sg / dl;
            den[v] += 1.0 / dl;
        }
    }
    for (std::size_t v = 0; v < nv; ++v)
        num[v] = den[v] > 0 ? num[v] / den[v] : 0.0;
    return num;
}

} // namespace scanpath::geom

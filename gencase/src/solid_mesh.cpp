#include "solid_mesh.hpp"

#include <array>

#include "surge/core/errors.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace surge::gencase {

void read_stl_triangles(const std::string& file, const Transform& t, std::vector<double>& vertices,
                        std::vector<int>& triangles) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw RunError(file + ": cannot read STL file");
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto add = [&](const Vec3& v) {
        // A NaN or infinite vertex (binary STL floats) would poison CGAL's tree silently.
        if (!v.allFinite() || v.cwiseAbs().maxCoeff() > 1e15)
            throw RunError(file + ": vertex " + std::to_string(vertices.size() / 3 + 1) +
                           " is not a finite coordinate (corrupt STL?)");
        const Vec3 w = t * v;
        vertices.insert(vertices.end(), {w.x(), w.y(), w.z()});
    };
    // Binary when the size matches 84 + 50 n (ASCII files start with "solid" but some
    // binary ones do too, so the size decides).
    if (data.size() >= 84) {
        std::uint32_t n = 0;
        std::memcpy(&n, data.data() + 80, 4);
        if (data.size() == 84 + 50 * static_cast<std::size_t>(n)) {
            for (std::uint32_t f = 0; f < n; ++f) {
                const char* rec = data.data() + 84 + 50 * static_cast<std::size_t>(f) + 12;
                const int base = static_cast<int>(vertices.size() / 3);
                for (int k = 0; k < 3; ++k) {
                    float xyz[3];
                    std::memcpy(xyz, rec + 12 * k, 12);
                    add(Vec3(xyz[0], xyz[1], xyz[2]));
                }
                triangles.insert(triangles.end(), {base, base + 1, base + 2});
            }
            return;
        }
    }
    std::istringstream ss(data);
    std::string word;
    int corner = 0;
    while (ss >> word) {
        if (word != "vertex") continue;
        Vec3 v;
        ss >> v.x() >> v.y() >> v.z();
        if (!ss) throw RunError(file + ": malformed vertex in ASCII STL");
        add(v);
        if (++corner == 3) {
            const int base = static_cast<int>(vertices.size() / 3) - 3;
            triangles.insert(triangles.end(), {base, base + 1, base + 2});
            corner = 0;
        }
    }
}

void prism_triangles(const std::vector<Vec3>& base, const Vec3& axis, std::vector<double>& vertices,
                     std::vector<int>& triangles) {
    const int n = static_cast<int>(base.size());
    for (const Vec3& b : base) vertices.insert(vertices.end(), {b.x(), b.y(), b.z()});
    for (const Vec3& b : base) {
        const Vec3 t = b + axis;
        vertices.insert(vertices.end(), {t.x(), t.y(), t.z()});
    }
    // Ear clipping on the base (counter-clockwise seen from +axis).
    const Vec3 an = axis.normalized();
    std::vector<int> idx(n);
    for (int i = 0; i < n; ++i) idx[i] = i;
    std::vector<std::array<int, 3>> ears;
    auto cross_n = [&](int a, int b, int c) { return (base[b] - base[a]).cross(base[c] - base[a]).dot(an); };
    int guard = 0;
    while (idx.size() > 3 && guard++ < 10 * n) {
        const int m = static_cast<int>(idx.size());
        bool cut = false;
        for (int k = 0; k < m && !cut; ++k) {
            const int a = idx[(k + m - 1) % m], b = idx[k], c = idx[(k + 1) % m];
            if (cross_n(a, b, c) <= 0) continue;  // reflex or flat
            bool empty = true;
            for (int q : idx)
                if (q != a && q != b && q != c && cross_n(a, b, q) > 0 && cross_n(b, c, q) > 0 && cross_n(c, a, q) > 0)
                    empty = false;
            if (!empty) continue;
            ears.push_back({a, b, c});
            idx.erase(idx.begin() + k);
            cut = true;
        }
        if (!cut) break;
    }
    if (idx.size() == 3) ears.push_back({idx[0], idx[1], idx[2]});
    for (const auto& e : ears) {
        triangles.insert(triangles.end(), {e[0], e[2], e[1]});          // base faces -axis
        triangles.insert(triangles.end(), {e[0] + n, e[1] + n, e[2] + n});  // top faces +axis
    }
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        triangles.insert(triangles.end(), {i, j, j + n});
        triangles.insert(triangles.end(), {i, j + n, i + n});
    }
}

}  // namespace surge::gencase

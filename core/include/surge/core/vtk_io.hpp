// Particles to VTK XML (.vtu, one vertex cell per particle) and time series (.pvd).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace surge {

// One point-data array: n*components values, float or int.
struct VtkField {
    std::string name;
    int components = 1;
    std::vector<float> f;        // used when !is_int
    std::vector<std::int32_t> i; // used when is_int
    bool is_int = false;
};

// Writes points (3 doubles each) and fields as binary-appended, zlib-compressed .vtu.
void write_vtu(const std::string& path, const std::vector<double>& points,
               const std::vector<VtkField>& fields);

// Polygons (e.g. a body's surface) as .vtp: points (3 doubles each), each polygon a list of
// point indices, and one int32 cell-data value per polygon for each named field.
struct VtkPolygons {
    std::vector<double> points;
    std::vector<std::vector<std::int32_t>> polygons;
    std::vector<std::pair<std::string, std::vector<std::int32_t>>> cell_fields;
};
void write_vtp(const std::string& path, const VtkPolygons& surface);

// A ParaView collection: (time, relative file name) pairs.
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& steps);

}  // namespace surge

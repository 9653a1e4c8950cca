#include "surge/core/vtk_io.hpp"

#include "surge/core/errors.hpp"

#include <tinyxml2.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkCellData.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <filesystem>

namespace surge {

void write_vtu(const std::string& path, const std::vector<double>& points,
               const std::vector<VtkField>& fields) {
    const vtkIdType n = static_cast<vtkIdType>(points.size() / 3);
    vtkNew<vtkDoubleArray> coords;
    coords->SetNumberOfComponents(3);
    coords->SetNumberOfTuples(n);
    std::copy(points.begin(), points.end(), coords->GetPointer(0));
    vtkNew<vtkPoints> pts;
    pts->SetData(coords);

    // One VTK_VERTEX per particle: offsets 0..n, connectivity 0..n-1.
    vtkNew<vtkIdTypeArray> offsets, conn;
    offsets->SetNumberOfValues(n + 1);
    conn->SetNumberOfValues(n);
    for (vtkIdType k = 0; k < n; ++k) {
        offsets->SetValue(k, k);
        conn->SetValue(k, k);
    }
    offsets->SetValue(n, n);
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, conn);

    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(pts);
    grid->SetCells(VTK_VERTEX, cells);
    for (const VtkField& fld : fields) {
        if (fld.is_int) {
            vtkNew<vtkIntArray> a;
            a->SetName(fld.name.c_str());
            a->SetNumberOfComponents(fld.components);
            a->SetNumberOfTuples(n);
            std::copy(fld.i.begin(), fld.i.end(), a->GetPointer(0));
            grid->GetPointData()->AddArray(a);
        } else {
            vtkNew<vtkFloatArray> a;
            a->SetName(fld.name.c_str());
            a->SetNumberOfComponents(fld.components);
            a->SetNumberOfTuples(n);
            std::copy(fld.f.begin(), fld.f.end(), a->GetPointer(0));
            grid->GetPointData()->AddArray(a);
        }
    }
    vtkNew<vtkXMLUnstructuredGridWriter> w;
    w->SetFileName(path.c_str());
    w->SetInputData(grid);
    w->SetDataModeToAppended();
    w->SetCompressorTypeToLZ4();  // fast; ParaView reads it
    if (w->Write() != 1) throw RunError(path + ": cannot write VTK file");
}

void write_vtp(const std::string& path, const VtkPolygons& surface) {
    vtkNew<vtkDoubleArray> coords;
    coords->SetNumberOfComponents(3);
    coords->SetNumberOfTuples(static_cast<vtkIdType>(surface.points.size() / 3));
    std::copy(surface.points.begin(), surface.points.end(), coords->GetPointer(0));
    vtkNew<vtkPoints> pts;
    pts->SetData(coords);
    vtkNew<vtkCellArray> polys;
    for (const auto& poly : surface.polygons) {
        polys->InsertNextCell(static_cast<vtkIdType>(poly.size()));
        for (std::int32_t k : poly) polys->InsertCellPoint(k);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    for (const auto& [name, values] : surface.cell_fields) {
        if (values.size() != surface.polygons.size())
            throw RunError(path + ": cell field " + name + " has the wrong length (bug)");
        vtkNew<vtkIntArray> a;
        a->SetName(name.c_str());
        a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
        std::copy(values.begin(), values.end(), a->GetPointer(0));
        pd->GetCellData()->AddArray(a);
    }
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(path.c_str());
    w->SetInputData(pd);
    w->SetDataModeToAppended();
    w->SetCompressorTypeToLZ4();
    if (w->Write() != 1) throw RunError(path + ": cannot write VTK file");
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& steps) {
    tinyxml2::XMLDocument doc;
    doc.InsertEndChild(doc.NewDeclaration());
    auto* root = doc.NewElement("VTKFile");
    root->SetAttribute("type", "Collection");
    root->SetAttribute("version", "0.1");
    root->SetAttribute("byte_order", "LittleEndian");
    doc.InsertEndChild(root);
    auto* coll = doc.NewElement("Collection");
    root->InsertEndChild(coll);
    for (const auto& [t, file] : steps) {
        auto* ds = doc.NewElement("DataSet");
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.9g", t);
        ds->SetAttribute("timestep", buf);
        ds->SetAttribute("group", "");
        ds->SetAttribute("part", "0");
        ds->SetAttribute("file", file.c_str());
        coll->InsertEndChild(ds);
    }
    // Write next to the target and rename, so a reader never sees half a file.
    const std::string tmp = path + ".tmp";
    if (doc.SaveFile(tmp.c_str()) != tinyxml2::XML_SUCCESS)
        throw RunError(path + ": cannot write .pvd file");
    std::filesystem::rename(tmp, path);
}

}  // namespace surge

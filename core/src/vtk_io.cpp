#include "surge/core/vtk_io.hpp"

#include "surge/core/errors.hpp"
#include "surge/core/staging.hpp"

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

namespace {
// VTK writes into memory; the file is written whole or not at all (core/staging.hpp), so
// a full disk never leaves a truncated .vtu under its final name.
template <class Writer>
void write_atomically(Writer& w, const std::string& path) {
    w->SetWriteToOutputString(true);
    if (w->Write() != 1) throw surge::RunError(path + ": cannot write VTK file (in memory)");
    const std::string bytes = w->GetOutputString();
    surge::write_text_atomic(path, bytes);
}
}  // namespace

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
    w->SetInputData(grid);
    w->SetDataModeToAppended();
    w->SetCompressorTypeToLZ4();  // fast; ParaView reads it
    write_atomically(w, path);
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
    w->SetInputData(pd);
    w->SetDataModeToAppended();
    w->SetCompressorTypeToLZ4();
    write_atomically(w, path);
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
    // Written whole or not at all, so a reader never sees half a file.
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    write_text_atomic(path, std::string(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1)));
}

}  // namespace surge

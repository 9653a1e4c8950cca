"""Renders one snapshot of a particle series (CASEDIR/out/parts.pvd) to a PNG: fluid
particles coloured by a point array (velocity magnitude by default), boundary particles
grey, optional body surfaces solid. 2-D cases (zero y extent) are seen in the x-z plane.

Run it through scripts/render_particles.sh, which gives it a virtual X display; it needs
only VTK's Python modules (vtkmodules), so it runs under ParaView's pvbatch or under
Debian's python3 with python3-vtk9. Documented in docs/plots.md.
"""

import argparse
import math
import os
import sys
import xml.etree.ElementTree as ElementTree

PROGRAM = "render_particles"
EXIT_BAD_INPUT = 2
FLUID_TYPE, FLOATING_TYPE = 3, 2  # Type array: 0 fixed, 1 moving, 2 floating, 3 fluid
UNITS = {"Vel": "m/s", "Rhop": "kg/m³", "Press": "Pa"}
BACKGROUND, BOUNDARY_GREY, BODY_GREY = (1, 1, 1), (0.55, 0.55, 0.55), (0.35, 0.3, 0.25)
BAR_BAND, CAPTION_BAND = 0.2, 0.08  # image fractions kept for the colour bar and the caption


class InputError(Exception):
    """Bad input: the message names the file or option and what was expected."""


def parse_arguments():
    parser = argparse.ArgumentParser(
        prog=PROGRAM,
        description="Render a particle snapshot of a .pvd series (surge's CASEDIR/out/"
        "parts.pvd) to PNG, coloured by a point array; 2-D cases are seen in the x-z plane.",
        epilog="Prints the time rendered and the number of points. Exit code 2 on bad "
        "input. Run as scripts/render_particles.sh (virtual display). See docs/plots.md.")
    parser.add_argument("series", metavar="PARTS.pvd",
                        help="particle series (.pvd), or a single .vtu/.vtp file")
    parser.add_argument("--bodies", action="append", default=[], metavar="FILE",
                        help="body geometry (.pvd series or .vtp/.vtu file, e.g. the bodies.pvd "
                        "of `surge post vtk`) drawn as a solid surface in place of the floating "
                        "particles; repeat for several")
    parser.add_argument("--time", type=float, metavar="T",
                        help="time to render, s: the nearest output (default: the last)")
    parser.add_argument("--field", default="Vel", metavar="NAME",
                        help="point array to colour by, its magnitude for vectors "
                        "(default: Vel; surge writes Vel, Rhop, Press, Idp, Type, Mk)")
    parser.add_argument("--size", default="1200x600", metavar="WxH",
                        help="image size in pixels (default: 1200x600)")
    parser.add_argument("-o", "--output", required=True, metavar="OUT.png", help="PNG to write")
    return parser.parse_args()


def parse_size(text):
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise InputError(f"--size '{text}': expected WIDTHxHEIGHT in pixels, e.g. 1200x600") from None
    if not (16 <= width <= 16384 and 16 <= height <= 16384):
        raise InputError(f"--size '{text}': width and height must be 16 to 16384 pixels")
    return width, height


def series_entries(path):
    """[(time, file)] of a .pvd collection, in time order; a lone .vtu/.vtp has no time."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file (expected a .pvd series or a .vtu/.vtp file)")
    if path.lower().endswith((".vtu", ".vtp")):
        return [(None, path)]
    if not path.lower().endswith(".pvd"):
        raise InputError(f"{path}: expected a .pvd series or a .vtu/.vtp file")
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as error:
        raise InputError(f"{path}: not an XML file ({error}); expected a ParaView .pvd "
                         "collection") from None
    folder = os.path.dirname(path)
    entries = []
    for dataset in root.iter("DataSet"):
        try:
            time = float(dataset.get("timestep", "0"))
        except ValueError:
            raise InputError(f"{path}: DataSet timestep '{dataset.get('timestep')}' is not "
                             "a number") from None
        if not dataset.get("file"):
            raise InputError(f"{path}: a DataSet element has no 'file' attribute")
        entries.append((time, os.path.join(folder, dataset.get("file"))))
    if not entries:
        raise InputError(f"{path}: no DataSet elements (expected a ParaView .pvd collection)")
    return sorted(entries)


def pick_entry(path, entries, time):
    """The output nearest to time (the last if time is None)."""
    if time is None:
        return entries[-1]
    if entries[0][0] is None:
        raise InputError(f"{path}: a single file holds no times; --time needs a .pvd series")
    first, last = entries[0][0], entries[-1][0]
    span = max(last - first, 1e-12)
    if time < first - 1e-9 * span or time > last + 1e-9 * span:
        raise InputError(f"{path}: --time {time:g} is outside the series, which holds "
                         f"t = {first:g} to {last:g} s")
    return min(entries, key=lambda entry: abs(entry[0] - time))


def read_dataset(path):
    from vtkmodules.vtkCommonCore import vtkObject
    from vtkmodules.vtkIOXML import (vtkXMLGenericDataObjectReader, vtkXMLPolyDataReader,
                                     vtkXMLUnstructuredGridReader)
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file (listed in the .pvd series)")
    lower = path.lower()
    if lower.endswith(".vtu"):
        reader = vtkXMLUnstructuredGridReader()
    elif lower.endswith(".vtp"):
        reader = vtkXMLPolyDataReader()
    else:
        reader = vtkXMLGenericDataObjectReader()
    reader.SetFileName(path)
    vtkObject.GlobalWarningDisplayOff()  # a bad file gets our one error line, not VTK's
    reader.Update()
    vtkObject.GlobalWarningDisplayOn()
    data = reader.GetOutputDataObject(0)
    if data is None or data.GetNumberOfPoints() == 0:
        raise InputError(f"{path}: no points read (expected a VTK XML .vtu or .vtp file)")
    return data


def point_cloud(points, values):
    """A vtkPolyData of vertices at points (N x 3) carrying the scalar values."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    import numpy as np
    cloud = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    cloud.SetPoints(vtk_points)
    vertices = vtkCellArray()
    for i in range(len(points)):
        vertices.InsertNextCell(1)
        vertices.InsertCellPoint(i)
    cloud.SetVerts(vertices)
    scalars = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=True)
    scalars.SetName("value")
    cloud.GetPointData().SetScalars(scalars)
    return cloud


def field_values(path, data, field):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy as np
    point_data = data.GetPointData()
    array = point_data.GetArray(field)
    if array is None:
        names = [point_data.GetArrayName(i) for i in range(point_data.GetNumberOfArrays())]
        raise InputError(f"{path}: no point array '{field}'; available: "
                         + ", ".join(f"'{n}'" for n in names))
    values = vtk_to_numpy(array).astype(np.float64)
    if values.ndim == 2:  # a vector or tensor: its magnitude
        return np.linalg.norm(values, axis=1), f"{field} magnitude"
    return values, field


def particle_spacing(points):
    """Median nearest-neighbour distance of a sample: dp, to size the drawn particles."""
    from vtkmodules.vtkCommonCore import vtkIdList
    from vtkmodules.vtkCommonDataModel import vtkKdTreePointLocator
    import numpy as np
    if len(points) < 2:
        return 0.0
    cloud = point_cloud(points, np.zeros(len(points)))
    locator = vtkKdTreePointLocator()
    locator.SetDataSet(cloud)
    locator.BuildLocator()
    ids, distances = vtkIdList(), []
    for i in np.linspace(0, len(points) - 1, min(len(points), 200)).astype(int):
        locator.FindClosestNPoints(2, points[i], ids)
        other = ids.GetId(1) if ids.GetId(0) == i else ids.GetId(0)
        distances.append(np.linalg.norm(points[other] - points[i]))
    return float(np.median(distances))


def body_actor(path, time):
    from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
    from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper
    entries = series_entries(path)
    timed = time is not None and entries[0][0] is not None
    nearest = min(entries, key=lambda e: abs(e[0] - time)) if timed else entries[-1]
    dataset = read_dataset(nearest[1])
    when = "" if nearest[0] is None else f" at t = {nearest[0]:.9g} s"
    print(f"body surface: {dataset.GetNumberOfCells()} faces from {nearest[1]}{when}")
    surface = vtkGeometryFilter()
    surface.SetInputData(dataset)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*BODY_GREY)
    return actor


def cool_to_warm(low, high):
    """ParaView's default diverging map (Moreland 2009), from blue to red."""
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction
    colours = vtkColorTransferFunction()
    colours.SetColorSpaceToDiverging()
    colours.AddRGBPoint(low, 0.230, 0.299, 0.754)
    colours.AddRGBPoint(high, 0.706, 0.016, 0.150)
    return colours


def particle_actor(cloud, colours, point_size, colour=None):
    from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(cloud)
    if colour is None:
        mapper.SetLookupTable(colours)
        mapper.UseLookupTableScalarRangeOn()
    else:
        mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetPointSize(point_size)
    # Squares of side dp tile a lattice without gaps; spheres only where they show as such.
    actor.GetProperty().SetRenderPointsAsSpheres(point_size >= 6)
    if colour is not None:
        actor.GetProperty().SetColor(*colour)
    return actor


def place_camera(renderer, bounds, width, height):
    """2-D (zero y extent): camera on the -y side, x to the right, z up, parallel
    projection fitting the particles. 3-D: an oblique view from -y and above.
    Returns whether the case is 2-D and the pixels per metre at the focal plane."""
    camera = renderer.GetActiveCamera()
    x0, x1, y0, y1, z0, z1 = bounds
    centre = ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)
    extent = max(x1 - x0, y1 - y0, z1 - z0, 1e-12)
    two_d = (y1 - y0) <= 1e-9 * extent
    camera.SetFocalPoint(*centre)
    camera.SetViewUp(0, 0, 1)
    if two_d:
        camera.SetPosition(centre[0], centre[1] - 2 * extent, centre[2])
        camera.ParallelProjectionOn()
        half_height = 1.06 * max((z1 - z0) / 2, (x1 - x0) / 2 * height / width)
        camera.SetParallelScale(half_height)
        renderer.ResetCameraClippingRange()
        return two_d, height / (2 * half_height)
    camera.SetPosition(centre[0] - 0.6 * extent, centre[1] - 1.6 * extent, centre[2] + 0.9 * extent)
    renderer.ResetCamera(*bounds)
    distance = camera.GetDistance()
    view_height = 2 * distance * math.tan(math.radians(camera.GetViewAngle()) / 2)
    return two_d, height / view_height


def add_labels(window, colours, field, title, time, source, count):
    """The colour bar in a band at the bottom, the caption in one at the top, each its
    own renderer so that neither covers particles."""
    from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkTextActor
    bar = vtkScalarBarActor()
    bar.SetLookupTable(colours)
    bar.SetOrientationToHorizontal()
    bar.SetTitle(title + (f" [{UNITS[field]}]" if field in UNITS else ""))
    bar.SetNumberOfLabels(5)
    bar.SetLabelFormat("%.3g")
    bar.SetPosition(0.25, 0.05)
    bar.SetWidth(0.5)
    bar.SetHeight(0.9)
    bar.UnconstrainedFontSizeOn()  # fixed sizes: readable whatever the image size
    bar.GetTitleTextProperty().SetFontSize(16)
    bar.GetLabelTextProperty().SetFontSize(14)
    for text in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        text.SetColor(0, 0, 0)
        text.BoldOff()
        text.ShadowOff()
        text.ItalicOff()
    caption = vtkTextActor()
    when = f"t = {time:.4f} s" if time is not None else os.path.basename(source)
    caption.SetInput(f"{when}    {count} particles")
    caption.GetTextProperty().SetColor(0, 0, 0)
    caption.GetTextProperty().SetFontSize(18)
    caption.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
    caption.SetPosition(0.01, 0.15)
    for actor, viewport in ((bar, (0, 0, 1, BAR_BAND)), (caption, (0, 1 - CAPTION_BAND, 1, 1))):
        band = vtkRenderer()
        band.SetBackground(*BACKGROUND)
        band.SetViewport(*viewport)
        band.AddActor2D(actor)
        window.AddRenderer(band)


def write_png(window, path):
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        raise InputError(f"{path}: could not be written")


def particle_groups(data, with_bodies):
    """Masks of the particles to colour (fluid) and to draw grey (other particles; floating
    ones not when body surfaces stand for them). Without a Type array all are coloured."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    count = data.GetNumberOfPoints()
    types = data.GetPointData().GetArray("Type")
    if types is None:
        return np.ones(count, bool), np.zeros(count, bool)
    types = vtk_to_numpy(types)
    fluid = types == FLUID_TYPE
    if not fluid.any():
        return np.ones(count, bool), np.zeros(count, bool)
    grey = ~fluid & ((types != FLOATING_TYPE) if with_bodies else True)
    return fluid, grey


def render(args, data, time, part_file, width, height):
    """Draws the snapshot and writes the PNG; returns what the summary lines print."""
    import importlib
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow
    for backend in ("vtkRenderingOpenGL2", "vtkRenderingFreeType"):  # OpenGL drawing, text
        importlib.import_module("vtkmodules." + backend)

    values, title = field_values(part_file, data, args.field)
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
    fluid, grey = particle_groups(data, bool(args.bodies))
    low, high = float(values[fluid].min()), float(values[fluid].max())
    colours = cool_to_warm(low, high if high > low else low + 1e-12)

    renderer = vtkRenderer()
    renderer.SetBackground(*BACKGROUND)
    renderer.SetViewport(0, BAR_BAND, 1, 1 - CAPTION_BAND)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    two_d, pixels_per_metre = place_camera(renderer, data.GetBounds(), width,
                                           height * (1 - BAR_BAND - CAPTION_BAND))
    # one particle spacing wide, so that particles tile the fluid; capped for sparse data
    point_size = min(32.0, max(1.0, math.ceil(particle_spacing(points[fluid]) * pixels_per_metre)))
    renderer.AddActor(particle_actor(point_cloud(points[fluid], values[fluid]), colours, point_size))
    if grey.any():
        renderer.AddActor(particle_actor(point_cloud(points[grey], values[grey]), colours,
                                         point_size, colour=BOUNDARY_GREY))
    for body in args.bodies:
        renderer.AddActor(body_actor(body, time))
    add_labels(window, colours, args.field, title, time, part_file, len(points))
    renderer.ResetCameraClippingRange()
    window.Render()
    write_png(window, args.output)
    return len(points), int(fluid.sum()), two_d, title, low, high


def main():
    args = parse_arguments()
    width, height = parse_size(args.size)
    folder = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(folder):
        raise InputError(f"{args.output}: folder {folder} does not exist")
    if not args.output.lower().endswith(".png"):
        raise InputError(f"-o {args.output}: expected a file name ending in .png")
    for body in args.bodies:
        series_entries(body)  # a missing body file fails before any rendering
    time, part_file = pick_entry(args.series, series_entries(args.series), args.time)
    data = read_dataset(part_file)

    count, coloured, two_d, title, low, high = render(args, data, time, part_file, width, height)

    requested = "" if args.time is None else f" (requested {args.time:g} s)"
    when = f"t = {time:.9g} s{requested}" if time is not None else "a single file (no time)"
    unit = f" {UNITS[args.field]}" if args.field in UNITS else ""
    print(f"rendered {when} from {part_file}")
    print(f"points: {count} ({coloured} coloured), {'2-D x-z view' if two_d else '3-D view'}")
    print(f"field {title}: {low:.6g} to {high:.6g}{unit}")
    print(f"wrote {args.output} ({width}x{height})")


if __name__ == "__main__":
    try:
        main()
    except InputError as error:
        print(f"{PROGRAM}: error: {error}", file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)

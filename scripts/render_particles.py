"""Renders one snapshot of a particle series (CASEDIR/out/parts.pvd) to a PNG: fluid
particles coloured by a point array (velocity magnitude by default), boundary particles
grey, optional body surfaces solid, axes in metres. 2-D cases (zero y extent) are seen in
the x-z plane. --box or --around-mk zooms on a region or a body.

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
AXIS_MARGINS = (80, 15, 50, 12)  # 2-D: pixels left, right, bottom, top for the axes' labels
LABEL_SPACING = (70, 30)  # 2-D: at most one x label per 70 pixels, one z label per 30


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
    parser.add_argument("--box", metavar="XMIN,ZMIN,XMAX,ZMAX",
                        help="show only this region, m: xmin,zmin,xmax,zmax in 2-D, "
                        "xmin,ymin,zmin,xmax,ymax,zmax in 3-D (default: every particle)")
    parser.add_argument("--around-mk", type=int, metavar="MK",
                        help="zoom on the particles of this absolute mk (a floating body: "
                        "case_summary.json lists the mks), with --margin around them")
    parser.add_argument("--margin", type=float, metavar="M",
                        help="with --around-mk: metres shown around the body (default: twice "
                        "its largest extent)")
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


def parse_box(text):
    """--box: 4 numbers (2-D: xmin,zmin,xmax,zmax) or 6 (3-D); returns (lo, hi) as 3-vectors
    with None for the axis a 2-D box leaves free (y)."""
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise InputError(f"--box '{text}': expected numbers xmin,zmin,xmax,zmax (2-D) or "
                         "xmin,ymin,zmin,xmax,ymax,zmax (3-D), in metres") from None
    if len(values) == 4:
        lo, hi = [values[0], None, values[1]], [values[2], None, values[3]]
    elif len(values) == 6:
        lo, hi = values[:3], values[3:]
    else:
        raise InputError(f"--box '{text}': expected 4 numbers (2-D: xmin,zmin,xmax,zmax) or "
                         f"6 (3-D: xmin,ymin,zmin,xmax,ymax,zmax), got {len(values)}")
    if not all(math.isfinite(v) for v in values):
        raise InputError(f"--box '{text}': the numbers must be finite")
    for axis, (a, b) in enumerate(zip(lo, hi)):
        if a is not None and not a < b:
            raise InputError(f"--box '{text}': {'xyz'[axis]}min must be less than {'xyz'[axis]}max")
    return lo, hi


def describe_extent(bounds, two_d):
    x0, x1, y0, y1, z0, z1 = bounds
    y = "" if two_d else f", y {y0:.6g} to {y1:.6g}"
    return f"x {x0:.6g} to {x1:.6g}{y}, z {z0:.6g} to {z1:.6g} m"


def view_region(args, data, points):
    """(lo, hi) of the region to show (3-vectors), or None for everything, from --box or
    --around-mk; an InputError when the region holds no particle."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    bounds = data.GetBounds()
    two_d = (bounds[3] - bounds[2]) <= 1e-9 * max(bounds[1] - bounds[0], bounds[5] - bounds[4], 1e-12)
    if args.box and args.around_mk is not None:
        raise InputError("--box and --around-mk: give one of them")
    if args.margin is not None and args.around_mk is None:
        raise InputError("--margin needs --around-mk MK")
    if args.box:
        lo, hi = parse_box(args.box)
        if two_d and lo[1] is not None:
            raise InputError(f"--box '{args.box}': a 2-D case takes 4 numbers xmin,zmin,xmax,zmax")
        if not two_d and lo[1] is None:
            raise InputError(f"--box '{args.box}': a 3-D case takes 6 numbers "
                             "xmin,ymin,zmin,xmax,ymax,zmax")
        if two_d:
            lo[1], hi[1] = bounds[2], bounds[3]
        inside = np.all((points >= np.array(lo) - 1e-12) & (points <= np.array(hi) + 1e-12), axis=1)
        if not inside.any():
            raise InputError(f"--box '{args.box}': outside the particles, which span "
                             + describe_extent(bounds, two_d))
        return lo, hi
    if args.around_mk is None:
        return None
    mks = data.GetPointData().GetArray("Mk")
    if mks is None:
        raise InputError("--around-mk: the file has no 'Mk' point array")
    mks = vtk_to_numpy(mks)
    body = points[mks == args.around_mk]
    if len(body) == 0:
        types = data.GetPointData().GetArray("Type")
        floating = sorted(set(mks[vtk_to_numpy(types) == FLOATING_TYPE])) if types is not None else []
        present = ", ".join(str(int(m)) for m in floating) or "none"
        raise InputError(f"--around-mk {args.around_mk}: no particle has that mk (floating "
                         f"bodies' mks: {present})")
    lo, hi = body.min(axis=0), body.max(axis=0)
    margin = args.margin if args.margin is not None else 2 * float(np.max(hi - lo))
    if not margin >= 0:
        raise InputError(f"--margin {args.margin:g}: expected a length >= 0 in metres")
    lo, hi = list(lo - margin), list(hi + margin)
    if two_d:
        lo[1], hi[1] = bounds[2], bounds[3]
    return lo, hi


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


def fit_2d(bounds, width, height):
    """Pixels per metre and focal point that fit a 2-D region into what the axes' margins
    leave of a width x height viewport."""
    x0, x1, y0, y1, z0, z1 = bounds
    left, right, bottom, top = AXIS_MARGINS
    ppm = min((width - left - right) / max(x1 - x0, 1e-12), (height - bottom - top) / max(z1 - z0, 1e-12))
    focal = ((x0 + x1) / 2 - 0.5 * (left - right) / ppm, (y0 + y1) / 2,
             (z0 + z1) / 2 - 0.5 * (bottom - top) / ppm)
    return ppm, focal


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
        # The region fills what the axes' margins leave, its centre shifted accordingly.
        ppm, focal = fit_2d(bounds, width, height)
        camera.SetFocalPoint(*focal)
        camera.SetPosition(focal[0], focal[1] - 2 * extent, focal[2])
        camera.ParallelProjectionOn()
        camera.SetParallelScale(height / (2 * ppm))
        renderer.ResetCameraClippingRange()
        return two_d, ppm
    camera.SetPosition(centre[0] - 0.6 * extent, centre[1] - 1.6 * extent, centre[2] + 0.9 * extent)
    renderer.ResetCamera(*bounds)
    distance = camera.GetDistance()
    view_height = 2 * distance * math.tan(math.radians(camera.GetViewAngle()) / 2)
    return two_d, height / view_height


def nice_span(low, high, max_steps=8):
    """(low', high', labels): [low, high] widened to whole steps of 1, 2, 2.5 or 5 x 10^k,
    3 to max_steps of them (the fewest that widen it least), so that evenly spaced labels
    are round numbers."""
    span = max(high - low, 1e-12)
    best = None
    for steps_wanted in range(3, max(3, max_steps) + 1):
        power = 10 ** math.floor(math.log10(span / steps_wanted))
        for mantissa in (1, 2, 2.5, 5, 10):
            step = mantissa * power
            lo = math.floor(low / step + 1e-9) * step
            hi = math.ceil(high / step - 1e-9) * step
            count = round((hi - lo) / step)
            if 3 <= count <= max(3, max_steps) and (best is None or hi - lo < best[1] - best[0] - 1e-12 * span):
                best = (lo, hi, count + 1)
    return best if best else (low, high, 5)


def tick_labels(low, high, count):
    """Round-number labels of count evenly spaced ticks from low to high (a nice_span)."""
    step = (high - low) / max(count - 1, 1)
    decimals = max(0, math.ceil(-math.log10(step) - 1e-9))
    if abs(round(step / 10 ** -decimals) - step / 10 ** -decimals) > 1e-6:
        decimals += 1  # 0.25, 2.5: one more digit
    labels = []
    for i in range(count):
        text = f"{low + i * step:.{decimals}f}"
        labels.append("0" if float(text) == 0 else text)
    return labels


def axes_actors(renderer, bounds, two_d, ppm, ticks):
    """Axes with ticks in metres: in 2-D an x axis under and a z axis left of the shown
    region (the axis lines and ticks pinned to its corners, round-number labels beside the
    ticks); in 3-D VTK's cube axes on the outer edges. 2-D: ppm pixels per metre, ticks
    the number of ticks along x and z."""
    from vtkmodules.vtkRenderingAnnotation import vtkAxisActor2D, vtkCubeAxesActor
    from vtkmodules.vtkRenderingCore import vtkTextActor
    x0, x1, y0, y1, z0, z1 = bounds

    def text(value, at, horizontal, vertical, size=13, angle=0):
        actor = vtkTextActor()
        actor.SetInput(value)
        actor.GetPositionCoordinate().SetCoordinateSystemToWorld()
        actor.GetPositionCoordinate().SetValue(*at)
        prop = actor.GetTextProperty()
        prop.SetFontSize(size)
        prop.SetColor(0, 0, 0)
        prop.SetOrientation(angle)
        getattr(prop, "SetJustificationTo" + horizontal)()
        getattr(prop, "SetVerticalJustificationTo" + vertical)()
        return actor

    if two_d:
        actors = []
        px = 1.0 / ppm  # one pixel in metres
        nx, nz = ticks
        for p1, p2, count in (((x0, y0, z0), (x1, y0, z0), nx), ((x0, y0, z1), (x0, y0, z0), nz)):
            axis = vtkAxisActor2D()  # the line and its ticks; labels are text actors below
            axis.GetPositionCoordinate().SetCoordinateSystemToWorld()
            axis.GetPositionCoordinate().SetValue(*p1)
            axis.GetPosition2Coordinate().SetCoordinateSystemToWorld()
            axis.GetPosition2Coordinate().SetValue(*p2)
            axis.SetNumberOfLabels(count)
            axis.AdjustLabelsOff()
            axis.LabelVisibilityOff()
            axis.TitleVisibilityOff()
            axis.GetProperty().SetColor(0, 0, 0)
            actors.append(axis)
        for i, label in enumerate(tick_labels(x0, x1, nx)):
            x = x0 + i * (x1 - x0) / (nx - 1)
            actors.append(text(label, (x, y0, z0 - 8 * px), "Centered", "Top"))
        for i, label in enumerate(tick_labels(z0, z1, nz)):
            z = z0 + i * (z1 - z0) / (nz - 1)
            actors.append(text(label, (x0 - 8 * px, y0, z), "Right", "Centered"))
        actors.append(text("x [m]", ((x0 + x1) / 2, y0, z0 - 28 * px), "Centered", "Top", 15))
        actors.append(text("z [m]", (x0 - 62 * px, y0, (z0 + z1) / 2), "Centered", "Bottom", 15, 90))
        return actors
    axes = vtkCubeAxesActor()
    axes.SetBounds(*bounds)
    axes.SetCamera(renderer.GetActiveCamera())
    axes.SetXTitle("x [m]")
    axes.SetYTitle("y [m]")
    axes.SetZTitle("z [m]")
    axes.SetXUnits("")
    axes.SetYUnits("")
    axes.SetZUnits("")
    axes.SetFlyModeToOuterEdges()
    axes.SetScreenSize(12)
    for i in range(3):
        for text in (axes.GetTitleTextProperty(i), axes.GetLabelTextProperty(i)):
            text.SetColor(0, 0, 0)
    for prop in (axes.GetXAxesLinesProperty(), axes.GetYAxesLinesProperty(), axes.GetZAxesLinesProperty()):
        prop.SetColor(0, 0, 0)
    return [axes]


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
    region = view_region(args, data, points)
    bounds = data.GetBounds()
    if region is not None:
        lo, hi = region
        bounds = (lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])
    view_height = height * (1 - BAR_BAND - CAPTION_BAND)
    two_d = bounds[3] - bounds[2] <= 1e-9 * max(bounds[1] - bounds[0], bounds[5] - bounds[4], 1e-12)
    ticks = None
    if two_d:
        # Whole label steps of x and z (the axes then carry round numbers), at most one label
        # per LABEL_SPACING pixels of each axis; the particles in that view are drawn.
        ppm = fit_2d(bounds, width, view_height)[0]
        x_lo, x_hi, nx = nice_span(bounds[0], bounds[1], int((bounds[1] - bounds[0]) * ppm / LABEL_SPACING[0]))
        z_lo, z_hi, nz = nice_span(bounds[4], bounds[5], int((bounds[5] - bounds[4]) * ppm / LABEL_SPACING[1]))
        bounds = (x_lo, x_hi, bounds[2], bounds[3], z_lo, z_hi)
        ticks = (nx, nz)
    spacing = particle_spacing(points[fluid])  # of the whole snapshot, before any zoom
    colour_from = fluid  # the particles whose values span the colour bar
    if region is not None:
        lo, hi = np.array(bounds[0::2]), np.array(bounds[1::2])
        inside = np.all((points >= lo - 1e-12) & (points <= hi + 1e-12), axis=1)
        if (fluid & inside).any():  # the colours of what is in view (else of the whole snapshot)
            colour_from = fluid & inside
        fluid, grey = fluid & inside, grey & inside
    low, high = float(values[colour_from].min()), float(values[colour_from].max())
    colours = cool_to_warm(low, high if high > low else low + 1e-12)

    renderer = vtkRenderer()
    renderer.SetBackground(*BACKGROUND)
    renderer.SetViewport(0, BAR_BAND, 1, 1 - CAPTION_BAND)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    two_d, pixels_per_metre = place_camera(renderer, bounds, width, view_height)
    # one particle spacing wide, so that particles tile the fluid; capped for sparse data
    point_size = min(32.0, max(1.0, math.ceil(spacing * pixels_per_metre)))
    if fluid.any():
        renderer.AddActor(particle_actor(point_cloud(points[fluid], values[fluid]), colours, point_size))
    if grey.any():
        renderer.AddActor(particle_actor(point_cloud(points[grey], values[grey]), colours,
                                         point_size, colour=BOUNDARY_GREY))
    for body in args.bodies:
        renderer.AddActor(body_actor(body, time))
    for axis in axes_actors(renderer, bounds, two_d, pixels_per_metre, ticks):
        renderer.AddActor(axis)
    add_labels(window, colours, args.field, title, time, part_file, int(fluid.sum() + grey.sum()))
    renderer.ResetCameraClippingRange()
    window.Render()
    write_png(window, args.output)
    return int(fluid.sum() + grey.sum()), int(fluid.sum()), two_d, title, low, high, bounds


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

    count, coloured, two_d, title, low, high, bounds = render(args, data, time, part_file,
                                                              width, height)

    requested = "" if args.time is None else f" (requested {args.time:g} s)"
    when = f"t = {time:.9g} s{requested}" if time is not None else "a single file (no time)"
    unit = f" {UNITS[args.field]}" if args.field in UNITS else ""
    print(f"rendered {when} from {part_file}")
    print(f"points: {count} ({coloured} coloured), {'2-D x-z view' if two_d else '3-D view'}")
    print(f"view: {describe_extent(bounds, two_d)}")
    print(f"field {title}: {low:.6g} to {high:.6g}{unit}")
    print(f"wrote {args.output} ({width}x{height})")


if __name__ == "__main__":
    try:
        main()
    except InputError as error:
        print(f"{PROGRAM}: error: {error}", file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)

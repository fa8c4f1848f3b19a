"""Renders a flow picture headlessly with ParaView (run by render_flow.sh under pvbatch): the
insect's mask as a solid surface, an isosurface of |omega| or Q at a multiple of its standard
deviation (or at a given value), coloured by a chosen field, and a slice coloured by another
field (e.g. the pressure difference dp = p_turb - p_lam), with camera presets like the paper's.
Fields are FLUSI-compatible HDF5 files (one dataset, attribute domain_size), read with h5py.
Usage (through render_flow.sh): see --help."""
import argparse
import os
import sys

import h5py
import numpy as np
from paraview import servermanager  # noqa: F401  (pvbatch's connection)
from paraview.simple import (ColorBy, Contour, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar,
                             Render, SaveScreenshot, Show, Slice, TrivialProducer)
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData


def read_field(path):
    """(values in C order (nz, ny, nx), dataset name, domain size (3), time) of a field file."""
    if not os.path.isfile(path):
        sys.exit(f"render_flow: {path}: no such file")
    try:
        with h5py.File(path, "r") as f:
            names = list(f.keys())
            if len(names) != 1:
                sys.exit(f"render_flow: {path}: expected one field dataset, found {names}")
            d = f[names[0]]
            if d.ndim != 3 or "domain_size" not in d.attrs:
                sys.exit(f"render_flow: {path}: dataset '{names[0]}' is not a 3-D field with domain_size")
            time = float(d.attrs["time"][0]) if "time" in d.attrs else 0.0
            return d[...].astype(np.float64), names[0], np.array(d.attrs["domain_size"], dtype=float), time
    except OSError as e:
        sys.exit(f"render_flow: {path}: not a readable HDF5 file ({e})")


def image(fields):
    """One vtkImageData holding every field (all on one grid) as point arrays."""
    shape, length = fields[0][1].shape, fields[0][2]
    img = vtkImageData()
    nz, ny, nx = shape
    img.SetDimensions(nx, ny, nz)
    img.SetSpacing(length[0] / nx, length[1] / ny, length[2] / nz)
    for name, values, size, path in fields:
        if values.shape != shape or not np.allclose(size, length):
            sys.exit(f"render_flow: {path}: grid {values.shape[::-1]} / box {size} differs from {shape[::-1]} / {length}")
        array = numpy_to_vtk(np.ascontiguousarray(values).ravel(), deep=True)  # x fastest, as VTK
        array.SetName(name)
        img.GetPointData().AddArray(array)
    return img


def show_bar(lut, view):
    """The colour legend, in black on the white background."""
    bar = GetScalarBar(lut, view)
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    bar.Visibility = 1


def place_camera(view, length, preset, centre):
    diagonal = float(np.linalg.norm(length))
    directions = {"oblique": (-0.55, -1.0, 0.6), "top": (0.0, 0.0, 1.0), "side": (0.0, -1.0, 0.0)}
    d = np.array(directions[preset])
    view.CameraFocalPoint = list(centre)
    view.CameraPosition = list(centre + 1.0 * diagonal * d / np.linalg.norm(d))
    view.CameraViewUp = [0.0, 1.0, 0.0] if preset == "top" else [0.0, 0.0, 1.0]
    view.CameraParallelProjection = 0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out", help="the PNG to write")
    p.add_argument("--mask", help="mask_NNNNNN.h5: the solids, drawn as the surface mask = 0.5")
    p.add_argument("--iso", help="vorabs_/Q_NNNNNN.h5: the field of the isosurface")
    p.add_argument("--sigma", type=float, default=2.0, help="isosurface at SIGMA standard deviations (default 2)")
    p.add_argument("--iso-value", type=float, help="isosurface at this value instead")
    p.add_argument("--color", help="field file colouring the isosurface (default: a single colour)")
    p.add_argument("--slice", help="field file drawn on a slice z = const (e.g. dp_NNNNNN.h5)")
    p.add_argument("--slice-z", type=float, help="the slice's z (default: the middle of the box)")
    p.add_argument("--camera", choices=["oblique", "top", "side"], default="oblique")
    p.add_argument("--size", default="1200x800", help="WIDTHxHEIGHT in pixels")
    a = p.parse_args()
    if not (a.mask or a.iso or a.slice):
        sys.exit("render_flow: nothing to draw: give --mask, --iso and/or --slice")
    width, height = (int(v) for v in a.size.lower().split("x"))

    paths = [f for f in (a.mask, a.iso, a.color, a.slice) if f]
    read = {path: read_field(path) for path in dict.fromkeys(paths)}
    fields, names = [], {}
    for path, v in read.items():  # one array per file, named by its dataset (p, p_2, ... where repeated)
        name, k = v[1], 2
        while name in names.values():
            name, k = f"{v[1]}_{k}", k + 1
        names[path] = name
        fields.append((name, v[0], v[2], path))
    length, time = fields[0][2], read[paths[0]][3]
    source = TrivialProducer()
    source.GetClientSideObject().SetOutput(image(fields))
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [width, height]
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 1
    view.OrientationAxesLabelColor = [0.0, 0.0, 0.0]
    if a.mask:
        solid = Contour(Input=source, ContourBy=["POINTS", names[a.mask]], Isosurfaces=[0.5])
        d = Show(solid, view)
        ColorBy(d, None)
        d.DiffuseColor = [0.35, 0.35, 0.38]
    if a.iso:
        values = read[a.iso][0]
        level = a.iso_value if a.iso_value is not None else a.sigma * float(values.std())
        print(f"render_flow: isosurface {names[a.iso]} = {level:.6g}" +
              ("" if a.iso_value is not None else f" ({a.sigma:g} sigma, sigma = {values.std():.6g})"))
        iso = Contour(Input=source, ContourBy=["POINTS", names[a.iso]], Isosurfaces=[level], ComputeScalars=1)
        d = Show(iso, view)
        if a.color:
            ColorBy(d, ("POINTS", names[a.color]))
            d.RescaleTransferFunctionToDataRange(True, False)
            show_bar(GetColorTransferFunction(names[a.color]), view)
        else:
            ColorBy(d, None)
            d.DiffuseColor = [0.85, 0.45, 0.2]
        d.Opacity = 0.75
    if a.slice:
        z = a.slice_z if a.slice_z is not None else 0.5 * length[2]
        cut = Slice(Input=source)
        cut.SliceType = "Plane"
        cut.SliceType.Origin = [0.5 * length[0], 0.5 * length[1], z]
        cut.SliceType.Normal = [0.0, 0.0, 1.0]
        d = Show(cut, view)
        ColorBy(d, ("POINTS", names[a.slice]))
        lut = GetColorTransferFunction(names[a.slice])
        lut.ApplyPreset("Cool to Warm", True)
        extent = float(np.abs(read[a.slice][0]).max()) or 1.0
        lut.RescaleTransferFunction(-extent, extent)  # symmetric: dp = 0 is white
        show_bar(lut, view)
    Render(view)  # the first render places ParaView's default camera; ours replaces it
    # The camera looks at the solids' centroid where there are solids, else at the box's centre.
    centre = 0.5 * length
    if a.mask and read[a.mask][0].max() > 0.5:
        inside = np.argwhere(read[a.mask][0] > 0.5)  # (z, y, x) indices
        centre = inside.mean(axis=0)[::-1] * length / np.array(read[a.mask][0].shape[::-1])
    place_camera(view, length, a.camera, centre)
    Render(view)
    SaveScreenshot(a.out, view, ImageResolution=[width, height])
    print(f"render_flow: wrote {a.out} (t = {time:g}, camera {a.camera})")


main()

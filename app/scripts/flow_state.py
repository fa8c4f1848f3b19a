"""Writes a ParaView state file (.pvsm) for looking at a run interactively: the XDMF series or
snapshot the run wrote (fields.xmf, fields_NNNNNN.xmf), the solids as the surface mask = 0.5 and
an isosurface of |omega| (or any saved field) at a given value, in the oblique camera of
render_flow.py. Open it with File > Load State ("Search files under specified directory" moves it
to another folder). Run by pvbatch or pvpython (through render_flow.sh --state, which provides
the display):
  bash app/scripts/render_flow.sh --state bee.pvsm fields.xmf [--iso-field vorabs] [--iso-value 20]"""
import argparse
import os
import sys

from paraview.simple import (ColorBy, Contour, GetActiveViewOrCreate, LoadState, Render, ResetSession, SaveScreenshot,
                             SaveState, Show, XDMFReader)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("state", help="the .pvsm to write")
    p.add_argument("xmf", help="the run's fields.xmf or fields_NNNNNN.xmf")
    p.add_argument("--iso-field", default="vorabs", help="the field of the isosurface (default vorabs)")
    p.add_argument("--iso-value", type=float, help="its value (default: half the field's maximum)")
    p.add_argument("--mask-field", default="mask")
    p.add_argument("--render", help="then load the state afresh and render it into this PNG (a check)")
    a = p.parse_args()
    if not os.path.isfile(a.xmf):
        sys.exit(f"flow_state: {a.xmf}: no such file")
    reader = XDMFReader(registrationName=os.path.basename(a.xmf), FileNames=[os.path.abspath(a.xmf)])
    reader.UpdatePipelineInformation()
    arrays = list(reader.PointData.keys())
    for name in (a.mask_field, a.iso_field):
        if name not in arrays:
            sys.exit(f"flow_state: {a.xmf}: no field '{name}' (it has {arrays})")
    view = GetActiveViewOrCreate("RenderView")
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    solid = Contour(registrationName="solids (mask = 0.5)", Input=reader, ContourBy=["POINTS", a.mask_field],
                    Isosurfaces=[0.5])
    d = Show(solid, view)
    ColorBy(d, None)
    d.DiffuseColor = [0.35, 0.35, 0.38]
    reader.UpdatePipeline()
    low, high = reader.PointData[a.iso_field].GetRange()
    value = a.iso_value if a.iso_value is not None else 0.5 * high
    iso = Contour(registrationName=f"{a.iso_field} = {value:g}", Input=reader, ContourBy=["POINTS", a.iso_field],
                  Isosurfaces=[value])
    d = Show(iso, view)
    ColorBy(d, None)
    d.DiffuseColor = [0.85, 0.45, 0.2]
    d.Opacity = 0.75
    Render(view)
    view.CameraPosition = [p - 1.0 * q for p, q in zip(view.CameraFocalPoint, [0.55 * 8, 1.0 * 8, -0.6 * 8])]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    SaveState(a.state)
    print(f"flow_state: wrote {a.state} ({a.mask_field} surface, {a.iso_field} = {value:g}) for {a.xmf}")
    if a.render:
        ResetSession()
        LoadState(a.state)
        view = GetActiveViewOrCreate("RenderView")
        SaveScreenshot(a.render, view, ImageResolution=[480, 320])
        print(f"flow_state: loaded {a.state} again and rendered it into {a.render}")


main()

"""Opens a capsph run in ParaView with each of its three XDMF readers and checks what a user
sees (docs/output_format.md, "ParaView"): every snapshot time, `velocity` and `acceleration` as
3-component point arrays (velocity the active vectors), the density's colour range that of the
fluid alone, and `step`, `time` and the legend's names as field data. Optionally renders the
last snapshot coloured by density with velocity glyphs.

    xvfb-run -a pvpython --force-offscreen-rendering tests/cli/paraview_check.py RUN_DIR [OUT.png]

Needs Debian's paraview and python3-paraview (and xvfb for a machine without a display);
ctest runs it as cli.paraview when CMake finds pvpython and xvfb-run.
"""
import glob
import os
import sys

import h5py
import numpy as np
from paraview import servermanager as sm
from paraview import simple as pv

READERS = {"XDMF Reader": lambda f: pv.XDMFReader(FileNames=[f]),
           "Xdmf3 Reader S": lambda f: pv.Xdmf3ReaderS(FileName=[f]),
           "Xdmf3 Reader T": lambda f: pv.Xdmf3ReaderT(FileName=[f])}


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def fetch(reader, time):
    reader.UpdatePipeline(time)
    data = sm.Fetch(reader)
    return data.GetBlock(0) if data.IsA("vtkMultiBlockDataSet") else data


def main():
    run = sys.argv[1]
    snaps = sorted(glob.glob(os.path.join(run, "snapshots", "snap_*.h5")))
    with h5py.File(snaps[-1], "r") as f:
        times = []
        last = {"step": int(f.attrs["step"]), "n": int(f.attrs["particle_count"]),
                "kind": f["fields/kind"][()], "rho": f["fields/rho"][()],
                "legend": {k: [n.decode() for n in v[()]] for k, v in f["legend"].items()}}
    for path in snaps:
        with h5py.File(path, "r") as f:
            times.append(float(f.attrs["time"]))
    fluid = last["kind"] == 0
    expected_range = (last["rho"][fluid].min(), last["rho"][fluid].max())
    for name, make in READERS.items():
        reader = make(os.path.join(run, "particles.xmf"))
        reader.UpdatePipelineInformation()
        if list(reader.TimestepValues) != times:
            fail(f"{name}: times {list(reader.TimestepValues)} != the snapshots' {times}")
        data = fetch(reader, times[-1])
        if data.GetNumberOfPoints() != last["n"] or data.GetNumberOfCells() != last["n"]:
            fail(f"{name}: {data.GetNumberOfPoints()} points, {data.GetNumberOfCells()} cells")
        points = data.GetPointData()
        for vector in ("velocity", "acceleration"):
            a = points.GetArray(vector)
            if a is None or a.GetNumberOfComponents() != 3:
                fail(f"{name}: no 3-component point array '{vector}'")
        if points.GetVectors() is None or points.GetVectors().GetName() != "velocity":
            fail(f"{name}: velocity is not the active vector array")
        got = points.GetArray("rho").GetRange(0)
        if not np.allclose(got, expected_range, rtol=0, atol=0):
            fail(f"{name}: rho range {got}, the fluid's is {expected_range}")
        field = data.GetFieldData()
        step = field.GetArray("step")
        if step is None or int(step.GetTuple1(0)) != last["step"]:
            fail(f"{name}: field data step missing or not {last['step']}")
        for index_field, names in last["legend"].items():
            for k, label in enumerate(names):
                a = field.GetArray(f"{index_field}={label}")
                if a is None or int(a.GetTuple1(0)) != k:
                    fail(f"{name}: field data '{index_field}={label}' missing or not {k}")
        arrays = [points.GetArrayName(i) for i in range(points.GetNumberOfArrays())]
        print(f"{name}: {len(times)} times, {last['n']} points and cells; point arrays "
              f"{', '.join(arrays)}; rho range {got[0]:.6g}..{got[1]:.6g} (fluid only); "
              f"field data {field.GetNumberOfArrays()} arrays, step {int(step.GetTuple1(0))}")
        if len(sys.argv) > 2 and name == "XDMF Reader":
            render(reader, times[-1], sys.argv[2])
        pv.Delete(reader)
    print("ok")


def render(reader, time, png):
    view = pv.CreateRenderView()
    view.ViewSize = [900, 700]
    view.ViewTime = time
    shown = pv.Show(reader, view)
    shown.SetRepresentationType("Points")
    shown.PointSize = 3
    pv.ColorBy(shown, ("POINTS", "rho"))
    shown.RescaleTransferFunctionToDataRange(True, False)
    shown.SetScalarBarVisibility(view, True)
    glyphs = pv.Glyph(Input=reader, GlyphType="Arrow")
    glyphs.OrientationArray = ["POINTS", "velocity"]
    glyphs.ScaleArray = ["POINTS", "velocity"]
    glyphs.GlyphMode = "Every Nth Point"
    glyphs.Stride = 7
    pv.Show(glyphs, view)
    view.InteractionMode = "2D"
    pv.ResetCamera(view)
    pv.SaveScreenshot(png, view)
    print(f"rendered {png}")


if __name__ == "__main__":
    main()

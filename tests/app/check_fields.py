#!/usr/bin/python3
"""Checks the fields and XDMF a run of restart_case.ini wrote (3-D Taylor-Green, 32^3):
dataset names, FLUSI attributes, values at t = 0 against the exact field, and that every XDMF
item points at an existing dataset of the stated shape, precision and time.
Usage: check_fields.py RUN_DIR"""
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

run = sys.argv[1]
checks = failures = 0


def expect(ok, what):
    global checks, failures
    checks += 1
    if not ok:
        failures += 1
        print("FAIL:", what)


n, L = 32, 2 * math.pi
x = np.arange(n) * L / n
Z, Y, X = np.meshgrid(x, x, x, indexing="ij")  # file dims are (nz, ny, nx)

with h5py.File(f"{run}/ux_000000.h5", "r") as f:
    expect(list(f.keys()) == ["ux"], f"ux_000000.h5 holds one dataset 'ux': {list(f.keys())}")
    d = f["ux"]
    expect(d.shape == (n, n, n), f"shape {d.shape}")
    expect(d.dtype == np.float64, f"field_precision=double gives float64: {d.dtype}")
    a = d.attrs
    expect(a["time"][0] == 0.0 and a["viscosity"][0] == 0.01 and a["epsi"][0] == 0.0, "time/viscosity/epsi")
    expect(np.allclose(a["domain_size"], [L, L, L]) and np.all(a["origin"] == 0), "domain_size/origin")
    expect(list(a["nxyz"]) == [n, n, n], f"nxyz {list(a['nxyz'])}")
    params = a["params"].decode() if isinstance(a["params"], bytes) else str(a["params"])
    expect("nx=32;" in params and "[Saving]" in params, "params attribute holds the effective parameters")
    expect(np.max(np.abs(d[...] - np.sin(X) * np.cos(Y) * np.cos(Z))) < 1e-12, "ux(t=0) = sin x cos y cos z")
with h5py.File(f"{run}/vorabs_000000.h5", "r") as f:
    w = np.sqrt((np.cos(X) * np.sin(Y) * np.sin(Z)) ** 2 + (np.sin(X) * np.cos(Y) * np.sin(Z)) ** 2
                + (2 * np.sin(X) * np.sin(Y) * np.cos(Z)) ** 2)
    expect(np.max(np.abs(f["vorabs"][...] - w)) < 1e-10, "vorabs(t=0) = |curl u|")


def check_grid(grid, where):
    time = float(grid.find("Time").get("Value"))
    dims = grid.find("Topology").get("Dimensions")
    expect(dims == f"{n} {n} {n}", f"{where}: topology {dims}")
    items = [i for i in grid.iter("DataItem") if i.get("Format") == "HDF"]
    expect(len(items) >= 7, f"{where}: {len(items)} HDF items")
    for item in items:
        file, dataset = item.text.strip().split(":/")
        path = os.path.join(run, file)
        expect(os.path.exists(path), f"{where}: {file} exists")
        if not os.path.exists(path):
            continue
        with h5py.File(path, "r") as h:
            expect(dataset in h, f"{where}: {file} has /{dataset}")
            d = h[dataset]
            expect(" ".join(map(str, d.shape)) == item.get("Dimensions"), f"{where}: {file} dims")
            expect(int(item.get("Precision")) == d.dtype.itemsize, f"{where}: {file} precision")
            expect(abs(d.attrs["time"][0] - time) < 1e-12, f"{where}: {file} time {d.attrs['time'][0]} vs {time}")
    names = {a.get("Name") for a in grid.findall("Attribute")}
    expect({"ux", "uy", "uz", "u", "vorx", "vory", "vorz", "vor", "vorabs"} <= names, f"{where}: attributes {names}")


series = ET.parse(f"{run}/fields.xmf").getroot().find("Domain").find("Grid")
expect(series.get("CollectionType") == "Temporal", "fields.xmf is a temporal collection")
grids = series.findall("Grid")
snapshots = sorted(glob.glob(f"{run}/ux_*.h5"))
expect(len(grids) == len(snapshots) and len(grids) >= 2, f"{len(grids)} grids for {len(snapshots)} snapshots")
for g in grids:
    check_grid(g, "fields.xmf")
for single in sorted(glob.glob(f"{run}/fields_*.xmf")):
    check_grid(ET.parse(single).getroot().find("Domain").find("Grid"), os.path.basename(single))
print(f"fields and XDMF: {checks - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)

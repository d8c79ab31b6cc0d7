#!/usr/bin/python3
"""Checks a capsph output directory the way ParaView would read it: particles.xmf parses as XML,
every HDF5 dataset it references exists with the declared dimensions, vectors have three
components, the field data (step, time, the legend's names) agrees with the snapshot files, the
times increase, and every file records the run metadata.
Usage: check_output.py OUTPUT_DIR [MIN_SNAPSHOTS]"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py

out = sys.argv[1]
min_snapshots = int(sys.argv[2]) if len(sys.argv) > 2 else 2
root = ET.parse(os.path.join(out, "particles.xmf")).getroot()
grids = [g for g in root.iter("Grid") if g.get("GridType") != "Collection"]
assert len(grids) >= min_snapshots, f"{len(grids)} snapshots, expected >= {min_snapshots}"
times = []
for grid in grids:
    times.append(float(grid.find("Time").get("Value")))
    field_data = {}
    for attribute in grid.iter("Attribute"):
        item = attribute.find("DataItem")
        if attribute.get("Center") == "Grid":  # field data, inline
            assert item.get("Format") == "XML", f"field data {attribute.get('Name')} not inline"
            field_data[attribute.get("Name")] = float(item.text)
            continue
        dims = [int(d) for d in item.get("Dimensions").split()]
        expected = 2 if attribute.get("AttributeType") == "Vector" else 1
        assert len(dims) == expected and (expected == 1 or dims[1] == 3), \
            f"{attribute.get('Name')}: {attribute.get('AttributeType')} of dimensions {dims}"
    for item in grid.iter("DataItem"):
        if item.get("Format") != "HDF":
            continue
        path, dataset = item.text.strip().split(":")
        dims = [int(d) for d in item.get("Dimensions").split()]
        with h5py.File(os.path.join(out, path), "r") as f:
            assert dataset in f, f"{path} has no {dataset}"
            assert list(f[dataset].shape) == dims, f"{path}:{dataset} {f[dataset].shape} != {dims}"
            for key in ("scene_text", "code_version", "physics_revision", "backend", "threads",
                        "parameters"):
                assert key in f["run"], f"{path} lacks run/{key}"
            assert field_data["step"] == f.attrs["step"], f"{path}: field data step differs"
            assert field_data["time"] == f.attrs["time"], f"{path}: field data time differs"
            for index_field, names in f["legend"].items():
                for k, name in enumerate(names[()]):
                    label = f"{index_field}={name.decode()}"
                    assert field_data.get(label) == k, f"{path}: field data {label} != {k}"
assert times == sorted(times) and len(set(times)) == len(times), f"times not increasing: {times}"
with open(os.path.join(out, "series.csv")) as f:
    text = f.read()
assert "# code_version" in text and "time,step,dt" in text, "series.csv lacks metadata or header"
assert os.path.exists(os.path.join(out, "run.toml"))
print(f"ok: {len(grids)} snapshots, t = {times[0]} .. {times[-1]} s")

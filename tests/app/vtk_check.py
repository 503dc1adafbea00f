#!/usr/bin/env python3
"""Reads a VtkSeriesWriter run folder with VTK's own XML reader and checks it against
expected.json written by tests/app/vtk_writer_test.cpp. Exit code 0 when every check passes.

Usage: vtk_check.py RUN_DIR
"""
import json
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import vtk
from vtk.util.numpy_support import vtk_to_numpy


def fail(message):
    print(f"vtk_check: {message}", file=sys.stderr)
    sys.exit(1)


def close(a, b):
    # Values were stored as float32; compare at float32 precision.
    return math.isclose(float(a), float(b), rel_tol=1e-6, abs_tol=1e-6)


def read_polydata(path):
    reader = vtk.vtkXMLPolyDataReader()
    errors = []
    reader.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    reader.SetFileName(str(path))
    reader.Update()
    if errors or reader.GetOutput() is None:
        fail(f"{path}: vtkXMLPolyDataReader reported an error")
    return reader.GetOutput()


def check_file(path, expected, particle, time):
    data = read_polydata(path)
    time_value = data.GetFieldData().GetArray("TimeValue")
    if time_value is None or time_value.GetValue(0) != time:
        fail(f"{path}: field data TimeValue missing or not {time}")
    if data.GetNumberOfPoints() != expected["points"]:
        fail(f"{path}: {data.GetNumberOfPoints()} points, expected {expected['points']}")
    if data.GetNumberOfVerts() != expected["points"]:
        fail(f"{path}: {data.GetNumberOfVerts()} vertex cells, expected {expected['points']}")

    point_data = data.GetPointData()
    arrays = {}
    for name in ("velocity", "pressure", "density", "kind", "id", "speed", "density_error",
                 "kernel_sum"):
        array = point_data.GetArray(name)
        if array is None:
            fail(f"{path}: no point array '{name}'")
        arrays[name] = vtk_to_numpy(array)
    if point_data.GetArray("velocity").GetNumberOfComponents() != 3:
        fail(f"{path}: velocity does not have 3 components")
    if point_data.GetArray("vorticity") is not None:
        fail(f"{path}: the empty vorticity field was written")
    if point_data.GetArray("kind").GetDataTypeAsString() != "unsigned char":
        fail(f"{path}: kind is not UInt8")
    if point_data.GetArray("id").GetDataTypeAsString() != "int":
        fail(f"{path}: id is not Int32")

    matches = [i for i, v in enumerate(arrays["id"]) if v == particle["id"]]
    if len(matches) != 1:
        fail(f"{path}: particle id {particle['id']} found {len(matches)} times")
    i = matches[0]
    position = data.GetPoint(i)
    checks = [("position", position, particle["position"]),
              ("velocity", arrays["velocity"][i], particle["velocity"]),
              ("pressure", [arrays["pressure"][i]], [particle["pressure"]]),
              ("density", [arrays["density"][i]], [particle["density"]]),
              ("speed", [arrays["speed"][i]], [particle["speed"]]),
              ("kind", [arrays["kind"][i]], [particle["kind"]])]
    for name, got, want in checks:
        if len(got) != len(want) or not all(close(g, w) for g, w in zip(got, want)):
            fail(f"{path}: {name} of particle {particle['id']} is {list(got)}, expected {want}")


def main():
    if len(sys.argv) != 2:
        fail("usage: vtk_check.py RUN_DIR")
    run_dir = Path(sys.argv[1])
    expected = json.loads((run_dir / "expected.json").read_text())

    # vtkPVDReader is ParaView's, not VTK's; the .pvd is plain XML.
    collection = ET.parse(run_dir / "particles.pvd").getroot()
    if collection.get("type") != "Collection":
        fail("particles.pvd is not a VTK Collection")
    datasets = collection.findall("./Collection/DataSet")
    times = [float(d.get("timestep")) for d in datasets]
    if times != expected["times"]:
        fail(f"particles.pvd times {times}, expected {expected['times']}")

    for dataset, particle, time in zip(datasets, expected["particles"], times):
        check_file(run_dir / dataset.get("file"), expected, particle, time)
    print(f"vtk_check: {len(datasets)} files read with VTK {vtk.vtkVersion.GetVTKVersion()}: ok")


if __name__ == "__main__":
    main()

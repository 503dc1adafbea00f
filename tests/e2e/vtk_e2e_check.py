#!/usr/bin/env python3
"""Opens a run folder's VTK output with VTK's own readers, as ParaView would: every .vtp named
in particles.pvd loads, holds the run's particles and the plainly named fields, and the .pvd
times are physical seconds that increase. Usage: vtk_e2e_check.py RUN_DIR PARTICLES"""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import vtk

run, particles = Path(sys.argv[1]), int(sys.argv[2])
datasets = ET.parse(run / "particles.pvd").getroot().findall(".//DataSet")
if len(datasets) < 2:
    sys.exit(f"particles.pvd lists {len(datasets)} files")
times = [float(d.get("timestep")) for d in datasets]
if times != sorted(times) or times[0] != 0.0:
    sys.exit(f"pvd times are not increasing from 0: {times}")
for d in datasets:
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(run / d.get("file")))
    reader.Update()
    data = reader.GetOutput()
    if data.GetNumberOfPoints() != particles:
        sys.exit(f"{d.get('file')}: {data.GetNumberOfPoints()} points, expected {particles}")
    point_data = data.GetPointData()
    for name in ("velocity", "pressure", "density", "kind", "id", "turbulent_viscosity",
                 "surface_viscosity", "kernel_sum"):
        array = point_data.GetArray(name)
        if array is None or array.GetNumberOfTuples() != particles:
            sys.exit(f"{d.get('file')}: array '{name}' missing or of the wrong length")
    if point_data.GetArray("velocity").GetNumberOfComponents() != 3:
        sys.exit("velocity is not a 3-vector")
    density = point_data.GetArray("density").GetRange()
    if not (900.0 < density[0] <= density[1] < 1100.0):
        sys.exit(f"density range {density} is not water's")
print(f"vtk_e2e_check: {len(datasets)} files, {particles} particles, t = {times[0]} … {times[-1]} s")

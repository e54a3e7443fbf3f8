"""Reads a run's contacts/ folder back with VTK's own reader (Debian python3-vtk9); the .pvd
index is plain XML (ParaView's format), parsed as such.

Usage: vtk_readback.py RUN_DIR. Exit 0 when the .pvd lists readable .vtp frames, LZMA-compressed
(vtkLZMADataCompressor), with the documented array types (Float32 points and fields, Int32
connectivity, offsets and region ids, UInt8 jaw), whose pieces carry the documented point data
with sensible values and whose field data hold the frame's time (the .pvd's timestep) and the region names (summary.json
model.labels); prints one line per failure otherwise.
"""
import json
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import vtk
from vtk.util.numpy_support import vtk_to_numpy

# The type of each array in the frames' XML (docs/outputs.md, "contacts/").
TYPES = {"TimeValue": "Float64", "pressure_MPa": "Float32", "own_pressure_MPa": "Float32",
         "force_N": "Float32", "region_id": "Int32", "jaw": "UInt8", "Points": "Float32",
         "connectivity": "Int32", "offsets": "Int32"}


def main(run_dir: Path) -> int:
    failures = []
    pvd = run_dir / "contacts" / "contacts.pvd"
    datasets = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
    if len(datasets) < 2:
        failures.append(f"{pvd}: {len(datasets)} frames listed, expected several")
    labels = json.loads((run_dir / "summary.json").read_text())["model"]["labels"]
    total_force_frames = 0
    for ds in datasets:
        vtp = pvd.parent / ds.get("file")
        with open(vtp, "rb") as f:
            raw = f.read()
        head = raw[:raw.find(b"<AppendedData")].decode("latin-1")
        root = re.search(r"<VTKFile\b[^>]*>", head)
        if root is None or 'compressor="vtkLZMADataCompressor"' not in root.group(0):
            failures.append(f"{vtp}: not LZMA-compressed")
        for tag in re.findall(r"<DataArray\b[^>]*>", head):
            name = re.search(r'Name="(\w+)"', tag).group(1)
            kind = re.search(r'type="(\w+)"', tag).group(1)
            if name in TYPES and kind != TYPES[name]:
                failures.append(f"{vtp}: {name} is {kind}, expected {TYPES[name]}")
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(str(vtp))
        r.Update()
        if r.GetErrorCode() != 0:
            failures.append(f"{vtp}: VTK cannot read it")
            continue
        pieces = r.GetNumberOfPieces()
        if pieces != 8:
            failures.append(f"{vtp}: {pieces} pieces, expected 8 (4 regions x 2 jaws)")
        poly = r.GetOutput()
        fd = poly.GetFieldData()
        t = fd.GetArray("TimeValue")
        # The .pvd's timestep has 10 significant digits; TimeValue is the Float64 itself.
        if t is None or t.GetNumberOfTuples() != 1 or \
                abs(t.GetValue(0) - float(ds.get("timestep"))) > 1e-9 * max(1.0, abs(t.GetValue(0))):
            failures.append(f"{vtp}: field data TimeValue missing or not the .pvd's time")
        names = fd.GetAbstractArray("region_names")
        if names is None or [names.GetValue(k) for k in range(names.GetNumberOfValues())] != labels:
            failures.append(f"{vtp}: field data region_names missing or not summary.json's labels")
        if poly.GetNumberOfPoints() == 0 or poly.GetNumberOfPolys() == 0:
            failures.append(f"{vtp}: no points or triangles")
        pd = poly.GetPointData()
        for name, comps in (("pressure_MPa", 1), ("own_pressure_MPa", 1), ("force_N", 3),
                            ("region_id", 1), ("jaw", 1)):
            a = pd.GetArray(name)
            if a is None or a.GetNumberOfComponents() != comps:
                failures.append(f"{vtp}: point array {name} missing or not {comps} components")
        if poly.GetCellData().GetArray("region_id") is None:
            failures.append(f"{vtp}: cell array region_id missing")
        if pd.GetArray("pressure_MPa") is not None:
            p = vtk_to_numpy(pd.GetArray("pressure_MPa"))
            if (p < 0).any():
                failures.append(f"{vtp}: negative contact pressure")
            own = pd.GetArray("own_pressure_MPa")
            # Combined = own + what the other side presses on: never below the own pressure.
            if own is not None and (vtk_to_numpy(own) > p * (1 + 1e-6) + 1e-12).any():
                failures.append(f"{vtp}: pressure_MPa below own_pressure_MPa")
            if p.max() > 0:
                total_force_frames += 1
        if pd.GetArray("region_id") is not None:
            ids = set(vtk_to_numpy(pd.GetArray("region_id")).tolist())
            if not ids <= {0, 1, 2, 3}:
                failures.append(f"{vtp}: region ids {sorted(ids)}")
    if total_force_frames == 0:
        failures.append(f"{pvd}: no frame shows any contact pressure")
    for f in failures:
        print(f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1])))

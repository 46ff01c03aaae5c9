"""Reads the field VTUs the CLI writes with VTK's own XML reader (what ParaView uses) and checks
the cell count, the cell types and the cell data against the leaves CSV of the same run.
Usage: vtu_check.py PATH/TO/cdfmesh"""
import csv
import subprocess
import sys
import tempfile
from pathlib import Path

import vtk


def check(cdfmesh, work, dim, points, extra):
    leaves, vtu = work / f"leaves{dim}.csv", work / f"field{dim}.vtu"
    subprocess.run([cdfmesh, "field", "--dim", str(dim), "--points", str(points), *extra,
                    "--out-leaves", str(leaves), "--out-vtu", str(vtu)], check=True)
    rows = list(csv.DictReader(leaves.open()))
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(vtu))
    reader.Update()
    grid = reader.GetOutput()
    assert grid.GetNumberOfCells() == len(rows), (grid.GetNumberOfCells(), len(rows))
    want_type = vtk.VTK_PIXEL if dim == 2 else vtk.VTK_VOXEL
    data = grid.GetCellData()
    for name in ("dmin2", "dmax2", "ncand", "level"):
        assert data.GetArray(name) is not None, name
    for k, row in enumerate(rows):
        assert grid.GetCellType(k) == want_type
        assert data.GetArray("dmin2").GetValue(k) == float(row["dmin2"])
        assert data.GetArray("ncand").GetValue(k) == int(row["ncand"])
        bounds = grid.GetCell(k).GetBounds()
        assert bounds[0] == float(row["x0"]) and bounds[2] == float(row["y0"])


def main():
    cdfmesh = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        p2, p3 = work / "p2.txt", work / "p3.txt"
        p2.write_text("".join(f"{0.1 * k} {0.07 * k * k % 1}\n" for k in range(20)))
        p3.write_text("".join(f"{0.1 * k} {0.07 * k * k % 1} {0.13 * k % 1}\n" for k in range(20)))
        check(cdfmesh, work, 2, p2, ["--min-leaf", "0.02"])
        check(cdfmesh, work, 3, p3, ["--min-leaf", "0.1", "--levels", "0.2"])
    print("2 passed, 0 failed")


main()

"""Reads the field and mesh VTUs the CLI writes with VTK's own XML reader (what ParaView uses)
and checks cells, types and data against the CSV files of the same run.
Usage: vtu_check.py PATH/TO/cdfmesh"""
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import vtk


def read_vtu(path):
    """The grid VTK's own XML reader (what ParaView uses) makes of a file."""
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def check(cdfmesh, work, dim, points, extra):
    leaves, vtu = work / f"leaves{dim}.csv", work / f"field{dim}.vtu"
    subprocess.run([cdfmesh, "field", "--dim", str(dim), "--points", str(points), *extra,
                    "--out-leaves", str(leaves), "--out-vtu", str(vtu)], check=True)
    rows = list(csv.DictReader(leaves.open()))
    grid = read_vtu(vtu)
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


def check_mesh(cdfmesh, work):
    out = work / "mesh"
    subprocess.run([cdfmesh, "case", "sine", "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    nodes = list(csv.DictReader((out / "nodes.csv").open()))
    polygons = list(csv.DictReader((out / "polygons.csv").open()))
    grid = read_vtu(out / "mesh.vtu")
    assert grid.GetNumberOfPoints() == len(nodes), (grid.GetNumberOfPoints(), len(nodes))
    assert grid.GetNumberOfCells() == len(polygons), (grid.GetNumberOfCells(), len(polygons))
    level, wall = grid.GetPointData().GetArray("level"), grid.GetPointData().GetArray("wall_distance")
    assert level is not None and wall is not None
    for k, row in enumerate(nodes):
        assert level.GetValue(k) == int(row["level"])
        assert grid.GetPoint(k)[0] == float(row["x"])
    for k, row in enumerate(polygons):
        cell = grid.GetCell(k)
        assert grid.GetCellType(k) == vtk.VTK_POLYGON
        ids = [cell.GetPointId(i) for i in range(cell.GetNumberOfPoints())]
        assert ids == [int(v) for v in row["nodes"].split()], k


def check_offsets(cdfmesh, work):
    """The 3D offset surfaces of an OBJ box: a vertex cell per node, a line cell per edge."""
    obj, out = work / "box.obj", work / "offsets"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                   "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n")
    subprocess.run([cdfmesh, "surface", "--dim", "3", "--mesh", str(obj), "--spacing", "0.1",
                    "--levels", "0.1,0.3", "--min-leaf", "0.1", "--subsamples", "3",
                    "--out", str(out)], check=True, stdout=subprocess.DEVNULL)
    nodes = list(csv.DictReader((out / "nodes.csv").open()))
    edges = list(csv.DictReader((out / "edges.csv").open()))
    grid = read_vtu(out / "surface.vtu")
    assert grid.GetNumberOfPoints() == len(nodes), (grid.GetNumberOfPoints(), len(nodes))
    assert grid.GetNumberOfCells() == len(nodes) + len(edges)
    level, wall = grid.GetPointData().GetArray("level"), grid.GetPointData().GetArray("wall_distance")
    assert level is not None and wall is not None
    for k, row in enumerate(nodes):
        assert level.GetValue(k) == int(row["level"])
        assert grid.GetPoint(k) == (float(row["x"]), float(row["y"]), float(row["z"]))
    for k, row in enumerate(edges):
        cell = len(nodes) + k
        assert grid.GetCellType(cell) == vtk.VTK_LINE
        line = grid.GetCell(cell)
        assert [line.GetPointId(0), line.GetPointId(1)] == [int(row["i"]), int(row["j"])]
    assert {int(r["level"]) for r in nodes} == {0, 1, 2}


def check_tetrahedra(cdfmesh, work, p3):
    """The 3D Delaunay tetrahedra: VTK_TETRA cells over every site, as many as stats.json says."""
    vtu, stats = work / "tets.vtu", work / "tets.json"
    subprocess.run([cdfmesh, "voronoi", "--dim", "3", "--points", str(p3), "--out-edges",
                    str(work / "tets.csv"), "--out-vtu", str(vtu), "--out-stats", str(stats)],
                   check=True, stdout=subprocess.DEVNULL)
    grid = read_vtu(vtu)
    tetrahedra = json.loads(stats.read_text())["tetrahedra"]
    assert grid.GetNumberOfCells() == tetrahedra > 0, (grid.GetNumberOfCells(), tetrahedra)
    assert grid.GetNumberOfPoints() == len(p3.read_text().splitlines())
    volume = 0.0
    for k in range(tetrahedra):
        assert grid.GetCellType(k) == vtk.VTK_TETRA
        ids = grid.GetCell(k).GetPointIds()
        a, b, c, d = (grid.GetPoint(ids.GetId(i)) for i in range(4))
        volume += vtk.vtkTetra.ComputeVolume(a, b, c, d)
    assert volume > 0, volume


def main():
    cdfmesh = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        p2, p3 = work / "p2.txt", work / "p3.txt"
        p2.write_text("".join(f"{0.1 * k} {0.07 * k * k % 1}\n" for k in range(20)))
        p3.write_text("".join(f"{0.1 * k} {0.07 * k * k % 1} {0.13 * k % 1}\n" for k in range(20)))
        check(cdfmesh, work, 2, p2, ["--min-leaf", "0.02"])
        check(cdfmesh, work, 3, p3, ["--min-leaf", "0.1", "--levels", "0.2"])
        check_mesh(cdfmesh, work)
        check_offsets(cdfmesh, work)
        check_tetrahedra(cdfmesh, work, p3)
    print("5 passed, 0 failed")


main()

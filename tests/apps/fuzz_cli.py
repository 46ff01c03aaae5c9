#!/usr/bin/env python3
"""Random command lines for cdfmesh, checked against the bad-input contract.

Every run must exit with status 0 or 2. Status 2 must come with exactly one line on stderr
(progress lines aside). Status 0 must print nothing on stderr but progress and warnings. A run
must also finish within the time limit. The inputs mix degenerate geometry (lattices,
collinear, coincident, 1e-13 spreads, 1e150 magnitudes, mixed scales) with malformed files
(truncated PNG and STL, bad OBJ indices, NaN, inf, wrong columns). Jobs are kept moderate
(leaf sizes relative to the data), so a time-out points at a slow path, not a large job. The
inputs of every failure are kept in --keep/RUN.

usage: fuzz_cli.py CDFMESH [--seed S] [--runs N] [--timeout SECONDS] [--keep DIR]
Exit status 1 if any run broke the contract or timed out.
"""
import argparse
import math
import os
import random
import re
import shutil
import struct
import subprocess
import tempfile
import zlib

PROGRESS = re.compile(r"^cdfmesh: .*, [0-9.]+ s(, done)?$")
WARNING = re.compile(r"^cdfmesh \w+: warning: ")
MODES = ["uniform", "lattice", "collinear", "duplicates", "tiny", "huge", "mixed", "circle",
         "cluster", "negative", "integer"]


class Inputs:
    """Writes random inputs into a work directory."""

    def __init__(self, rng, work):
        self.rng, self.work = rng, work

    def number(self, x):
        return self.rng.choice([repr(x), "%.17g" % x, "%.3f" % x, "%g" % x])

    def coords(self, n, dim):
        r = self.rng
        mode = r.choice(MODES)
        scale = r.choice([1, 1, 1, 1e-6, 1e6, 1e-12, 1e12])
        offset = r.choice([0, 0, 1, -1e3, 1e8])
        points = []
        for i in range(n):
            if mode == "uniform":
                p = [r.random() for _ in range(dim)]
            elif mode == "lattice":
                p = [r.randint(0, 4) * 0.25 for _ in range(dim)]
            elif mode == "collinear":
                p = [r.random()] * dim
            elif mode == "duplicates" and points and r.random() < 0.7:
                p = list(r.choice(points))
            elif mode == "tiny":
                p = [0.5 + r.random() * 1e-13 for _ in range(dim)]
            elif mode == "huge":
                p = [r.uniform(-1e150, 1e150) for _ in range(dim)]
            elif mode == "mixed":
                p = [r.random() * 10 ** r.randint(-8, 8) for _ in range(dim)]
            elif mode == "circle":
                a = 2 * math.pi * i / n
                p = [math.cos(a), math.sin(a)] + [0.0] * (dim - 2)
            elif mode == "cluster":
                p = [r.gauss(0, 1e-3) for _ in range(dim)]
            elif mode == "negative":
                p = [-r.random() for _ in range(dim)]
            elif mode == "integer":
                p = [float(r.randint(-3, 3)) for _ in range(dim)]
            else:
                p = [r.random() for _ in range(dim)]
            points.append(p)
        return [[x * scale + offset for x in p] for p in points]

    def points_file(self, points, objects=None):
        r = self.rng
        path = os.path.join(self.work, "points.txt")
        sep = r.choice([",", " ", "\t", ", "])
        with open(path, "w") as f:
            if r.random() < 0.3:
                f.write(sep.join("xyz"[:len(points[0])]) + "\n")
            for i, p in enumerate(points):
                row = [self.number(x) for x in p]
                if objects is not None:
                    row.append(str(objects[i]))
                f.write(sep.join(row) + "\n")
            if r.random() < 0.05:
                f.write(r.choice(["nan,1\n", "1,inf\n", "1\n", "a,b\n", "1,2,3,4,5\n", "1e999,0\n"]))
        return path

    def levels(self):
        r = self.rng
        if r.random() < 0.15:
            return "geom:%g,%g,%d" % (r.choice([0.01, 0.05, 0.1, 1e-5]),
                                      r.choice([1.05, 1.2, 2, 1, 0.9]), r.randint(0, 40))
        values = sorted(r.choice([0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 3, 1e-6, 100]) * r.random()
                        for _ in range(r.randint(1, 6)))
        if r.random() < 0.05:
            values.reverse()
        if r.random() < 0.05:
            values[0] = -values[0]
        return ",".join("%g" % v for v in values)

    def png(self):
        r = self.rng
        w, h = r.randint(1, 40), r.randint(1, 40)
        kind = r.choice(["noise", "disc", "constant", "checker"])
        pixels = []
        for y in range(h):
            for x in range(w):
                if kind == "noise":
                    pixels.append(r.randint(0, 255))
                elif kind == "disc":
                    inside = (x - w / 2) ** 2 + (y - h / 2) ** 2 < (min(w, h) / 3) ** 2
                    pixels.append(0 if inside else 255)
                elif kind == "constant":
                    pixels.append(128)
                else:
                    pixels.append(255 * ((x + y) % 2))
        raw = b"".join(b"\0" + bytes(pixels[y * w:(y + 1) * w]) for y in range(h))
        chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
        data = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
        if r.random() < 0.05:
            data = data[:r.randint(0, len(data))]
        path = os.path.join(self.work, "image.png")
        open(path, "wb").write(data)
        return path, 40.0

    def poly(self, points, name):
        r = self.rng
        n = len(points)
        path = os.path.join(self.work, name)
        with open(path, "w") as f:
            f.write(f"{n} 2 0 0\n")
            for i, p in enumerate(points):
                f.write(f"{i + 1} {self.number(p[0])} {self.number(p[1])}\n")
            m = n if r.random() < 0.8 else n - 1
            if r.random() < 0.1:
                m = r.randint(0, n + 2)
            f.write(f"{m} 0\n")
            for i in range(m):
                f.write(f"{i + 1} {i % n + 1} {(i + 1) % n + 1}\n")
            f.write("0\n")
        return path

    def mesh(self, points):
        r = self.rng
        n = len(points)
        triangles = [[r.randrange(n) for _ in range(3)] for _ in range(r.randint(0, 30))]
        kind = r.choice(["obj", "stl", "binary stl"])
        if kind == "obj":
            path = os.path.join(self.work, "mesh.obj")
            with open(path, "w") as f:
                for p in points:
                    f.write("v " + " ".join(self.number(x) for x in p) + "\n")
                for t in triangles:
                    ids = [str(i + 1) for i in t]
                    if r.random() < 0.05:
                        ids[0] = str(r.choice([0, -1, n + 5, -n - 3]))
                    if r.random() < 0.1:
                        ids = [i + "/1/1" for i in ids]
                    f.write("f " + " ".join(ids) + ("\n" if r.random() < 0.97 else " x\n"))
        elif kind == "stl":
            path = os.path.join(self.work, "mesh.stl")
            with open(path, "w") as f:
                f.write("solid s\n")
                for t in triangles:
                    f.write(" facet normal 0 0 0\n  outer loop\n")
                    for i in t:
                        f.write("   vertex " + " ".join(self.number(x) for x in points[i]) + "\n")
                    f.write("  endloop\n endfacet\n")
                if r.random() < 0.9:
                    f.write("endsolid s\n")
        else:
            path = os.path.join(self.work, "mesh.stl")
            count = len(triangles) + (r.choice([0, 0, 0, 1, -1]) if triangles else 0)
            data = b"\0" * 80 + struct.pack("<I", count & 0xFFFFFFFF)
            for t in triangles:
                data += struct.pack("<3f", 0, 0, 0)
                for i in t:
                    data += struct.pack("<3f", *[max(-3e38, min(3e38, x)) for x in points[i]])
                data += b"\0\0"
            if r.random() < 0.1:
                data = data[:r.randint(0, len(data))]
            open(path, "wb").write(data)
        return path


def extent(points):
    if not points:
        return 1.0
    return max(max(p[k] for p in points) - min(p[k] for p in points) for k in range(len(points[0])))


def largest_level(spec):
    try:
        if spec.startswith("geom:"):
            # Offsets FIRST * GROWTH^k apart (core/levels.h): the last level is their sum.
            first, growth, count = (abs(float(v)) for v in spec[5:].split(","))
            return first * (count if growth == 1 else (growth ** count - 1) / (growth - 1))
        return max(abs(float(v)) for v in spec.split(","))
    except ValueError:
        return 0.0


def command(rng, inputs, cdfmesh, out):
    """A random command line; the minimum leaf scaled so that the job stays moderate."""
    kind = rng.choice(["field 2D", "field 3D", "query", "surface points", "surface poly",
                       "surface image", "surface 3D", "voronoi 2D", "voronoi hole", "voronoi 3D"])
    dim = 3 if "3D" in kind else rng.choice([2, 3]) if kind == "query" else 2
    points = inputs.coords(rng.choice([1, 2, 3, 4, 5, 10, 30, 100, 300]), dim)
    objects = [rng.randint(0, 3) for _ in points] if rng.random() < 0.3 else None
    scale, levels = extent(points), None
    args = [cdfmesh]
    if kind.startswith("field"):
        source = ["--points", inputs.points_file(points, objects if dim == 2 else None)]
        if dim == 3 and rng.random() < 0.4:
            source = ["--mesh", inputs.mesh(points)]
            if rng.random() < 0.5:
                source += ["--spacing", "%g" % rng.choice([0.01, 0.1, 0.5, 0, 1e-9])]
        args += ["field"] + source + ["--dim", str(dim), "--out-leaves", out + ".csv"]
        args += ["--min-leaf", "%g" % rng.choice([1e-3, 1e-2, 0.05, 0.1, 1e-6, 1e-9, 1, 0, -1])]
        for p, option, values in [(0.5, "--refine", ["levels", "voronoi", "objects", "short"]),
                                  (0.4, "--subsamples", ["1", "2", "3", "5", "7", "0"]),
                                  (0.3, "--method", ["surface-out"]),
                                  (0.2, "--max-leaves", ["1", "10", "1000", "100000"]),
                                  (0.1, "--max-depth", ["0", "1", "5", "40"])]:
            if rng.random() < p:
                args += [option, rng.choice(values)]
        if rng.random() < 0.5:
            levels = inputs.levels()
            args += ["--levels", levels]
        if rng.random() < 0.3:
            args += ["--narrow"]
        if rng.random() < 0.3:
            args += ["--out-vtu", out + ".vtu"]
        if dim == 2 and rng.random() < 0.3:
            args += ["--out-svg", out + ".svg"]
        if dim == 3 and rng.random() < 0.1:
            args += ["--out-vdb", out + ".vdb"]
        if rng.random() < 0.2:
            corner = ",".join(inputs.number(rng.uniform(-1, 0.5)) for _ in range(dim))
            args += ["--root", corner + "," + inputs.number(rng.choice([2, 0.1, 0, 1e-300, 1e300]))]
    elif kind == "query":
        at = [inputs.number(rng.choice([rng.random(), points[0][i], 1e300])) for i in range(dim)]
        args += ["query", "--points", inputs.points_file(points), "--dim", str(dim),
                 "--at", ",".join(at)]
    elif kind.startswith("surface"):
        levels = inputs.levels()
        args += ["surface", "--out", out, "--levels", levels, "--min-leaf",
                 "%g" % rng.choice([1e-3, 5e-3, 0.01, 0.02, 0.05, 0.1, 1e-7])]
        if kind == "surface points":
            args += ["--points", inputs.points_file(points, objects)]
        elif kind == "surface 3D" and rng.random() < 0.5:
            args += ["--dim", "3", "--points", inputs.points_file(points)]
        elif kind == "surface 3D":
            args += ["--dim", "3", "--mesh", inputs.mesh(points)]
            if rng.random() < 0.5:
                args += ["--spacing", "%g" % rng.choice([0.01, 0.1, 0.5, 0, 1e-9])]
        elif kind == "surface poly":
            args += ["--poly", inputs.poly(points, "surface.poly")]
            if rng.random() < 0.4:
                args += ["--per-segment", rng.choice(["1", "2", "5", "0"])]
        else:
            image, scale = inputs.png()
            args += ["--image", image]
            if rng.random() < 0.3:
                args += ["--threshold", rng.choice(["0", "1", "128", "255", "300"])]
            if rng.random() < 0.3:
                args += ["--thick"]
        if dim == 2 and rng.random() < 0.4:
            args += ["--merge", rng.choice(["interior", "between", "interior,between"])]
        if rng.random() < 0.3:
            args += ["--subsamples", rng.choice(["1", "2", "3", "5"])]
        if dim == 2 and rng.random() < 0.2:
            args += ["--collapse", "%g" % rng.choice([0, 1e-3, 0.01, 0.1])]
    else:
        args += ["voronoi", "--points", inputs.points_file(points), "--dim", str(dim),
                 "--out-edges", out + ".csv"]
        if kind == "voronoi hole":
            args += ["--poly", inputs.poly(inputs.coords(rng.choice([3, 4, 6]), 2), "hole.poly")]
        if rng.random() < 0.3:
            args += ["--out-vtu", out + ".vtu"]
        if dim == 2 and rng.random() < 0.3:
            args += ["--out-svg", out + ".svg"]
        if dim == 3 and rng.random() < 0.3:
            args += ["--method", "incremental"]
        if rng.random() < 0.2:
            args += ["--max-leaves", rng.choice(["1", "10", "1000"])]
    if "--spacing" in args:
        # A spacing far below the mesh's size asks for up to 2^27 points (a triangle takes
        # the square of size / spacing), which cdfmesh samples and refines for minutes before
        # its limits refuse; far enough below, the sampling limit refuses it at once, which
        # stays a test.
        i = args.index("--spacing") + 1
        spacing = float(args[i])
        if 0 < spacing and scale / spacing < 1e9:
            args[i] = "%g" % max(spacing, scale / 100)
    if "--min-leaf" in args:
        i = args.index("--min-leaf") + 1
        leaf = float(args[i])
        top = max(scale, largest_level(levels) if levels else 0.0)
        if leaf > 0:
            args[i] = "%g" % max(leaf, top / (60 if dim == 3 else 400))
    return args


def verdict(status, stderr):
    """What is wrong with a finished run, or None."""
    lines = [l for l in stderr.strip().splitlines() if l.strip() and not PROGRESS.match(l)]
    if status not in (0, 2):
        return f"exit status {status}"
    if status == 2 and len(lines) != 1:
        return f"{len(lines)} lines on stderr for status 2"
    if status == 0 and any(not WARNING.match(l) for l in lines):
        return "stderr on success"
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cdfmesh")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--timeout", type=float, default=30)
    parser.add_argument("--keep", default="fuzz-failures")
    args = parser.parse_args()
    rng = random.Random(args.seed)
    work = tempfile.mkdtemp(prefix="cdfmesh-fuzz-")
    inputs = Inputs(rng, work)
    counts, failures = {}, 0
    for run in range(args.runs):
        out = os.path.join(work, "out")
        shutil.rmtree(out, ignore_errors=True)
        line = command(rng, inputs, args.cdfmesh, out)
        try:
            done = subprocess.run(line, capture_output=True, text=True, errors="replace",
                                  timeout=args.timeout)
            problem = verdict(done.returncode, done.stderr)
            counts[done.returncode] = counts.get(done.returncode, 0) + 1
            stderr = done.stderr
        except subprocess.TimeoutExpired:
            problem, stderr = f"no end within {args.timeout:g} s", ""
            counts["time-out"] = counts.get("time-out", 0) + 1
        if problem:
            failures += 1
            kept = os.path.join(args.keep, f"{args.seed}-{run}")
            os.makedirs(kept, exist_ok=True)
            for name in os.listdir(work):
                if os.path.isfile(os.path.join(work, name)):
                    shutil.copy(os.path.join(work, name), kept)
            print(f"run {run}: {problem}: {' '.join(line[1:])}")
            if stderr.strip():
                print("  " + stderr.strip().splitlines()[-1])
    shutil.rmtree(work, ignore_errors=True)
    print(f"seed {args.seed}: {args.runs} runs, exit statuses {counts}, {failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    raise SystemExit(main())

#!/usr/bin/env bash
# The command line's contract: outputs on success, and for bad input one line on stderr, exit
# status 2 and no output file. Usage: cli_test.sh PATH/TO/cdfmesh
set -u
cdfmesh=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
pass() { passed=$((passed + 1)); }
fail() { echo "FAIL: $1"; failed=$((failed + 1)); }

printf 'x,y\n0,0\n1,0\n0,1\n1,1\n0.3,0.6\n' > "$work/p2.txt"
printf '0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.3 0.3 0.3\n' > "$work/p3.txt"
printf '0 0 0 0\n1 0 0 0\n0 1 1 1\n1 1 1 1\n' > "$work/objects.txt"

# Expect exit 2, exactly one line on stderr matching a pattern, and no output written.
bad() {
  local name=$1 pattern=$2; shift 2
  rm -f "$work/out.csv"
  "$cdfmesh" "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  if [ $rc -ne 2 ]; then fail "$name: exit $rc, expected 2"; return; fi
  if [ "$(wc -l < "$work/stderr")" -ne 1 ]; then fail "$name: stderr is not one line: $(cat "$work/stderr")"; return; fi
  if ! grep -q -- "$pattern" "$work/stderr"; then fail "$name: '$(cat "$work/stderr")' lacks '$pattern'"; return; fi
  if [ -e "$work/out.csv" ] || ls "$work" | grep -q 'tmp~'; then fail "$name: partial output left"; return; fi
  if [ -d "$work/sdir" ] && [ -n "$(ls -A "$work/sdir")" ]; then fail "$name: partial mesh left"; return; fi
  pass
}

# A grey PNG from rows of 0..255 values, written with the standard library only.
png() {
  /usr/bin/python3 - "$@" <<'PY'
import struct, sys, zlib
path, w, h, rows = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
pixels = [int(v) for v in rows.split(",")]
raw = b"".join(b"\0" + bytes(pixels[r * w:(r + 1) * w]) for r in range(h))
chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
                       + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
PY
}

field() { echo field --out-leaves "$work/out.csv" "$@"; }
surface() { echo surface --out "$work/sdir" "$@"; }

# Success paths.
if "$cdfmesh" field --points "$work/p2.txt" --min-leaf 0.05 --out-leaves "$work/a.csv" \
     --out-vtu "$work/a.vtu" --out-svg "$work/a.svg" &&
   "$cdfmesh" field --points "$work/p2.txt" --min-leaf 0.05 --method surface-out \
     --out-leaves "$work/b.csv"; then
  head -1 "$work/a.csv" | grep -qx 'level,x0,y0,side,dmin2,dmax2,ncand,candidates' && pass || fail "2D leaves header"
  cmp -s "$work/a.csv" "$work/b.csv" && pass || fail "root-down and surface-out leaves differ"
  grep -q '<svg' "$work/a.svg" && pass || fail "svg written"
  grep -q 'NumberOfCells' "$work/a.vtu" && pass || fail "vtu written"
else
  fail "2D field run"
fi
if "$cdfmesh" field --dim 3 --points "$work/p3.txt" --min-leaf 0.2 --levels 0.3 --subsamples 3 \
     --out-leaves "$work/c.csv" --out-vtu "$work/c.vtu"; then
  head -1 "$work/c.csv" | grep -qx 'level,x0,y0,z0,side,dmin2,dmax2,ncand,candidates' && pass || fail "3D leaves header"
else
  fail "3D field run"
fi
# Narrowed lists: the same kind of file, fewer candidates about a dense circle, none empty.
awk 'BEGIN { for (k = 0; k < 200; ++k) print cos(k * 0.0314159), sin(k * 0.0314159) }' > "$work/ring.txt"
if "$cdfmesh" field --points "$work/ring.txt" --levels 0.5,1 --min-leaf 0.05 --out-leaves "$work/full.csv" &&
   "$cdfmesh" field --points "$work/ring.txt" --levels 0.5,1 --min-leaf 0.05 --narrow --out-leaves "$work/narrow.csv"; then
  full=$(tail -n +2 "$work/full.csv" | awk -F, '{ s += $7 } END { print s }')
  narrow=$(tail -n +2 "$work/narrow.csv" | awk -F, '{ s += $7; if ($7 < 1) empty = 1 } END { print (empty ? -1 : s) }')
  [ "$narrow" -gt 0 ] && [ $((2 * narrow)) -lt "$full" ] && pass || fail "--narrow: $narrow candidates against $full"
else
  fail "--narrow run"
fi
"$cdfmesh" field --dim 3 --points "$work/objects.txt" --refine objects --min-leaf 0.2 \
  --out-leaves "$work/d.csv" && pass || fail "objects refinement"
[ "$("$cdfmesh" query --points "$work/p2.txt" --at 0.5,0 | tail -1)" = "0.25,0 1" ] && pass || fail "query ties"
"$cdfmesh" field --points "$work/p2.txt" --min-leaf 1e-6 --max-depth 3 --out-leaves "$work/e.csv" &&
  [ "$(tail -n +2 "$work/e.csv" | cut -d, -f1 | sort -n | tail -1)" = 3 ] && pass || fail "--max-depth"
[ "$("$cdfmesh" query --dim 3 --points "$work/p3.txt" --at 0,0,0.1 | tail -1)" = "0.010000000000000002,0" ] && pass || fail "query 3D"
"$cdfmesh" --version | grep -q '^cdfmesh [0-9]' && pass || fail "--version"
"$cdfmesh" --help > /dev/null && "$cdfmesh" field --help > /dev/null && pass || fail "--help"
"$cdfmesh" case --list | grep -q '^field-circle' && pass || fail "case --list"
"$cdfmesh" case field-circle --out "$work/case" > /dev/null && [ -s "$work/case/leaves.csv" ] &&
  [ -s "$work/case/field.vtu" ] && [ -s "$work/case/field.svg" ] && pass || fail "case field-circle"

# Bad input.
printf '0 0\n1 x\n' > "$work/unparsable.txt"
printf '0 0\nnan 1\n' > "$work/nan.txt"
printf '0 0\n1 inf\n' > "$work/inf.txt"
printf '0 0\n1\v5 1\n' > "$work/control.txt"
printf '0 0\n1 1 1 1\n' > "$work/columns.txt"
printf '# nothing\n\n' > "$work/empty.txt"
bad "missing file" "cannot open" $(field --points "$work/none.txt" --min-leaf 0.1)
bad "unparsable number" "unparsable.txt:2: 'x' is not a number" $(field --points "$work/unparsable.txt" --min-leaf 0.1)
bad "nan" "nan.txt:2: 'nan' is not a finite number" $(field --points "$work/nan.txt" --min-leaf 0.1)
bad "inf" "inf.txt:2: 'inf' is not a finite number" $(field --points "$work/inf.txt" --min-leaf 0.1)
bad "control character" "control.txt:2: '1\\\\x0b5' is not a number" $(field --points "$work/control.txt" --min-leaf 0.1)
bad "column count" "columns.txt:2: 4 fields" $(field --points "$work/columns.txt" --min-leaf 0.1)
bad "empty point set" "empty.txt: no points" $(field --points "$work/empty.txt" --min-leaf 0.1)
printf -- '-1e308 0\n1e308 0\n0 1\n' > "$work/huge.txt"
bad "points beyond any finite root" "span more than a finite root" $(field --points "$work/huge.txt" --min-leaf 1e300)
bad "voronoi beyond any finite root" "span more than a finite root" "voronoi" --points "$work/huge.txt" --out-edges "$work/out.csv"
bad "degenerate root" "side must be positive" $(field --points "$work/p2.txt" --min-leaf 0.1 --root 0,0,0)
bad "non-finite root" "--root: 'inf' is not a finite number" $(field --points "$work/p2.txt" --min-leaf 0.1 --root 0,0,inf)
bad "root count" "--root: expected 3 numbers" $(field --points "$work/p2.txt" --min-leaf 0.1 --root 0,0)
bad "zero min-leaf" "--min-leaf: must be a positive" $(field --points "$work/p2.txt" --min-leaf 0)
bad "negative min-leaf" "--min-leaf: must be a positive" $(field --points "$work/p2.txt" --min-leaf -1)
bad "nan min-leaf" "--min-leaf: 'nan' is not a finite number" $(field --points "$work/p2.txt" --min-leaf nan)
bad "tiny min-leaf" "needs more than 31 levels" $(field --points "$work/p2.txt" --min-leaf 1e-300)
printf '1e200 0\n1e200 1\n1e200 2\n' > "$work/far.txt"
bad "min-leaf finer than doubles resolve" "finer than doubles resolve at coordinates near 1e+200" \
  $(field --points "$work/far.txt" --min-leaf 0.1)
bad "surface leaves finer than doubles resolve" "finer than doubles resolve" \
  surface --points "$work/far.txt" --levels 0,1 --min-leaf 0.1 --out "$work/sdir"
printf '1e160 0\n-1e160 0\n0 1e160\n' > "$work/vast.txt"
printf '1e-200 0\n-1e-200 0\n0 1e-200\n' > "$work/minute.txt"
printf '1e-200 0 0\n-1e-200 0 0\n0 1e-200 0\n0 0 1e-200\n' > "$work/minute3.txt"
bad "squares that overflow" "overflow doubles" $(field --points "$work/vast.txt" --min-leaf 1e158)
bad "squares that underflow" "underflow doubles" $(field --points "$work/minute.txt" --min-leaf 1e-205)
bad "voronoi squares that overflow" "overflow doubles" voronoi --points "$work/vast.txt" --out-edges "$work/out.csv"
bad "voronoi squares that underflow" "underflow doubles" voronoi --points "$work/minute.txt" --out-edges "$work/out.csv"
bad "3D voronoi squares that underflow" "underflow doubles" voronoi --dim 3 --points "$work/minute3.txt" --out-edges "$work/out.csv"
bad "query squares that overflow" "overflow doubles" query --points "$work/vast.txt" --at 0,0
bad "zero subsamples" "--subsamples: must be a whole number from 1 to 64" $(field --points "$work/p2.txt" --min-leaf 0.1 --subsamples 0)
bad "negative level" "--levels: -1 is negative" $(field --points "$work/p2.txt" --min-leaf 0.1 --levels -1,2)
bad "unsorted levels" "must be increasing, and 1 follows 2" $(field --points "$work/p2.txt" --min-leaf 0.1 --levels 2,1)
bad "leaf limit" "more than 10 leaves" $(field --points "$work/p2.txt" --min-leaf 0.001 --max-leaves 10)
bad "max depth out of range" "--max-depth: must be a whole number from -1 to 31" $(field --points "$work/p2.txt" --min-leaf 0.1 --max-depth 40)
bad "levels refinement without levels" "needs --levels" $(field --points "$work/p2.txt" --min-leaf 0.1 --refine levels)
bad "objects without ids" "needs an object id column" $(field --points "$work/p2.txt" --min-leaf 0.1 --refine objects)
bad "unknown refinement" "--refine: must be" $(field --points "$work/p2.txt" --min-leaf 0.1 --refine nope)
bad "narrow with surface-out" "--narrow: only with --method root-down" $(field --points "$work/p2.txt" --min-leaf 0.1 --narrow --method surface-out)
bad "unknown method" "--method: must be" $(field --points "$work/p2.txt" --min-leaf 0.1 --method sideways)
bad "bad dimension" "--dim: must be 2 or 3" $(field --points "$work/p2.txt" --min-leaf 0.1 --dim 4)
bad "3D svg" "pictures are drawn in 2D only" $(field --dim 3 --points "$work/p3.txt" --min-leaf 0.5 --out-svg "$work/x.svg")
bad "missing option" "min-leaf" $(field --points "$work/p2.txt")
bad "unknown option" "unrecognised\|unrecognized" $(field --points "$work/p2.txt" --min-leaf 0.1 --frobnicate 1)
bad "unwritable output" "cannot open for writing" field --points "$work/p2.txt" --min-leaf 0.1 --out-leaves /nonexistent/dir/out.csv
bad "query outside root" "outside --root" query --points "$work/p2.txt" --root 0,0,1 --at 5,5
bad "query coordinates" "--at: expected 2 coordinates" query --points "$work/p2.txt" --at 1,2,3
bad "unknown case" "no case named" case nosuch --out "$work/nosuch"
bad "unknown command" "unknown command" frobnicate
[ -e "$work/x.svg" ] && fail "3D svg left a file" || pass

# Surface-oriented meshing: every output file from points, segments and an image.
mesh_files="nodes.csv edges.csv polygons.csv mesh.vtu mesh.msh figure.svg stats.json"
check_mesh() {
  local name=$1 dir=$2
  for f in $mesh_files; do [ -s "$dir/$f" ] || { fail "$name: no $f"; return; }; done
  head -1 "$dir/nodes.csv" | grep -qx 'x,y,level' || { fail "$name: nodes header"; return; }
  head -1 "$dir/edges.csv" | grep -qx 'i,j' || { fail "$name: edges header"; return; }
  head -1 "$dir/polygons.csv" | grep -qx 'n,nodes' || { fail "$name: polygons header"; return; }
  head -2 "$dir/mesh.msh" | tail -1 | grep -qx '4.1 0 8' || { fail "$name: msh version"; return; }
  /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['polygons'] > 0" \
    "$dir/stats.json" || { fail "$name: stats.json"; return; }
  pass
}
/usr/bin/python3 -c "
import math
print('x,y')
for k in range(40): print(math.cos(k * math.pi / 20), math.sin(k * math.pi / 20))" > "$work/circle.txt"
"$cdfmesh" surface --points "$work/circle.txt" --levels 0.3,0.6,1 --min-leaf 0.1 \
  --merge interior --window -1,-1,1,1 --out "$work/m1" > /dev/null && check_mesh "surface from points" "$work/m1" || fail "surface from points"
printf '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n' > "$work/square.poly"
"$cdfmesh" surface --poly "$work/square.poly" --per-segment 20 --levels geom:0.05,1.2,5 \
  --min-leaf 0.05 --out "$work/m2" > /dev/null && check_mesh "surface from segments" "$work/m2" || fail "surface from segments"
png "$work/blob.png" 6 5 255,255,255,255,255,255,255,0,0,0,255,255,255,0,0,0,0,255,255,255,0,0,255,255,255,255,255,255,255,255
"$cdfmesh" surface --image "$work/blob.png" --levels 1,2,3 --min-leaf 1 --merge interior,between \
  --out "$work/m3" > /dev/null && check_mesh "surface from an image" "$work/m3" || fail "surface from an image"
"$cdfmesh" surface --image "$work/blob.png" --thick --threshold 100 --levels 1,2 --min-leaf 1 \
  --out "$work/m4" > /dev/null && check_mesh "surface from a thick image" "$work/m4" || fail "surface from a thick image"
/usr/bin/python3 -c "import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); assert b['surface_points'] == a['surface_points'] + 9" \
  "$work/m3/stats.json" "$work/m4/stats.json" && pass || fail "--thick adds a point per object pixel"
"$cdfmesh" case circle --out "$work/c1" > /dev/null && check_mesh "case circle" "$work/c1" || fail "case circle"
"$cdfmesh" case --list | grep -q '^rectangle-diamond' && pass || fail "case list has the image cases"
"$cdfmesh" case --list | grep -c -- "-offsets	3D" | grep -qx 3 && pass || fail "case list has the 3D offset cases"
"$cdfmesh" case naca0012 --out "$work/naca" > /dev/null &&
  "$cdfmesh" surface --poly "$work/naca/input.poly" --levels 0.01,0.02 --min-leaf 0.01 --out "$work/naca2" > /dev/null &&
  check_mesh "a case's input.poly meshes again" "$work/naca2" || fail "a case's input.poly meshes again"
"$cdfmesh" case donut --out "$work/donut" > /dev/null &&
  "$cdfmesh" surface --image "$work/donut/input.png" --levels 20,40 --min-leaf 10 --out "$work/donut2" > /dev/null &&
  check_mesh "a case's input.png meshes again" "$work/donut2" || fail "a case's input.png meshes again"
png "$work/white.png" 3 2 255,255,255,255,255,255
printf 'not a png' > "$work/text.png"
printf '2 2 0 0\n1 0 0\n2 1 0\n1 0\n1 1 3\n0\n' > "$work/missing.poly"
/usr/bin/python3 - "$work/huge.png" <<'PY'
import struct, sys, zlib
chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
open(sys.argv[1], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 70000, 70000, 8, 0, 0, 0, 0))
                              + chunk(b"IDAT", zlib.compress(b"\0")) + chunk(b"IEND", b""))
PY
bad "huge image" "more than the limit" $(surface --image "$work/huge.png" --levels 1 --min-leaf 1)
bad "white image" "no object pixels" $(surface --image "$work/white.png" --levels 1 --min-leaf 1)
bad "not a png" "not a PNG file" $(surface --image "$work/text.png" --levels 1 --min-leaf 1)
bad "missing png" "cannot open" $(surface --image "$work/none.png" --levels 1 --min-leaf 1)
bad "segment to a missing vertex" "missing.poly:5" $(surface --poly "$work/missing.poly" --levels 1 --min-leaf 0.1)
bad "surface unsorted levels" "must be increasing, and 0.5 follows 1" $(surface --points "$work/circle.txt" --levels 1,0.5 --min-leaf 0.1)
bad "surface negative level" "is negative" $(surface --points "$work/circle.txt" --levels -1 --min-leaf 0.1)
bad "surface two inputs" "exactly one of" $(surface --points "$work/circle.txt" --poly "$work/square.poly" --levels 1 --min-leaf 0.1)
bad "surface bad merge" "--merge: expected" $(surface --points "$work/circle.txt" --levels 1 --min-leaf 0.1 --merge sideways)
bad "surface bad window" "--window: needs" $(surface --points "$work/circle.txt" --levels 1 --min-leaf 0.1 --window 1,1,0,0)
bad "surface threshold range" "--threshold: must be a whole number" $(surface --image "$work/blob.png" --levels 1 --min-leaf 1 --threshold 300)
bad "surface leaf limit" "more than 100 leaves" $(surface --points "$work/circle.txt" --levels 1 --min-leaf 0.001 --max-leaves 100)
bad "surface nan point" "not a finite number" $(printf 'x,y\n0,nan\n' > "$work/nan.txt"; surface --points "$work/nan.txt" --levels 1 --min-leaf 0.1)
bad "surface points outside the root" "surface points lie outside the root" $(surface --points "$work/circle.txt" --levels 1 --min-leaf 0.1 --root 0,0,1)
bad "surface negative collapse" "--collapse: must not be negative" $(surface --points "$work/circle.txt" --levels 1 --min-leaf 0.1 --collapse -1)

# The octree as an OpenVDB grid: the file's magic number, and no file where 2D asks for one.
"$cdfmesh" field --dim 3 --points "$work/p3.txt" --min-leaf 0.1 --levels 0.2 \
  --out-leaves "$work/vdb.csv" --out-vdb "$work/f.vdb" > /dev/null &&
  [ "$(head -c 4 "$work/f.vdb" | od -An -tx1 | tr -d ' ')" = "20424456" ] && pass || fail "field --out-vdb"
rm -f "$work/out.vdb"
bad "vdb in 2D" "--out-vdb: OpenVDB grids are 3D" $(field --points "$work/p2.txt" --min-leaf 0.1 --out-vdb "$work/out.vdb")
[ ! -e "$work/out.vdb" ] && pass || fail "vdb in 2D leaves no file"
bad "vdb half-width" "--vdb-half-width: must be positive" $(field --dim 3 --points "$work/p3.txt" --min-leaf 0.1 --out-vdb "$work/out.vdb" --vdb-half-width 0)
printf '0 0 0\n1e-9 0 0\n0 1e-9 0\n0 0 1e-9\n' > "$work/speck3.txt"
bad "vdb voxels below OpenVDB's smallest" "below the smallest voxel OpenVDB takes" $(field --dim 3 --points "$work/speck3.txt" --min-leaf 1e-10 --out-vdb "$work/out.vdb")
[ ! -e "$work/out.vdb" ] && pass || fail "refused vdb leaves no file"
# OpenVDB is loaded with the .vdb writer's module only, not at every start (apps/vdb_module.h).
LD_DEBUG=files "$cdfmesh" --help 2> "$work/loaded" > /dev/null
grep -q libopenvdb "$work/loaded" && fail "OpenVDB loaded at start" || pass
LD_DEBUG=files "$cdfmesh" field --dim 3 --points "$work/p3.txt" --min-leaf 0.1 --levels 0.2 \
  --out-leaves "$work/vdb.csv" --out-vdb "$work/f.vdb" 2> "$work/loaded" > /dev/null
grep -q libopenvdb "$work/loaded" && pass || fail "OpenVDB loaded for --out-vdb"

# Voronoi-dual meshing.
voronoi() { echo voronoi --out-edges "$work/out.csv" "$@"; }
if "$cdfmesh" voronoi --points "$work/circle.txt" --out-edges "$work/v.csv" --out-vtu "$work/v.vtu" \
     --out-svg "$work/v.svg" --svg-quadtree --out-stats "$work/v.json" > /dev/null; then
  head -1 "$work/v.csv" | grep -qx 'i,j' && pass || fail "voronoi edges header"
  # 40 co-circular sites: some triangulation of the 40-gon, 2n - 3 edges, n - 2 triangles.
  [ "$(tail -n +2 "$work/v.csv" | wc -l)" -eq 77 ] && pass || fail "voronoi edges of a co-circular polygon"
  tail -n +2 "$work/v.csv" | awk -F, '$1 >= $2 { bad = 1 } END { exit bad }' && pass || fail "voronoi edges have i < j"
  tail -n +2 "$work/v.csv" | sort -t, -k1,1n -k2,2n -c && pass || fail "voronoi edges sorted"
  grep -q 'NumberOfCells="38"' "$work/v.vtu" && pass || fail "voronoi vtu triangles"
  grep -q '<rect x=' "$work/v.svg" && pass || fail "voronoi svg quadtree"
  /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['edges'] == 77" "$work/v.json" && pass || fail "voronoi stats"
else
  fail "voronoi run"
fi
"$cdfmesh" case voronoi-hole --out "$work/vh" > /dev/null &&
  "$cdfmesh" voronoi --points "$work/vh/sites.csv" --poly "$work/vh/input.poly" --out-edges "$work/vh2.csv" > /dev/null &&
  cmp -s "$work/vh/edges.csv" "$work/vh2.csv" && pass || fail "a voronoi case's sites and poly give its edges again"
/usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['missing_segments'] == 0 and s['ghosts'] > 0" \
  "$work/vh/stats.json" && pass || fail "voronoi-hole keeps its hole"
printf '0 0\n1 0\n0 1\n1 0\n' > "$work/dup.txt"
"$cdfmesh" voronoi --points "$work/dup.txt" --out-edges "$work/dup.csv" | grep -q '1 duplicates merged' &&
  [ "$(cat "$work/dup.csv" | tr '\n' ' ')" = "i,j 0,1 0,2 1,2 " ] && pass || fail "voronoi merges duplicates"
printf '0 0\n1 1\n2 2\n3 3\n' > "$work/line.txt"
printf '3 2 0 0\n1 0 0\n2 1 1\n3 3 3\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n' > "$work/line.poly"
printf '8 2 0 0\n1 .2 .2\n2 .2 .6\n3 .6 .6\n4 .6 .2\n5 .4 .4\n6 .4 .8\n7 .8 .8\n8 .8 .4\n8 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n0\n' > "$work/overlap.poly"
bad "voronoi two sites" "at least 3 distinct sites" $(printf '0 0\n1 1\n1 1\n' > "$work/two.txt"; voronoi --points "$work/two.txt")
bad "voronoi nan" "not a finite number" $(voronoi --points "$work/nan.txt")
bad "voronoi collinear with a hole" "all lie on one line" $(voronoi --points "$work/line.txt" --poly "$work/line.poly")
bad "voronoi overlapping holes" "holes may not overlap" $(voronoi --points "$work/p2.txt" --poly "$work/overlap.poly")
# A hole far beyond the sites: its tests square lengths that overflow before any root is made.
printf '3 2 0 0\n1 1e161 0\n2 0 1e161\n3 -1e161 -1e161\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n' > "$work/vast.poly"
bad "voronoi hole whose squares overflow" "overflow doubles" $(voronoi --points "$work/p2.txt" --poly "$work/vast.poly")
# 3D Voronoi edges: the eight corners of a cube (co-spherical) and its centre, one duplicate.
printf '0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n0.5 0.5 0.5\n1 1 1\n' > "$work/cube.txt"
if "$cdfmesh" voronoi --dim 3 --points "$work/cube.txt" --out-edges "$work/v3.csv" --out-vtu "$work/v3.vtu" \
     --out-stats "$work/v3.json" > "$work/v3.out"; then
  grep -q '9 sites, .* 1 duplicates merged' "$work/v3.out" && pass || fail "3D voronoi summary"
  head -1 "$work/v3.csv" | grep -qx 'i,j' && pass || fail "3D voronoi edges header"
  tail -n +2 "$work/v3.csv" | awk -F, '$1 >= $2 || $1 > 8 || $2 > 8 { bad = 1 } END { exit bad }' && pass || fail "3D voronoi edges use first indices, i < j"
  tail -n +2 "$work/v3.csv" | sort -t, -k1,1n -k2,2n -c && pass || fail "3D voronoi edges sorted"
  # The centre joins all eight corners; the twelve cube edges are there; twelve tetrahedra.
  [ "$(grep -c ',8$' "$work/v3.csv")" -eq 8 ] && pass || fail "3D voronoi centre edges"
  /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['tetrahedra'] == 12 and s['duplicates'] == 1" "$work/v3.json" && pass || fail "3D voronoi stats"
  grep -q 'NumberOfCells="12"' "$work/v3.vtu" && pass || fail "3D voronoi vtu"
  /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['leaves'] > 1" "$work/v3.json" && pass || fail "3D voronoi octree leaves"
  "$cdfmesh" voronoi --dim 3 --method incremental --points "$work/cube.txt" --out-edges "$work/v3i.csv" > /dev/null &&
    cmp -s "$work/v3.csv" "$work/v3i.csv" && pass || fail "3D voronoi methods agree"
else
  fail "3D voronoi run"
fi
printf '0 0 0\n1 0 0\n0 1 0\n1 1 0\n0.5 0.5 0\n' > "$work/flat3.txt"
bad "3D voronoi coplanar" "all lie on one plane" $(voronoi --dim 3 --points "$work/flat3.txt")
bad "3D voronoi three sites" "at least 4 distinct sites, got 3" $(printf '0 0 0\n1 0 0\n0 1 0\n0 1 0\n' > "$work/three3.txt"; voronoi --dim 3 --points "$work/three3.txt")
bad "3D voronoi nan" "nan3.txt:2" $(printf "0 0 0\n0 nan 1\n" > "$work/nan3.txt"; voronoi --dim 3 --points "$work/nan3.txt")
bad "3D voronoi poly" "--poly: not available with --dim 3" $(voronoi --dim 3 --points "$work/cube.txt" --poly "$work/line.poly")
bad "3D voronoi root" "site 1 lies outside the root" $(voronoi --dim 3 --points "$work/cube.txt" --root 0,0,0,0.99)
bad "3D voronoi method" "expected octree or incremental" $(voronoi --dim 3 --points "$work/cube.txt" --method delaunay)
bad "2D voronoi method" "--method: only with --dim 3" $(voronoi --points "$work/dup.txt" --method octree)
bad "3D voronoi leaf limit" "more than 1 leaves" $(voronoi --dim 3 --points "$work/cube.txt" --max-leaves 1)

# 3D offset surfaces, from points and from STL and OBJ meshes.
printf 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n' > "$work/tri.stl"
head -6 "$work/tri.stl" > "$work/cut.stl"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$work/tri.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n' > "$work/range.obj"
if "$cdfmesh" surface --dim 3 --mesh "$work/tri.stl" --spacing 0.1 --levels 0.1 --min-leaf 0.1 \
     --subsamples 3 --out "$work/s3" > /dev/null &&
   "$cdfmesh" surface --dim 3 --mesh "$work/tri.obj" --spacing 0.1 --levels 0.1 --min-leaf 0.1 \
     --subsamples 3 --out "$work/s3obj" > /dev/null; then
  head -1 "$work/s3/nodes.csv" | grep -qx 'x,y,z,level' && pass || fail "3D nodes header"
  head -1 "$work/s3/edges.csv" | grep -qx 'i,j' && pass || fail "3D edges header"
  cmp -s "$work/s3/nodes.csv" "$work/s3obj/nodes.csv" && pass || fail "STL and OBJ of one triangle differ"
  /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert s['surface_points'] >= 35 and s['nodes'] == sum(s['nodes_per_level'])" \
    "$work/s3/stats.json" && pass || fail "3D surface stats"
else
  fail "3D surface run"
fi
"$cdfmesh" field --dim 3 --mesh "$work/tri.obj" --spacing 0.25 --min-leaf 0.25 --out-leaves "$work/fm.csv" &&
  head -1 "$work/fm.csv" | grep -qx 'level,x0,y0,z0,side,dmin2,dmax2,ncand,candidates' && pass || fail "3D field from a mesh"
bad "2D field mesh" "--mesh: only with --dim 3" $(field --mesh "$work/tri.obj" --min-leaf 0.1)
"$cdfmesh" surface --dim 3 --points "$work/p3.txt" --levels 0.2 --min-leaf 0.2 --subsamples 2 --out "$work/s3p" > /dev/null &&
  [ -s "$work/s3p/surface.vtu" ] && pass || fail "3D surface from points"
bad "3D surface truncated STL" "cut.stl:6: the file ends inside a facet" $(surface --dim 3 --mesh "$work/cut.stl" --levels 0.1 --min-leaf 0.1)
bad "3D surface OBJ index" "range.obj:4: face index 4 out of range" $(surface --dim 3 --mesh "$work/range.obj" --levels 0.1 --min-leaf 0.1)
bad "3D surface extension" "expected a .stl or .obj" $(surface --dim 3 --mesh "$work/p3.txt" --levels 0.1 --min-leaf 0.1)
bad "3D surface spacing" "more than 134217728 surface points" $(surface --dim 3 --mesh "$work/tri.obj" --spacing 1e-9 --levels 0.1 --min-leaf 0.1)
bad "3D surface nan" "nan3.txt:2: .nan. is not a finite number" $(printf "0 0 0\n0 nan 1\n" > "$work/nan3.txt"; surface --dim 3 --points "$work/nan3.txt" --levels 0.1 --min-leaf 0.1)
bad "3D surface planar option" "--merge: not available with --dim 3" $(surface --dim 3 --points "$work/p3.txt" --levels 0.1 --min-leaf 0.1 --merge interior)
bad "3D surface two sources" "exactly one of --points and --mesh" $(surface --dim 3 --points "$work/p3.txt" --mesh "$work/tri.obj" --levels 0.1 --min-leaf 0.1)
bad "2D surface mesh" "--mesh: only with --dim 3" $(surface --points "$work/p2.txt" --mesh "$work/tri.obj" --levels 0.1 --min-leaf 0.1)
bad "3D surface root" "lie outside the root" $(surface --dim 3 --points "$work/p3.txt" --levels 0.1 --min-leaf 0.1 --root 0,0,0,0.5)
bad "voronoi outside the root" "lies outside the root" $(voronoi --points "$work/p2.txt" --root 0,0,0.5)
bad "voronoi needs --out-edges" "out-edges" voronoi --points "$work/p2.txt"
bad "voronoi bad poly" "missing.poly:5" $(voronoi --points "$work/p2.txt" --poly "$work/missing.poly")
bad "voronoi svg in a missing directory" "cannot" $(voronoi --points "$work/p2.txt" --out-svg "$work/nowhere/v.svg")

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]

#!/usr/bin/env bash
# Gmsh reads the mesh.msh of a points case and of an image case, checks mesh coherence and
# reports no error or warning. Usage: gmsh_check.sh PATH/TO/cdfmesh PATH/TO/gmsh
set -eu
cdfmesh=$1 gmsh=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for c in sine donut; do
  "$cdfmesh" case "$c" --out "$work/$c" > /dev/null
  "$gmsh" -check "$work/$c/mesh.msh" > "$work/$c.log" 2>&1
  grep -q "Done checking mesh coherence" "$work/$c.log" || { cat "$work/$c.log"; exit 1; }
  if grep -E "Error|Warning" "$work/$c.log"; then exit 1; fi
  grep -q '"domain"' "$work/$c/mesh.msh"
done
echo "gmsh: 2 meshes checked"

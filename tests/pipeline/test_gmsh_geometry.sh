#!/usr/bin/env bash
# A Gmsh geometry through Debian's gmsh into the FE stages: cases/gleeble-c45/refined.geo (the
# Gleeble specimen, refined in its core) meshed twice as pipelines/gleeble-c45.mk does it
# (setarch -R, the same command line) gives the same file; solidus-mesh --shape gmsh imports it with the cylinder's five
# tags on the right faces, the specimen's volume and smaller elements in the core; and the
# heating stage of the case (its tags, electrodes and controller) on it gives the centre the
# temperature that solidus-mesh's own cylinder gives, an independent mesh of the same specimen.
# Skipped (exit 77) where gmsh is not installed (pipelines/setup-debian.sh --gmsh).
source "$(dirname "$0")/pipeline_test_lib.sh"
command -v gmsh > /dev/null || { echo "SKIP: gmsh is not installed (pipelines/setup-debian.sh --gmsh)"; exit 77; }
geo=$top/cases/gleeble-c45/refined.geo
material=$top/cases/materials/c45.csv
for k in 1 2; do
  setarch "$(uname -m)" -R gmsh -3 -nt 1 -format msh41 "$geo" -o "$work/mesh$k.msh" > "$work/gmsh$k.log" 2>&1 ||
    { cat "$work/gmsh$k.log"; fail "gmsh did not mesh $geo"; }
done
cmp -s "$work/mesh1.msh" "$work/mesh2.msh" || fail "gmsh gave two different meshes of $geo"
"$bin/solidus-mesh/solidus-mesh" -q --shape gmsh --gmsh "$work/mesh1.msh" -o "$work/gmsh.h5" > /dev/null
"$bin/solidus-mesh/solidus-mesh" -q --config "$top/cases/gleeble-c45/mesh.ini" -o "$work/cylinder.h5" > /dev/null
/usr/bin/python3 - "$work/gmsh.h5" << 'EOF' || fail "the imported mesh is not the specimen of refined.geo"
import sys
import h5py
import numpy as np
R, L, grip_low_end, grip_high_start, z_fine = 0.005, 0.125, 0.040, 0.085, (0.0525, 0.0725)
with h5py.File(sys.argv[1], "r") as f:
    nodes = f["mesh/nodes"][:]
    tets = f["mesh/tetrahedra"][:]
    faces = f["mesh/boundary/faces"][:]
    tags = f["mesh/boundary/face_tags"][:]
    names = [n.decode() if isinstance(n, bytes) else n for n in f["mesh/boundary/tag_names"][:]]
ok = True
def check(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and bool(cond)
check(sorted(names) == ["end_high", "end_low", "grip_high", "grip_low", "lateral"], f"tags {names}")
centroid = nodes[faces].mean(axis=1)
radius = np.hypot(centroid[:, 0], centroid[:, 1])
where = {
    "end_low": centroid[:, 2] < 1e-9, "end_high": centroid[:, 2] > L - 1e-9,
    "grip_low": (radius > 0.95 * R) & (centroid[:, 2] < grip_low_end),
    "grip_high": (radius > 0.95 * R) & (centroid[:, 2] > grip_high_start),
    "lateral": (radius > 0.95 * R) & (centroid[:, 2] > grip_low_end) & (centroid[:, 2] < grip_high_start),
}
for k, name in enumerate(names):
    mine = tags == k
    check(mine.any() and where[name][mine].all(), f"{mine.sum()} faces tagged {name}, each where {name} is")
x = nodes[tets]
volume = np.abs(np.einsum("ij,ij->i", x[:, 1] - x[:, 0], np.cross(x[:, 2] - x[:, 0], x[:, 3] - x[:, 0]))).sum() / 6
exact = np.pi * R * R * L
check(0.98 * exact < volume <= exact, f"volume {volume:.5e} m^3 against pi R^2 L = {exact:.5e} (chords: a little less)")
edges = np.linalg.norm(x[:, [0, 0, 0, 1, 1, 2]] - x[:, [1, 2, 3, 2, 3, 3]], axis=2).mean(axis=1)
z = x[:, :, 2].mean(axis=1)
core = edges[(z > z_fine[0]) & (z < z_fine[1])].mean()
away = edges[(z < grip_low_end) | (z > grip_high_start)].mean()
check(core < 0.7 * away, f"mean edge {core * 1e3:.3f} mm in the core, {away * 1e3:.3f} mm away from it")
sys.exit(0 if ok else 1)
EOF
# The case's heating, its programme shortened to a 12 s ramp to 600 degC, on both meshes.
for m in gmsh cylinder; do
  "$bin/solidus-heat/solidus-heat" -q --config "$top/cases/gleeble-c45/heat.ini" --material "$material" \
    --programme "ramp 50 600" --snapshot-interval 100 -i "$work/$m.h5" -o "$work/heat-$m.h5"
done
/usr/bin/python3 - "$work/heat-gmsh.h5" "$work/heat-cylinder.h5" << 'EOF' || fail "the two meshes heat the specimen differently"
import sys
import h5py
centre = []
for path in sys.argv[1:]:
    with h5py.File(path, "r") as f:
        centre.append(f["series/probes/centre"][-1])
rise = centre[1] - 293.15
print(f"centre at the end of the ramp: Gmsh mesh {centre[0] - 273.15:.2f} degC, cylinder {centre[1] - 273.15:.2f} degC, "
      f"difference {100 * abs(centre[0] - centre[1]) / rise:.2f} % of the rise")
sys.exit(0 if abs(centre[0] - centre[1]) < 0.01 * rise else 1)
EOF
echo "PASS"

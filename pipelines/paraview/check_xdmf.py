"""Opens Solidus checkpoints' XDMF files in ParaView and checks what it reads against the HDF5
file itself (read with h5py, not through ParaView): run by pvbatch, under xvfb-run.

  xvfb-run -a pvbatch pipelines/paraview/check_xdmf.py CHECKPOINT.h5 ...

For each checkpoint (its XDMF file is CHECKPOINT.h5.xmf): ParaView's time steps are the
snapshots' times; at the last one it shows a block per thing the snapshot holds (the FE mesh,
each particle species) with as many points as the file, the fields of that stage (the mesh:
temperature, liquid_fraction and electric_potential on the nodes, joule_power_density on the
elements; seed and SPH particles: temperature, density, mass, enthalpy, kind, velocity, and
pressure for SPH), and the range of each block's temperature equals the file's. Prints one line per checkpoint; exits 1 on the first
mismatch, naming it, 2 when a file is missing.
"""
import os
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import UpdatePipeline, XDMFReader

# The fields ParaView must show on each block: the FE mesh's nodes and elements, and particles.
MESH_POINT_FIELDS = ["temperature", "liquid_fraction", "electric_potential"]
MESH_CELL_FIELDS = ["joule_power_density"]
PARTICLE_FIELDS = {"seed": ["temperature", "density", "mass", "enthalpy", "kind", "velocity"],
                   "sph": ["temperature", "density", "mass", "enthalpy", "kind", "velocity", "pressure"]}


def fail(message, status=1):
    print(f"check_xdmf.py: {message}", file=sys.stderr)
    sys.exit(status)


def expected(path):
    """(stage, snapshot times, {block name: (points, temperature range)} of the last snapshot),
    read from the HDF5 file: "mesh" for the FE mesh's nodes, each particle species by its name."""
    with h5py.File(path, "r") as f:
        stage = f.attrs["stage"]
        stage = stage.decode() if isinstance(stage, bytes) else str(stage)
        steps = sorted(f["data"].keys(), key=int)
        times = [float(f["data"][s].attrs["time"]) for s in steps]
        last = f["data"][steps[-1]]
        blocks = {}
        if "mesh" in last:
            t = last["mesh/nodal/temperature"][()]
            blocks["mesh"] = (f["mesh/nodes"].shape[0], (float(t.min()), float(t.max())))
        for name, sp in last.get("particles", {}).items():
            t = sp["temperature"][()]
            blocks[name] = (t.size, (float(t.min()), float(t.max())))
    return stage, times, blocks


def leaves(data):
    """{name: dataset} of the leaves of ParaView's multiblock data."""
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet
    out = {}
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        # The reader names a block of a temporal collection by its grid and the step's index: "mesh[8]".
        name = it.GetCurrentMetaData().Get(vtkCompositeDataSet.NAME()).split("[")[0]
        out[name] = it.GetCurrentDataObject()
        it.GoToNextItem()
    return out


def check(path):
    xmf = path + ".xmf"
    if not os.path.isfile(path) or not os.path.isfile(xmf):
        fail(f"{path}: no such checkpoint or no {os.path.basename(xmf)} beside it", 2)
    stage, times, want = expected(path)
    reader = XDMFReader(FileNames=[xmf])
    got_times = list(reader.TimestepValues) if len(times) > 1 else [times[0]]
    if len(got_times) != len(times) or not np.allclose(got_times, times, rtol=1e-12, atol=1e-15):
        fail(f"{xmf}: ParaView's time steps {got_times} are not the file's snapshots' times {times}")
    UpdatePipeline(time=times[-1], proxy=reader)
    got = leaves(servermanager.Fetch(reader))
    if sorted(got) != sorted(want):
        fail(f"{xmf}: ParaView shows the blocks {sorted(got)}, the file holds {sorted(want)}")
    described = []
    for name, (count, t_range) in want.items():
        block = got[name]
        if block.GetNumberOfPoints() != count:
            fail(f"{xmf}: block '{name}' has {block.GetNumberOfPoints()} points in ParaView, {count} in the file")
        point_fields = MESH_POINT_FIELDS if name == "mesh" else PARTICLE_FIELDS.get(stage, [])
        cell_fields = MESH_CELL_FIELDS if name == "mesh" else []
        for field in point_fields:
            if block.GetPointData().GetArray(field) is None:
                fail(f"{xmf}: block '{name}' has no point field '{field}' in ParaView ({stage} checkpoint)")
        for field in cell_fields:
            if block.GetCellData().GetArray(field) is None:
                fail(f"{xmf}: block '{name}' has no cell field '{field}' in ParaView ({stage} checkpoint)")
        lo, hi = block.GetPointData().GetArray("temperature").GetRange()
        if not np.allclose((lo, hi), t_range, rtol=1e-12):
            fail(f"{xmf}: block '{name}' at t = {times[-1]} s has temperatures {lo}..{hi} K in ParaView, "
                 f"{t_range[0]}..{t_range[1]} K in the file")
        described.append(f"{name} {count} points, {lo:.2f}..{hi:.2f} K")
    print(f"{os.path.basename(path)}: {stage}, {len(times)} time steps; at t = {times[-1]:g} s "
          f"{'; '.join(described)}: as in the file")


if len(sys.argv) < 2:
    fail("usage: pvbatch check_xdmf.py CHECKPOINT.h5 ...", 2)
for p in sys.argv[1:]:
    check(p)

"""What the studies share to read their input and write their results, so that a user's
mistake gives one line naming the file and what was expected (exit status 1), not a Python
traceback, and a result is never left half written:

- open_checkpoint(path, stage): the HDF5 file of a Solidus checkpoint of that stage
  (schema "solidus-checkpoint", attribute stage = "sph", "heat", ...) holding a snapshot;
  parse_config(text): the resolved configuration it stores (root attribute `config`) as a dict;
- values(group, name, unit, path): a dataset's values after checking its 'unit' attribute
  (the tools check it on read too: a 2D mass is in kg/m, a 3D one in kg);
- snapshots(f, path): each snapshot of a scene's run with its fluid species, in step order;
  fluid_snapshots(path, ...): the fluid particles' positions (and other records) of each;
- read_csv_rows(paths): the rows of CSV files (a sweep's table);
- run_tool(command): a tool's run, its failure one line;
- atomic(path): a temporary name beside path that is renamed onto it when the block ends
  without an error; csv_file(path) and write_table(path, rows): a CSV written so;
- pyplot(): matplotlib's pyplot, drawing without a display; save_chart(fig, path): a chart
  written atomically.
"""
import contextlib
import csv
import os
import subprocess
import sys


def fail(message):
    """Stops the script with `message` on one line of stderr, prefixed by the script's name."""
    raise SystemExit(f"{os.path.basename(sys.argv[0])}: {message}")


def text(value):
    """An HDF5 string attribute or dataset element as str (None stays None)."""
    return value.decode() if isinstance(value, bytes) else (None if value is None else str(value))


def open_checkpoint(path, stage):
    """The open h5py.File of the solidus-`stage` checkpoint at `path` (read only); stage None:
    a checkpoint of any stage."""
    import h5py
    expected = f"a solidus-{stage} checkpoint" if stage else "a Solidus checkpoint"
    if not os.path.isfile(path):
        fail(f"{path}: no such file (expected {expected})")
    try:
        f = h5py.File(path, "r")
    except OSError:
        fail(f"{path}: not an HDF5 file (expected {expected})")
    schema, got = text(f.attrs.get("schema")), text(f.attrs.get("stage"))
    if schema != "solidus-checkpoint" or got is None:
        f.close()
        fail(f"{path}: not a Solidus checkpoint (expected {expected})")
    if stage is not None and got != stage:
        f.close()
        fail(f"{path}: a solidus-{got} checkpoint (expected {expected})")
    if "data" not in f or len(f["data"]) == 0:
        f.close()
        fail(f"{path}: holds no snapshot (expected {expected} with snapshots)")
    return f


def parse_config(config):
    """The resolved configuration a checkpoint stores (root attribute `config`) as a dict of strings."""
    out = {}
    for line in config.splitlines():
        if "=" in line:
            k, v = line.split("=", 1)
            out[k.strip()] = v.strip().strip('"')
    return out


def values(group, name, unit, path):
    """group[name][()] after checking its 'unit' attribute is `unit` (None: not checked)."""
    if name not in group:
        fail(f"{path}: no {group.name}/{name} (expected {unit or 'a dataset'})")
    ds = group[name]
    got = text(ds.attrs.get("unit"))
    if unit is not None and got != unit:
        fail(f"{path}: {ds.name} is in '{got}', expected '{unit}'")
    return ds[()]


def species(snapshot, name, path):
    """The particle species `name` of a snapshot group ("fluid" for a scene run)."""
    if "particles" not in snapshot or name not in snapshot["particles"]:
        have = ", ".join(snapshot["particles"].keys()) if "particles" in snapshot else "none"
        fail(f"{path}: snapshot {snapshot.name} has no particle species '{name}' (has {have}): "
             "expected a run of a scene (not of an --input checkpoint)")
    return snapshot["particles"][name]


def snapshots(f, path, name="fluid"):
    """(snapshot group, its particle species `name`) of each snapshot of the open checkpoint
    `f` (read from `path`), in step order."""
    for step in sorted(f["data"].keys(), key=int):
        g = f["data"][step]
        yield g, species(g, name, path)


def fluid_snapshots(path, *records):
    """(time [s], x, y [m], then each of `records` such as "velocity/y", of the fluid particles)
    of each snapshot of a solidus-sph checkpoint."""
    # A wrong file (missing, not HDF5, another stage's checkpoint, a species other than the
    # scene's "fluid", positions not in m) is one line naming it, not a traceback.
    units = {"velocity/y": "m/s", "velocity/x": "m/s"}
    with open_checkpoint(path, "sph") as f:
        for g, sp in snapshots(f, path):
            fluid = values(sp, "kind", None, path) == 0
            yield (g.attrs["time"], values(sp, "position/x", "m", path)[fluid],
                   values(sp, "position/y", "m", path)[fluid],
                   *(values(sp, r, units.get(r), path)[fluid] for r in records))


def read_csv_rows(paths):
    """The rows (dicts of strings) of the CSV files `paths`, one after the other."""
    import csv
    rows = []
    for p in paths:
        try:
            with open(p, newline="") as fh:
                rows.extend(csv.DictReader(fh))
        except OSError as e:
            fail(f"{p}: cannot read it ({e.strerror})")
    return rows


def run_tool(command, **kwargs):
    """subprocess.run(command, check=True, **kwargs), a failure one line naming the tool."""
    try:
        result = subprocess.run(command, **kwargs)
    except OSError as e:
        fail(f"{command[0]}: cannot run it ({e.strerror}): expected the tool's executable (--tool)")
    if result.returncode != 0:
        out = command[command.index("--output") + 1] if "--output" in command else "its output"
        fail(f"{os.path.basename(command[0])} failed (exit {result.returncode}) writing {out}; "
             f"the command: {' '.join(command)}")
    return result


@contextlib.contextmanager
def atomic(path):
    """Yields a temporary path beside `path`, renamed onto it when the block succeeds (removed
    when it fails): a reader never sees a half-written result."""
    base, ext = os.path.splitext(path)
    tmp = f"{base}.tmp{os.getpid()}{ext}"  # keeps the extension: matplotlib picks the format by it
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


@contextlib.contextmanager
def csv_file(path):
    """Yields a csv.writer of the CSV file `path`, written atomically."""
    with atomic(path) as tmp, open(tmp, "w", newline="") as f:
        yield csv.writer(f)


def write_table(path, rows, float_format=".6g"):
    """`rows` (dicts with the same keys, in the same order) as the CSV `path`: a header of the
    keys, then a line per row with its floats written as `float_format`."""
    with csv_file(path) as w:
        w.writerow(rows[0].keys())
        for r in rows:
            w.writerow([f"{v:{float_format}}" if isinstance(v, float) else v for v in r.values()])


def pyplot():
    """matplotlib.pyplot on the Agg backend: the charts are drawn without a display."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_chart(fig, path, dpi=120):
    """Saves the matplotlib figure `fig` as `path` (its format by the extension), atomically."""
    with atomic(path) as tmp:  # atomic's name keeps the extension, which matplotlib goes by
        fig.savefig(tmp, dpi=dpi)

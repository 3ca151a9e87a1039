"""A Solidus material file (docs/materials.md) read for the studies' references: its scalar
lines (`name [unit] = value`) and its property table, piecewise linear in T, clamped at the
ends as the tools clamp it.

  m = read_material("cases/materials/c45.csv"); m.property("k", 1550.0)   # T in degC
"""
import numpy as np

from .checkpoint_input import fail


class Material:
    def __init__(self, path, scalars, columns, table):
        self.path, self.scalars, self.columns, self.table = path, scalars, columns, table

    def property(self, name, t_c):
        """The tabulated property `name` ("k", "cp", "rho", ...) at t_c [degC], linear between rows."""
        if name not in self.columns:
            fail(f"{self.path}: no column '{name}' (has {', '.join(self.columns)})")
        j = self.columns.index(name)
        return float(np.interp(t_c, self.table[:, 0], self.table[:, j]))


def read_material(path):
    scalars, columns, rows = {}, None, []
    try:
        lines = open(path, encoding="utf-8").read().splitlines()
    except OSError as e:
        fail(f"{path}: cannot read it ({e.strerror}): expected a material file (docs/materials.md)")
    for line in lines:
        text = line.split("#", 1)[0].strip()
        if not text:
            continue
        if columns is None and "=" in text:
            key, value = (s.strip() for s in text.split("=", 1))
            scalars[key.split("[")[0].strip()] = value
        elif columns is None:
            columns = [c.split("[")[0].strip() for c in text.split(",")]
        else:
            rows.append([float(v) for v in text.split(",")])
    if columns is None or columns[0] != "T" or not rows:
        fail(f"{path}: no property table (expected a header 'T [degC], k [W/(m*K)], ...' and rows)")
    return Material(path, scalars, columns, np.array(rows))

#!/usr/bin/env bash
# The studies' package (pipelines/solidus_studies): every module imports by its name, as
# `python3 -m solidus_studies.<module>` runs it (the studies import each other by relative
# imports: a module renamed or moved without its importers fails here), and none edits
# sys.path. Modules that need PySPH are imported only where Debian's python3 has it.
set -euo pipefail
top=$1
! grep -n "sys\.path" "$top"/pipelines/solidus_studies/*.py || { echo "FAIL: a study edits sys.path"; exit 1; }
PYTHONPATH="$top/pipelines" /usr/bin/python3 - <<'PY'
import importlib
import pkgutil

import solidus_studies

imported, skipped = [], []
for module in pkgutil.iter_modules(solidus_studies.__path__):
    name = f"solidus_studies.{module.name}"
    try:
        importlib.import_module(name)
    except ModuleNotFoundError as e:
        if (e.name or "").split(".")[0] not in ("pysph", "compyle"):
            raise
        skipped.append(module.name)
        continue
    except SystemExit as e:  # dam_break_pysph stops at once, with one line, without PySPH
        if "pysph" not in str(e):
            raise
        skipped.append(module.name)
        continue
    imported.append(module.name)
print(f"{len(imported)} modules imported" + (f"; without PySPH, not {', '.join(skipped)}" if skipped else ""))
PY

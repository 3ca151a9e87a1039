"""The studies behind docs/: scripts that run the tools on the cases of cases/, read their
checkpoints and write the figures and numbers the documentation quotes. One package, so that
the scripts import each other by name; each study is a module run as

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.<module> [options]

from the repository's root (Debian's interpreter: it has h5py, matplotlib, scipy and, with
pipelines/setup-debian.sh --benchmarks, PySPH). `--help` describes each. What they share:

- checkpoint_input: a checkpoint's snapshots read with their units checked, a tool's run, a
  result written atomically, a user's mistake as one line;
- study_options: the command-line options and argument types the studies share;
- dam_break_experiments, dam_break_front, dam_break_column_height: the dam break's reference
  data (Martin & Moyce, Koshizuka & Oka) and how a run's surge front and column height are
  measured against them;
- interfoam: an OpenFOAM interFoam case written, run and read back.
"""
import os

# The case files (cases/<case>/*.ini) the studies run.
REPOSITORY = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CASES = os.path.join(REPOSITORY, "cases")


def case_file(case, name):
    """The path of cases/<case>/<name>."""
    return os.path.join(CASES, case, name)

# Remakes the charts in docs/figures/ (and the numbers behind them) from runs.
#
#   make -f pipelines/charts.mk            # all charts
#   make -f pipelines/charts.mk dam-break  # the SPH dam break against Martin & Moyce / Koshizuka & Oka
#   make -f pipelines/charts.mk dam-break-3d  # the same in 3D at a/20 and a/40 (2 threads)
#   make -f pipelines/charts.mk dam-break-gate  # side studies at a/40: front robustness, a lifted gate
#   make -f pipelines/charts.mk dam-break-pysph  # the 2D dam break by solidus-sph and PySPH, same particles
#   make -f pipelines/charts.mk dam-break-sensitivity  # a/40 with alpha, c0, h, kernel, integrator, diffusion varied
#   make -f pipelines/charts.mk dam-break-openfoam  # the 2D dam break by interFoam (volume of fluid), 3 grids, 2 wall conditions
#   make -f pipelines/charts.mk stefan     # two-phase Stefan by solidus-sph and solidus-heat: front error against wall time
#
# The dam-break sweep runs five resolutions (a/20 ... a/120: about 3 min in all on one core of a
# quiet 2-core machine), the 3D one two (about 7 min on both cores, 1.7 GB of snapshots), the PySPH cross-check
# two (a/40 and a/80, about 5 min on both cores, python3-pysph), the sensitivity study 18 runs at a/40 (under 2 min on both cores),
# the interFoam cross-check six runs (openfoam; a/20 and a/40 about 15 min on one core, the two a/80 runs an hour or more
# each: OPENFOAM_CELLS="20 40" skips them); the heating chart needs the Gleeble heat stage (pipelines/gleeble-c45.mk);
# the Stefan sweep runs 15 FE and 7 SPH cases (about 6 min on one core, most of it the SPH run at dp = 0.0625 mm).
include $(dir $(lastword $(MAKEFILE_LIST)))conventions.mk

FIG  := $(TOP)/docs/figures
RUNS ?= $(TOP)/runs
# Debian's, with python3-h5py and python3-matplotlib (the comment on a line of its own: on the
# assignment's line its leading spaces would end up in $(PY)).
PY   := /usr/bin/python3
DAM  := $(TOP)/cases/dam-break
# The studies are modules of one package: $(STUDY).<module> runs one.
STUDIES := $(TOP)/pipelines/solidus_studies
STUDY := PYTHONPATH=$(TOP)/pipelines $(PY) -m solidus_studies
# What every dam-break study imports: the reference data, the front's and the column height's
# measures, the shared options, and the checkpoint reader and atomic writer of every study.
DAM_READERS := $(addprefix $(STUDIES)/,__init__.py checkpoint_input.py study_options.py \
                 dam_break_experiments.py dam_break_front.py dam_break_column_height.py)
DAM_COMMON := $(DAM_READERS) $(BIN)/solidus-sph/solidus-sph

.PHONY: all dam-break dam-break-3d dam-break-gate dam-break-pysph dam-break-sensitivity dam-break-openfoam heating stefan
all: dam-break dam-break-3d dam-break-gate dam-break-pysph dam-break-sensitivity dam-break-openfoam heating stefan

dam-break: $(FIG)/dam_break_front.png
$(FIG)/dam_break_front.png: $(STUDIES)/dam_break_resolution.py $(DAM_COMMON) $(DAM)/dam-break-2d.ini
	$(STUDY).dam_break_resolution --tool $(BIN)/solidus-sph/solidus-sph \
	  --out $(RUNS)/dam-break --figures $(FIG)

dam-break-3d: $(FIG)/dam_break_3d_front.png
$(FIG)/dam_break_3d_front.png: $(STUDIES)/dam_break_resolution.py $(DAM_COMMON) $(DAM)/dam-break-3d.ini
	$(STUDY).dam_break_resolution --tool $(BIN)/solidus-sph/solidus-sph \
	  --out $(RUNS)/dam-break --figures $(FIG) --dimension 3 --cells 20 40 --threads 2

dam-break-gate: $(FIG)/dam_break_gate.csv
$(FIG)/dam_break_gate.csv: $(STUDIES)/dam_break_gate.py $(DAM_COMMON) $(DAM)/dam-break-2d.ini
	$(STUDY).dam_break_gate --tool $(BIN)/solidus-sph/solidus-sph \
	  --out $(RUNS)/dam-break --figures $(FIG)

dam-break-pysph: $(FIG)/dam_break_pysph.png
# pysph_dam_break_2d reads solidus-sph's particles with the benchmark's reader.
$(FIG)/dam_break_pysph.png: $(addprefix $(STUDIES)/,dam_break_pysph.py pysph_dam_break_2d.py benchmark_pysph_dam_break.py) \
                            $(DAM_COMMON) $(DAM)/dam-break-2d.ini
	$(STUDY).dam_break_pysph --tool $(BIN)/solidus-sph/solidus-sph \
	  --out $(RUNS)/dam-break --figures $(FIG)

# The chart also plots the resolution sweep's errors (dam_break_resolution.csv, made by dam-break).
dam-break-sensitivity: $(FIG)/dam_break_sensitivity.png
$(FIG)/dam_break_sensitivity.png: $(STUDIES)/dam_break_sensitivity.py $(DAM_COMMON) $(DAM)/dam-break-2d.ini \
                                  $(FIG)/dam_break_resolution.csv
	$(STUDY).dam_break_sensitivity --tool $(BIN)/solidus-sph/solidus-sph \
	  --out $(RUNS)/dam-break --figures $(FIG)

# Compares solidus-sph's sweep (dam_break_front.csv, made by dam-break) with interFoam's fronts.
# The a/80 runs take an hour or more each; OPENFOAM_CELLS="20 40" skips them, but the committed
# dam_break_openfoam_front.csv must keep an a/80 run: the test SurgeFrontWithinFivePercentOf-
# VolumeOfFluidSolution compares with it and fails on a coarser one.
OPENFOAM_CELLS ?= 20 40 80
dam-break-openfoam: $(FIG)/dam_break_openfoam.png
$(FIG)/dam_break_openfoam.png: $(STUDIES)/dam_break_openfoam.py $(STUDIES)/interfoam.py $(DAM_READERS) \
                               $(FIG)/dam_break_front.png
	$(STUDY).dam_break_openfoam --out $(RUNS)/openfoam --figures $(FIG) --cells $(OPENFOAM_CELLS)

stefan: $(FIG)/stefan-accuracy.png
$(FIG)/stefan-accuracy.png: $(addprefix $(STUDIES)/,__init__.py stefan_accuracy.py checkpoint_input.py) \
                            $(TOP)/cases/materials/stefan-steel.csv \
                            $(addprefix $(BIN)/,solidus-sph/solidus-sph solidus-heat/solidus-heat solidus-mesh/solidus-mesh)
	$(STUDY).stefan_accuracy --out $(RUNS)/stefan --figures $(FIG) --bin $(BIN)

heating: $(FIG)/heating_gleeble_c45.png
$(FIG)/heating_gleeble_c45.png: $(RUNS)/gleeble-c45/heat.h5 \
                                $(addprefix $(STUDIES)/,__init__.py gleeble_c45_chart.py checkpoint_input.py)
	$(STUDY).gleeble_c45_chart $< $@

# The Gleeble pipeline decides whether heat.h5 is out of date (its mesh, parameters, material,
# tool): FORCE makes this rule ask it every time, and make then re-reads heat.h5's time, so the
# chart is redrawn only when the sub-make did rebuild it. (Under `make -n` the sub-make lists
# what it would rebuild, but this make cannot know that heat.h5 would change: the chart's own
# line shows only when the chart is out of date already.)
$(RUNS)/gleeble-c45/heat.h5: FORCE
	$(MAKE) -f $(TOP)/pipelines/gleeble-c45.mk OUT=$(RUNS)/gleeble-c45 heat

.PHONY: FORCE
FORCE:

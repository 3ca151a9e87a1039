# Remakes the charts in docs/figures/ (and the numbers behind them) from runs.
#
#   make -f pipelines/charts.mk            # all charts
#   make -f pipelines/charts.mk dam-break  # the SPH dam break against Martin & Moyce / Koshizuka & Oka
#   make -f pipelines/charts.mk dam-break-3d  # the same in 3D at a/20 and a/40 (2 threads)
#   make -f pipelines/charts.mk dam-break-gate  # side studies at a/40: front robustness, a lifted gate
#   make -f pipelines/charts.mk dam-break-pysph  # the 2D dam break by solidus-sph and PySPH, same particles
#   make -f pipelines/charts.mk dam-break-sensitivity  # a/40 with alpha, c0, h, kernel, integrator, diffusion varied
#   make -f pipelines/charts.mk dam-break-openfoam  # the 2D dam break by interFoam (volume of fluid), 3 grids, 2 wall conditions
#   make -f pipelines/charts.mk sph-studies  # the SPH criteria not met, as studies (tests/sph DISABLED_*): runs/sph-studies.log
#   make -f pipelines/charts.mk hybrid-gleeble  # the Gleeble scene's solidification: H(T) models, heat alone, c0 10 m/s (~35 min)
#   make -f pipelines/charts.mk heat-only  # model reduction: heat-only stepping at rest, steps saved against temperature error
#   make -f pipelines/charts.mk stefan     # two-phase Stefan by solidus-sph and solidus-heat: front error against wall time
#   make -j2 -f pipelines/charts.mk contact-conduction  # accuracy against cost, SPH and FEM, two C45 blocks in contact
#   make -j2 -f pipelines/charts.mk transient-cylinder  # accuracy against cost, FEM, the cooling cylinder (Bi = 1)
#   make -j2 -f pipelines/charts.mk stability-map  # the SPH flow's stability map (2D hydrostatic tank, CFL x h/dp x dp)
#   make -j2 -f pipelines/charts.mk solidification-stability  # SPH solidification's map: solid viscosity x CFL x integrator
#                                                  # (the closed box of freezing alloy, 42 runs)
#   make -j2 -f pipelines/charts.mk frozen-solids  # model reduction: frozen solids on the closed box, rigid
#                                                  # fraction x solid viscosity (12 runs, about a minute on both cores)
#   make -j2 -f pipelines/charts.mk heat-stability  # the heat solvers' map, SPH and FE: mushy range x k_l/k_s
#                                                  # (two-phase Stefan, 54 runs and 18 references)
#   make -f pipelines/charts.mk pictures  # the ParaView pictures (pipelines/pictures.mk), part of all where pvbatch is installed
#   make -j2 -f pipelines/charts.mk SMALL=1 charts-smoke  # all four reduced (a few points, a short tank run), in
#                                                  # runs/small/figures, not docs/figures (the test Pipeline.ChartsSmoke)
#
# The dam-break sweep runs five resolutions (a/20 ... a/120: about 3 min in all on one core of a
# quiet 2-core machine), the 3D one two (about 7 min on both cores, 1.7 GB of snapshots), the PySPH cross-check
# two (a/40 and a/80, about 5 min on both cores, python3-pysph), the sensitivity study 18 runs at a/40 (under 2 min on both cores),
# the interFoam cross-check six runs (openfoam; a/20 and a/40 about 15 min on one core, the two a/80 runs an hour or more
# each: OPENFOAM_CELLS="20 40" skips them); the heating chart needs the Gleeble heat stage (pipelines/gleeble-c45.mk).
# The contact-conduction chart runs 20 SPH and 16 FEM points (pipelines/contact-conduction.mk), the transient-cylinder
# chart 32 FEM points (pipelines/transient-cylinder.mk, about 2 min on both cores), the stability map 48
# tank runs (pipelines/hydrostatic-tank.mk), each point a file made by that pipeline, so -j2 runs two at a time and an
# interrupted sweep continues.
# The solidification map runs 42 points of the closed box (pipelines/solidification-box.mk; about
# 4 min on both cores, most of it the symplectic runs at nu_s = 0.1 m^2/s, 30 s each).
# The Stefan sweep runs 15 FE and 7 SPH cases (about 6 min on one core, most of it the SPH run at dp = 0.0625 mm).
include $(dir $(lastword $(MAKEFILE_LIST)))conventions.mk

# SMALL=1: the reduced sweeps of charts-smoke, in their own runs and figures folders (a smaller
# sweep's table must not stand for the full one, nor its charts replace the docs' figures).
ifdef SMALL
RUNS ?= $(TOP)/runs/small
FIG  ?= $(RUNS)/figures
CONTACT_SWEEP := SPH_DPS="0.001 0.0005" SPH_CS="0.1 0.4" SPH_HS= FEM_SIZES="0.001 0.0005" FEM_DTS="0.2 0.05"
CYLINDER_SWEEP := FEM_SIZES="0.001667 0.000833" FEM_DTS="0.1021 0.02552"
TANK_SWEEP := STAB_DP=0.02 STAB_HS="1.3 2.0" STAB_DPS="0.02" STAB_CFLS="0.2 3" STAB_SYMPLECTIC_CFLS=0.6 STAB_END=0.3
SOLID_SWEEP := SOLID_NUS=default SOLID_CFLS=0.2 SOLID_REF_CFL=0.1
HEAT_SWEEP := HEAT_WIDTHS="1 16" HEAT_RATIOS="1 4" HEAT_RUNS="sph fe0.2" HEAT_SPH_DP=0.5 HEAT_FE_ELEMENT=0.5 HEAT_REF_CELLS=200
else
RUNS ?= $(TOP)/runs
FIG  ?= $(TOP)/docs/figures
endif
DAM  := $(TOP)/cases/dam-break
# What every dam-break study imports: the reference data, the front's and the column height's
# measures, the shared options, and the checkpoint reader and atomic writer of every study.
DAM_READERS := $(addprefix $(STUDIES)/,__init__.py checkpoint_input.py study_options.py \
                 dam_break_experiments.py dam_break_front.py dam_break_column_height.py)
DAM_COMMON := $(DAM_READERS) $(BIN)/solidus-sph/solidus-sph

.PHONY: all dam-break dam-break-3d dam-break-gate dam-break-pysph dam-break-sensitivity dam-break-openfoam heating \
        contact-conduction transient-cylinder stability-map charts-smoke stefan heat-only solidification-stability \
        hybrid-gleeble heat-stability frozen-solids
all: dam-break dam-break-3d dam-break-gate dam-break-pysph dam-break-sensitivity dam-break-openfoam heating \
     contact-conduction transient-cylinder stability-map stefan heat-only solidification-stability hybrid-gleeble \
     heat-stability frozen-solids
charts-smoke: contact-conduction transient-cylinder stability-map solidification-stability heat-stability
# The pictures (pipelines/pictures.mk: ParaView renders of the checkpoints) join `all` where
# pvbatch is installed (pipelines/setup-debian.sh --paraview); `make pictures` says so where not.
ifneq ($(shell command -v pvbatch),)
all: pictures
endif
.PHONY: pictures
pictures:
	@command -v pvbatch > /dev/null || { echo "pictures: pvbatch is not installed (pipelines/setup-debian.sh --paraview)" >&2; exit 2; }
	$(MAKE) -f $(TOP)/pipelines/pictures.mk FIG=$(FIG) RUNS=$(RUNS)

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

# The verification studies written as gtest cases (DISABLED_* in tests/sph/: criteria the model
# misses, not registered in ctest): their output, pass or fail, is the study's record.
.PHONY: sph-studies
sph-studies: $(RUNS)/sph-studies.log
$(RUNS)/sph-studies.log: $(TOP)/build/tests/sph/test_sph
	mkdir -p $(dir $@)
	-OMP_WAIT_POLICY=passive $< --gtest_also_run_disabled_tests --gtest_filter='*DISABLED_*' > $@.tmp 2>&1
	mv $@.tmp $@
	@grep -E '^\[ *(PASSED|FAILED) *\]' $@ || true

heat-only: $(FIG)/heat_only_reduction.png
$(FIG)/heat_only_reduction.png: $(addprefix $(STUDIES)/,__init__.py heat_only_reduction.py checkpoint_input.py study_options.py) \
                                $(addprefix $(TOP)/cases/settling-tank/,settling-tank.ini liquid.csv) $(BIN)/solidus-sph/solidus-sph
	$(STUDY).heat_only_reduction --tool $(BIN)/solidus-sph/solidus-sph --out $(RUNS)/heat-only --figures $(FIG)

stefan: $(FIG)/stefan-accuracy.png
$(FIG)/stefan-accuracy.png: $(addprefix $(STUDIES)/,__init__.py stefan_accuracy.py checkpoint_input.py) \
                            $(TOP)/cases/materials/stefan-steel.csv \
                            $(addprefix $(BIN)/,solidus-sph/solidus-sph solidus-heat/solidus-heat solidus-mesh/solidus-mesh)
	$(STUDY).stefan_accuracy --out $(RUNS)/stefan --figures $(FIG) --bin $(BIN)

# The Gleeble C45 scene's hybrid solidification: the default pipeline's run (tabulated H(T)), the
# same chain with the seed's H(T) (Eqs. 9-10) in every stage, and the cheaper model, heat alone
# (--flow off: no flow, shrinkage or voids) on the default seed, and the fuller model the
# default's sound speed reduces (10 m/s for 3: ~20 minutes); the chart and a table of the centre's
# solidification time of each (docs/verification/hybrid-gleeble-c45.md).
hybrid-gleeble: $(FIG)/hybrid_gleeble_c45.png
GLEEBLE_VARIANTS := $(RUNS)/gleeble-c45-variants
$(FIG)/hybrid_gleeble_c45.png: $(RUNS)/gleeble-c45/sph.h5 $(GLEEBLE_VARIANTS)/seed-model/sph.h5 \
                               $(GLEEBLE_VARIANTS)/heat-alone.h5 $(GLEEBLE_VARIANTS)/coarse/report.txt \
                               $(GLEEBLE_VARIANTS)/sound-speed-10.h5 \
                               $(STUDY_BASE) $(STUDIES)/gleeble_hybrid_chart.py $(STUDIES)/gleeble_hybrid_report.py
	$(STUDY).gleeble_hybrid_chart --out $@ "tabulated H(T)=$(RUNS)/gleeble-c45/sph.h5" \
	  "seed H(T)=$(GLEEBLE_VARIANTS)/seed-model/sph.h5" "heat alone, tabulated=$(GLEEBLE_VARIANTS)/heat-alone.h5" \
	  "particles dp 1 mm, tabulated=$(GLEEBLE_VARIANTS)/coarse/sph.h5" \
	  "c0 10 m/s, tabulated=$(GLEEBLE_VARIANTS)/sound-speed-10.h5"
$(RUNS)/gleeble-c45/sph.h5: FORCE
	$(MAKE) -f $(TOP)/pipelines/gleeble-c45.mk OUT=$(RUNS)/gleeble-c45 sph
# The seed's H(T): the case's parameters with enthalpy-model = seed in every stage that has it.
$(GLEEBLE_VARIANTS)/seed-model/sph.h5: FORCE
	mkdir -p $(GLEEBLE_VARIANTS)/seed-model-case
	for f in mesh heat seed sph pores; do \
	  sed '/^enthalpy-model *=/d' $(TOP)/cases/gleeble-c45/$$f.ini > $(GLEEBLE_VARIANTS)/seed-model-case/$$f.ini.new; \
	  case $$f in heat|seed|sph) echo 'enthalpy-model = seed' >> $(GLEEBLE_VARIANTS)/seed-model-case/$$f.ini.new;; esac; \
	  cmp -s $(GLEEBLE_VARIANTS)/seed-model-case/$$f.ini.new $(GLEEBLE_VARIANTS)/seed-model-case/$$f.ini || \
	    mv $(GLEEBLE_VARIANTS)/seed-model-case/$$f.ini.new $(GLEEBLE_VARIANTS)/seed-model-case/$$f.ini; \
	  rm -f $(GLEEBLE_VARIANTS)/seed-model-case/$$f.ini.new; \
	done
	$(MAKE) -f $(TOP)/pipelines/gleeble-c45.mk OUT=$(GLEEBLE_VARIANTS)/seed-model CASE=$(GLEEBLE_VARIANTS)/seed-model-case sph
# A coarser particle region (model reduction): the seed's dp 1 mm for 0.5 mm, the chain through
# the pores and the report (every other parameter the case's).
$(GLEEBLE_VARIANTS)/coarse/report.txt: FORCE
	mkdir -p $(GLEEBLE_VARIANTS)/coarse-case
	for f in mesh heat seed sph pores; do \
	  if [ $$f = seed ]; then sed 's/^dp *=.*/dp = 1e-3/' $(TOP)/cases/gleeble-c45/$$f.ini; else cat $(TOP)/cases/gleeble-c45/$$f.ini; fi \
	    > $(GLEEBLE_VARIANTS)/coarse-case/$$f.ini.new; \
	  cmp -s $(GLEEBLE_VARIANTS)/coarse-case/$$f.ini.new $(GLEEBLE_VARIANTS)/coarse-case/$$f.ini || \
	    mv $(GLEEBLE_VARIANTS)/coarse-case/$$f.ini.new $(GLEEBLE_VARIANTS)/coarse-case/$$f.ini; \
	  rm -f $(GLEEBLE_VARIANTS)/coarse-case/$$f.ini.new; \
	done
	$(MAKE) -f $(TOP)/pipelines/gleeble-c45.mk OUT=$(GLEEBLE_VARIANTS)/coarse CASE=$(GLEEBLE_VARIANTS)/coarse-case report
$(GLEEBLE_VARIANTS)/heat-alone.h5: $(RUNS)/gleeble-c45/sph.h5 $(TOP)/cases/gleeble-c45/sph.ini
	mkdir -p $(@D)
	$(BIN)/solidus-sph/solidus-sph -q --config $(TOP)/cases/gleeble-c45/sph.ini --material $(TOP)/cases/materials/c45.csv \
	  --input $(RUNS)/gleeble-c45/seed.h5 --flow off --output $@
$(GLEEBLE_VARIANTS)/sound-speed-10.h5: $(RUNS)/gleeble-c45/sph.h5 $(TOP)/cases/gleeble-c45/sph.ini
	mkdir -p $(@D)
	$(BIN)/solidus-sph/solidus-sph -q --config $(TOP)/cases/gleeble-c45/sph.ini --material $(TOP)/cases/materials/c45.csv \
	  --input $(RUNS)/gleeble-c45/seed.h5 --sound-speed 10 --output $@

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

# The sweeps' tables: as for heat.h5 above, the pipeline that makes the points decides what is
# out of date (FORCE), and passes its jobs on to make's job server (-j2).
contact-conduction: $(FIG)/contact_conduction_accuracy.png
$(FIG)/contact_conduction_accuracy.png: $(RUNS)/contact-conduction/sweep/table.csv $(STUDY_BASE) \
                                        $(addprefix $(TOP)/cases/contact-conduction/,sph.ini mesh.ini heat.ini) \
                                        $(addprefix $(STUDIES)/,contact_conduction.py material_table.py accuracy_chart.py study_options.py)
	$(STUDY).contact_conduction chart $< --case $(TOP)/cases/contact-conduction --figures $(FIG)
$(RUNS)/contact-conduction/sweep/table.csv: FORCE
	$(MAKE) -f $(TOP)/pipelines/contact-conduction.mk OUT=$(RUNS)/contact-conduction $(CONTACT_SWEEP) sweep

transient-cylinder: $(FIG)/fem_transient_cylinder_accuracy.png
$(FIG)/fem_transient_cylinder_accuracy.png: $(RUNS)/transient-cylinder/sweep/table.csv $(STUDY_BASE) \
                                            $(addprefix $(TOP)/cases/transient-cylinder/,mesh.ini heat.ini) \
                                            $(addprefix $(STUDIES)/,transient_cylinder.py material_table.py accuracy_chart.py study_options.py)
	$(STUDY).transient_cylinder chart $< --case $(TOP)/cases/transient-cylinder --figures $(FIG)
$(RUNS)/transient-cylinder/sweep/table.csv: FORCE
	$(MAKE) -f $(TOP)/pipelines/transient-cylinder.mk OUT=$(RUNS)/transient-cylinder $(CYLINDER_SWEEP) sweep

stability-map: $(FIG)/sph_stability_map.png
$(FIG)/sph_stability_map.png: $(RUNS)/hydrostatic-tank-2d/stability/table.csv $(STUDY_BASE) \
                              $(addprefix $(STUDIES)/,tank_stability.py study_options.py)
	$(STUDY).tank_stability chart $< --figures $(FIG)
$(RUNS)/hydrostatic-tank-2d/stability/table.csv: FORCE
	$(MAKE) -f $(TOP)/pipelines/hydrostatic-tank.mk OUT=$(RUNS)/hydrostatic-tank-2d $(TANK_SWEEP) stability


solidification-stability: $(FIG)/solidification_stability.png
$(FIG)/solidification_stability.png: $(RUNS)/solidification-box/stability/table.csv $(STUDY_BASE) \
                                     $(addprefix $(STUDIES)/,solidification_stability.py tank_stability.py material_table.py study_options.py)
	$(STUDY).solidification_stability chart $< --figures $(FIG)
$(RUNS)/solidification-box/stability/table.csv: FORCE
	$(MAKE) -f $(TOP)/pipelines/solidification-box.mk OUT=$(RUNS)/solidification-box $(SOLID_SWEEP) stability

frozen-solids: $(FIG)/frozen_solids.png
$(FIG)/frozen_solids.png: $(RUNS)/solidification-box/frozen/table.csv $(STUDY_BASE) $(STUDIES)/frozen_solids.py
	$(STUDY).frozen_solids $< --figures $(FIG)
$(RUNS)/solidification-box/frozen/table.csv: FORCE
	$(MAKE) -f $(TOP)/pipelines/solidification-box.mk OUT=$(RUNS)/solidification-box frozen

heat-stability: $(FIG)/heat_stability_map.png
$(FIG)/heat_stability_map.png: $(RUNS)/heat-stability/table.csv $(STUDY_BASE) $(STUDIES)/heat_stability_map.py
	$(STUDY).heat_stability_map chart $< --figures $(FIG)
$(RUNS)/heat-stability/table.csv: FORCE
	$(MAKE) -f $(TOP)/pipelines/heat-stability.mk OUT=$(RUNS)/heat-stability $(HEAT_SWEEP)

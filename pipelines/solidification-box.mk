# The closed box of freezing steel (cases/solidification-box): one SPH stage with flow, heat and
# solidification, its final volume against M/rho_s, and the stability map of solidification
# (solid viscosity against time step, per integrator; solidus_studies.solidification_stability,
# docs/verification/solidification-stability.md).
#
#   make -f pipelines/solidification-box.mk                # the case file's run and its check
#   make -f pipelines/solidification-box.mk resume-sph     # continue a stage that stopped
#   make -f pipelines/solidification-box.mk restart-from-sph
#   make -j2 -f pipelines/solidification-box.mk stability  # the map's runs and its table
#   make -j2 -f pipelines/solidification-box.mk frozen     # frozen solids as a model reduction
#
# The map's points, $(OUT)/stability/<integrator>-cfl<CFL>-nu<nu_s>.h5, are every solid
# viscosity of SOLID_NUS (m^2/s, in decimals: a point's name splits at "-"; "default" leaves
# --solid-viscosity at 0, the tool's h c0/(8 CFL)) with every CFL of SOLID_CFLS and every
# integrator of SOLID_INTEGRATORS, each run to the case's end time (0.1 s) with one thread; and
# at each of their solid viscosities (the defaults resolved) the freezing time's reference,
# reference-nu<nu_s>.h5, symplectic at SOLID_REF_CFL. A run the blow-up guard stops (exit 1,
# status "stopped: <criterion>") is a result here, kept; any other failure fails the point. Each
# run's wall time is kept beside it (<point>.h5.wall, written for stopped runs too: their cost
# is part of the map), its timing CSV (--timing, complete runs only) as <point>.h5.timing.csv,
# its verdict in <point>.row.csv. A solid viscosity above h c0/(8 CFL) costs steps in
# proportion: the viscous limit 0.125 h^2/nu binds (1.4e5 steps, about a minute, at 0.1 m^2/s).
THIS_MAKEFILE := $(abspath $(lastword $(MAKEFILE_LIST)))
include $(dir $(THIS_MAKEFILE))conventions.mk

CASE     ?= $(TOP)/cases/solidification-box
INI      ?= $(CASE)/box.ini
MATERIAL ?= $(CASE)/shrinking-alloy.csv
OUT      ?= $(TOP)/runs/solidification-box
SPH_ARGS ?= --material $(MATERIAL) --threads 1
# sph-scene.mk's resolution sweep, at this case's scale
DPS ?= 0.001 0.0005 0.00025

include $(dir $(THIS_MAKEFILE))sph-scene.mk
# The stage's material is one of its parameters.
$(OUT)/sph.h5: $(MATERIAL)

SOLID_STUDY := $(STUDY_BASE) $(addprefix $(STUDIES)/,solidification_stability.py tank_stability.py material_table.py study_options.py)
# The verdict's bound on the final volume against M/rho_s, and on the temperatures' excursion
# outside [wall, initial] (the maximum principle of conduction).
VOLUME_BOUND ?= 0.01
TEMPERATURE_TOLERANCE ?= 0.1

.PHONY: check stability frozen
all: check
check: $(OUT)/check.csv
	@column -s, -t < $<
$(OUT)/check.csv: $(OUT)/sph.h5 $(SOLID_STUDY)
	$(STUDY).solidification_stability point $< --material $(MATERIAL) --bound $(VOLUME_BOUND) \
	  --temperature-tolerance $(TEMPERATURE_TOLERANCE) --row $@

SOLID_NUS         ?= 0.0001 0.001 0.003 0.01 0.03 0.1 default
SOLID_CFLS        ?= 0.1 0.2 0.4
SOLID_INTEGRATORS ?= verlet symplectic
# The freezing time's convergence reference: at each point's solid viscosity, the symplectic
# integrator at this CFL (the same scene, dp and model: a reference in the time step only),
# $(OUT)/stability/reference-nu<nu_s>.h5; the bound on a point's freezing time against it.
SOLID_REF_CFL     ?= 0.05
TIME_BOUND        ?= 0.02
SOLID_POINTS := $(foreach i,$(SOLID_INTEGRATORS),$(foreach c,$(SOLID_CFLS),$(foreach n,$(SOLID_NUS),$(i)-cfl$(c)-nu$(n))))
# A point's settings from its name: $(call setting,cfl|nu,STEM); its integrator is the first word.
setting = $(patsubst $(1)%,%,$(filter $(1)%,$(subst -, ,$(2))))
# The default solid viscosity h c0/(8 CFL) at CFL $(1), from the case file (exact in 10 digits:
# 0.0140625 at CFL 0.1), and a point's solid viscosity, the default's resolved.
default_nu = $(shell awk -v c=$(1) -F' *= *' '$$1 == "dp" { dp = $$2 } $$1 == "h-factor" { hf = $$2 } \
               $$1 == "sound-speed" { c0 = $$2 } END { printf "%.10g", dp * hf * c0 / (8 * c) }' $(INI))
point_nu = $(if $(filter default,$(call setting,nu,$(1))),$(call default_nu,$(call setting,cfl,$(1))),$(call setting,nu,$(1)))
SOLID_REF_NUS := $(sort $(foreach p,$(SOLID_POINTS),$(call point_nu,$(p))))
SOLID_REFS := $(foreach n,$(SOLID_REF_NUS),reference-nu$(n))

# $(call solid-run,OUTPUT,INTEGRATOR,CFL,NU[,OPTIONS]): one run of the map (OPTIONS: more of the
# tool's options); a guard stop is a result. Any
# other failure removes the checkpoint the tool committed: make keeps it after an interrupt
# (.SECONDARY), and the next make would take the interrupted run for a point.
define solid-run
@rm -f $(1).wall $(1).timing.csv
@echo '$(SPH) --config $(INI) $(SPH_ARGS) --quiet --integrator $(2) --cfl $(3) --solid-viscosity $(4) $(5) --output $(1)'
@start=$$(date +%s.%N); trap : INT TERM HUP; \
nice -n 10 $(SPH) --config $(INI) $(SPH_ARGS) --quiet --integrator $(2) --cfl $(3) --solid-viscosity $(4) $(5) \
  --timing $(1).timing.csv --output $(1) \
  || { status=$$?; if [ $$status -eq 1 ] && $(INFO) $(1) 2> /dev/null | grep -q '^  status: *stopped: ' && \
         ! $(INFO) $(1) | grep -q 'status: *stopped: interrupted'; then \
         echo "($(1): stopped by the blow-up guard, a point of the map)"; \
       else rm -f $(1) $(1).xmf; exit $$status; fi; }; \
end=$$(date +%s.%N); awk -v a="$$start" -v b="$$end" 'BEGIN { printf "%.3f\n", b - a }' > $(1).wall
endef

$(OUT)/stability:
	mkdir -p $@
$(OUT)/stability/reference-nu%.h5: $(INI) $(MATERIAL) $(SPH) $(INFO) | $(OUT)/stability
	$(call solid-run,$@,symplectic,$(SOLID_REF_CFL),$*)
$(OUT)/stability/%.h5: $(INI) $(MATERIAL) $(SPH) $(INFO) | $(OUT)/stability
	$(call solid-run,$@,$(firstword $(subst -, ,$*)),$(call setting,cfl,$*),$(patsubst default,0,$(call setting,nu,$*)))
# Each point's row is judged against the reference at its solid viscosity.
$(foreach p,$(SOLID_POINTS),$(eval $(OUT)/stability/$(p).row.csv: $(OUT)/stability/reference-nu$(call point_nu,$(p)).h5))
$(OUT)/stability/%.row.csv: $(OUT)/stability/%.h5 $(SOLID_STUDY)
	$(STUDY).solidification_stability point $< --material $(MATERIAL) --bound $(VOLUME_BOUND) \
	  --temperature-tolerance $(TEMPERATURE_TOLERANCE) --wall $<.wall --timing $<.timing.csv \
	  $(if $(filter $(OUT)/stability/reference-%,$(filter-out $<,$^)),--reference $(filter $(OUT)/stability/reference-%,$(filter-out $<,$^)) --time-bound $(TIME_BOUND)) \
	  --row $@
$(eval $(call point-list,$(OUT)/stability/points.txt,$(SOLID_POINTS) $(SOLID_REFS) ref-cfl$(SOLID_REF_CFL)))
$(OUT)/stability/table.csv: $(foreach p,$(SOLID_POINTS) $(SOLID_REFS),$(OUT)/stability/$(p).row.csv) $(OUT)/stability/points.txt
	$(call merge-csv,$@,$(filter %.row.csv,$^))

stability: $(OUT)/stability/table.csv
	@column -s, -t < $<

# Frozen solids as a model reduction (solidus_studies.frozen_solids,
# docs/verification/solidification-stability.md#frozen-solids): the case at the tool's defaults
# (symplectic, CFL FROZEN_CFL) with particles rigid from the solid fraction of FROZEN_FRACTIONS,
# at each solid viscosity of FROZEN_NUS ("default": h c0/(8 CFL)); each point,
# $(OUT)/frozen/rigid<f>-nu<nu_s>.h5, is judged against the full model (rigid only when fully
# solid, f = 1) at its solid viscosity, with the map's bounds.
FROZEN_FRACTIONS ?= 0.5 0.7 0.9 1
FROZEN_NUS       ?= 0.001 default 0.03
FROZEN_CFL       ?= 0.2
FROZEN_POINTS := $(foreach n,$(FROZEN_NUS),$(foreach f,$(FROZEN_FRACTIONS),rigid$(f)-nu$(n)))
$(OUT)/frozen:
	mkdir -p $@
$(OUT)/frozen/%.h5: $(INI) $(MATERIAL) $(SPH) $(INFO) | $(OUT)/frozen
	$(call solid-run,$@,symplectic,$(FROZEN_CFL),$(patsubst default,0,$(call setting,nu,$*)),--rigid-solid-fraction $(call setting,rigid,$*))
$(foreach p,$(FROZEN_POINTS),$(eval $(OUT)/frozen/$(p).row.csv: $(OUT)/frozen/rigid1-nu$(call setting,nu,$(p)).h5))
$(OUT)/frozen/%.row.csv: $(OUT)/frozen/%.h5 $(SOLID_STUDY)
	$(STUDY).solidification_stability point $< --material $(MATERIAL) --bound $(VOLUME_BOUND) \
	  --temperature-tolerance $(TEMPERATURE_TOLERANCE) --wall $<.wall --timing $<.timing.csv \
	  $(if $(filter-out $<,$(filter $(OUT)/frozen/rigid1-%,$^)),--reference $(filter-out $<,$(filter $(OUT)/frozen/rigid1-%,$^)) --time-bound $(TIME_BOUND)) \
	  --row $@
$(eval $(call point-list,$(OUT)/frozen/points.txt,$(FROZEN_POINTS) cfl$(FROZEN_CFL)))
$(OUT)/frozen/table.csv: $(foreach p,$(FROZEN_POINTS),$(OUT)/frozen/$(p).row.csv) $(OUT)/frozen/points.txt
	$(call merge-csv,$@,$(filter %.row.csv,$^))

frozen: $(OUT)/frozen/table.csv
	@column -s, -t < $<

# The hydrostatic tank (cases/hydrostatic-tank): one SPH stage, its mid-depth pressure against
# rho g d, and the stability map of the flow (each point a run: stable, inaccurate, or stopped
# by the blow-up guard; solidus_studies.tank_stability).
#
#   make -f pipelines/hydrostatic-tank.mk               # the 2D case, its summary and pressure check
#   make -f pipelines/hydrostatic-tank.mk DIM=3         # the 3D case (2 min 20 s on 2 cores)
#   make -f pipelines/hydrostatic-tank.mk resume-sph    # continue a stage that stopped
#   make -f pipelines/hydrostatic-tank.mk restart-from-sph
#   make -j2 -f pipelines/hydrostatic-tank.mk stability # the map's runs and its table (2D)
#   make -j2 -f pipelines/hydrostatic-tank.mk sweep-resolution sweep-cfl
#
# The map's points, $(OUT)/stability/dp<dp>-h<h/dp>-cfl<CFL>[-symplectic].h5, are every CFL of
# STAB_CFLS at every h/dp of STAB_HS (at dp STAB_DP) and at every dp of STAB_DPS (at h/dp
# STAB_H) with the default Verlet integrator, and every CFL of STAB_SYMPLECTIC_CFLS with the
# symplectic one (at STAB_DP, STAB_H), each run to STAB_END with one thread. A run the blow-up guard stops (exit 1, status "stopped:
# <criterion>") is a result here, kept; any other failure fails the point.
THIS_MAKEFILE := $(abspath $(lastword $(MAKEFILE_LIST)))
include $(dir $(THIS_MAKEFILE))conventions.mk

DIM ?= 2
INI ?= $(TOP)/cases/hydrostatic-tank/hydrostatic-tank-$(DIM)d.ini
OUT ?= $(TOP)/runs/hydrostatic-tank-$(DIM)d

include $(dir $(THIS_MAKEFILE))sph-scene.mk

TANK_STUDY := $(STUDY_BASE) $(addprefix $(STUDIES)/,tank_stability.py study_options.py)
# The verdict's bound on the mid-depth pressure (the 2 % of docs/verification/sph-hydrostatic-tank.md).
PRESSURE_BOUND ?= 0.02

.PHONY: pressure stability
all: pressure
pressure: $(OUT)/pressure.csv
	@cat $<
$(OUT)/pressure.csv: $(OUT)/sph.h5 $(TANK_STUDY)
	$(STUDY).tank_stability point $< --bound $(PRESSURE_BOUND) --row $@

STAB_DP   ?= 0.01
STAB_HS   ?= 1.0 1.3 1.6 2.0
STAB_H    ?= 1.3
STAB_DPS  ?= 0.02 0.01 0.0067
STAB_CFLS ?= 0.1 0.2 0.3 0.4 0.8 1.6 3.2
STAB_END  ?= 1.5
# The symplectic integrator (two force evaluations a step) at dp STAB_DP, h/dp STAB_H.
STAB_SYMPLECTIC_CFLS ?= 0.2 0.4 0.6 0.8 1.2 1.6
STAB_POINTS := $(sort $(foreach c,$(STAB_CFLS),$(foreach h,$(STAB_HS),dp$(STAB_DP)-h$(h)-cfl$(c)) \
                                               $(foreach d,$(STAB_DPS),dp$(d)-h$(STAB_H)-cfl$(c))) \
                      $(foreach c,$(STAB_SYMPLECTIC_CFLS),dp$(STAB_DP)-h$(STAB_H)-cfl$(c)-symplectic))
# A point's settings from its name: $(call setting,dp|h|cfl,STEM).
setting = $(patsubst $(1)%,%,$(filter $(1)%,$(subst -, ,$(2))))

$(OUT)/stability:
	mkdir -p $@
$(OUT)/stability/%.h5: $(INI) $(SPH) $(INFO) | $(OUT)/stability
	$(SPH) --config $(INI) $(SWEEP_ARGS) --end-time $(STAB_END) --snapshot-interval 0.05 \
	  --dp $(call setting,dp,$*) --h-factor $(call setting,h,$*) --cfl $(call setting,cfl,$*) \
	  --integrator $(if $(filter symplectic,$(subst -, ,$*)),symplectic,verlet) --output $@ \
	  || { status=$$?; [ $$status -eq 1 ] && $(INFO) $@ | grep -q '^  status: *stopped: ' && \
	       ! $(INFO) $@ | grep -q 'status: *stopped: interrupted' || exit $$status; \
	       echo "($@: stopped by the blow-up guard, a point of the map)"; }
$(OUT)/stability/%.row.csv: $(OUT)/stability/%.h5 $(TANK_STUDY)
	$(STUDY).tank_stability point $< --bound $(PRESSURE_BOUND) --row $@
$(eval $(call point-list,$(OUT)/stability/points.txt,$(STAB_POINTS)))
$(OUT)/stability/table.csv: $(foreach p,$(STAB_POINTS),$(OUT)/stability/$(p).row.csv) $(OUT)/stability/points.txt
	$(call merge-csv,$@,$(filter %.row.csv,$^))

stability: $(OUT)/stability/table.csv
	@column -s, -t < $<

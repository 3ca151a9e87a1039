# The Gleeble 3800 remelting of C45 (the seed's second scene), stage by stage.
#
#   make -f pipelines/gleeble-c45.mk            # everything that is missing or out of date
#   make -f pipelines/gleeble-c45.mk heat       # up to the heating stage
#   make -f pipelines/gleeble-c45.mk restart-from-heat
#   make -f pipelines/gleeble-c45.mk resume-heat   # continue a heat stage that stopped
#
# Each stage's output is a real file target whose prerequisites are the previous stage's
# output, the tool binary and the stage's own parameters (cases/gleeble-c45/<stage>.ini), so
# editing one stage's parameters re-runs that stage and what follows, nothing before it.
# Today the chain is mesh -> heat -> seed; SPH solidification and pore extraction of this scene
# join it with the hybrid FE-SPH stage (see docs/).
#
# This file's own name, taken before any include: MAKEFILE_LIST grows with every include, so
# $(lastword $(MAKEFILE_LIST)) in a recipe (expanded when it runs) names conventions.mk.
THIS_MAKEFILE := $(abspath $(lastword $(MAKEFILE_LIST)))
include $(dir $(THIS_MAKEFILE))conventions.mk

CASE := $(TOP)/cases/gleeble-c45
OUT  ?= $(TOP)/runs/gleeble-c45
MATERIAL := $(TOP)/cases/materials/c45.csv

MESH := $(BIN)/solidus-mesh/solidus-mesh
HEAT := $(BIN)/solidus-heat/solidus-heat
SEED := $(BIN)/solidus-seed/solidus-seed
INFO := $(BIN)/solidus-info/solidus-info

.PHONY: all mesh heat seed summary clean restart-from-mesh restart-from-heat restart-from-seed resume-heat
all: summary

mesh: $(OUT)/mesh.h5
heat: $(OUT)/heat.h5
seed: $(OUT)/seed.h5

$(OUT):
	mkdir -p $@

$(OUT)/mesh.h5: $(CASE)/mesh.ini $(MESH) | $(OUT)
	$(MESH) --config $(CASE)/mesh.ini --output $@

# A heat stage that was killed left heat.h5.partial: this continues it (run-resumable-stage).
$(OUT)/heat.h5: $(OUT)/mesh.h5 $(CASE)/heat.ini $(MATERIAL) $(HEAT)
	$(call run-resumable-stage,$@,$(HEAT) --config $(CASE)/heat.ini --material $(MATERIAL) --input $< --output $@)

$(OUT)/seed.h5: $(OUT)/heat.h5 $(CASE)/seed.ini $(MATERIAL) $(SEED)
	$(SEED) --config $(CASE)/seed.ini --material $(MATERIAL) --input $< --output $@

$(OUT)/summary.txt: $(OUT)/seed.h5 $(INFO)
	$(INFO) $(OUT)/mesh.h5 $(OUT)/heat.h5 $(OUT)/seed.h5 > $@.tmp && mv $@.tmp $@

summary: $(OUT)/summary.txt
	@cat $<

# A heat stage that stopped (a step that did not converge, Ctrl-C, SIGTERM) is kept as
# heat.h5.stopped (conventions.mk, run-stage); this continues it, or a heat.h5.partial that a
# killed run left if that is newer, from its last state into heat.h5 (then `make` goes on).
# Plain `make` instead runs a stopped stage again from the start (and continues a .partial).
resume-heat:
	$(call run-resumable-stage,$(OUT)/heat.h5,$(HEAT) --config $(CASE)/heat.ini --material $(MATERIAL) \
	  --input $(OUT)/mesh.h5 --output $(OUT)/heat.h5,$(OUT)/heat.h5.stopped)
	rm -f $(OUT)/heat.h5.stopped

# restart-from-<stage> deletes that stage's output and every later one, then makes all.
# Deleting the stage's own file alone would do nothing: under .SECONDARY (conventions.mk) make
# does not remake a missing intermediate file while what was made from it is still newer than
# its other prerequisites. The rm stays on a line of its own: make runs a recipe line that
# mentions $(MAKE) even under `make -n`, so `rm ... && $(MAKE) ...` would delete on a dry run.
restart-from-mesh:
	rm -f $(OUT)/mesh.h5* $(OUT)/heat.h5* $(OUT)/seed.h5* $(OUT)/summary.txt
	$(MAKE) -f $(THIS_MAKEFILE) all
restart-from-heat:
	rm -f $(OUT)/heat.h5* $(OUT)/seed.h5* $(OUT)/summary.txt
	$(MAKE) -f $(THIS_MAKEFILE) all
restart-from-seed:
	rm -f $(OUT)/seed.h5* $(OUT)/summary.txt
	$(MAKE) -f $(THIS_MAKEFILE) all

clean:
	rm -rf $(OUT)

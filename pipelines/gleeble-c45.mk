# The Gleeble 3800 remelting of C45 (the seed's second scene), stage by stage.
#
#   make -f pipelines/gleeble-c45.mk            # everything that is missing or out of date
#   make -f pipelines/gleeble-c45.mk heat       # up to the heating stage
#   make -f pipelines/gleeble-c45.mk restart-from-heat
#   make -f pipelines/gleeble-c45.mk resume-heat   # continue a heat stage that stopped
#
#   make -f pipelines/gleeble-c45.mk resume-sph    # continue a hybrid stage that stopped
#
#   make -f pipelines/gleeble-c45.mk refined       # the whole scene on a Gmsh mesh refined in the
#                                                  # core (cases/gleeble-c45/refined.geo; needs gmsh,
#                                                  # pipelines/setup-debian.sh --gmsh), in runs/gleeble-c45-refined/
#   make -f pipelines/gleeble-c45.mk MESH_GEO=FILE.geo OUT=DIR   # the same on any Gmsh geometry
#
# Each stage's output is a real file target whose prerequisites are the previous stage's
# output, the tool binary and the stage's own parameters (cases/gleeble-c45/<stage>.ini), so
# editing one stage's parameters re-runs that stage and what follows, nothing before it.
# The chain: mesh -> heat -> seed -> sph (hybrid FE + SPH solidification, the current off)
# -> pores, then report.txt: our figures beside the seed's and the experiment's.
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
SPH  := $(BIN)/solidus-sph/solidus-sph
PORES := $(BIN)/solidus-pores/solidus-pores
INFO := $(BIN)/solidus-info/solidus-info

.PHONY: all mesh heat seed sph pores report summary clean restart-from-mesh restart-from-heat \
        restart-from-seed restart-from-sph restart-from-pores resume-heat resume-sph refined
all: summary report

mesh: $(OUT)/mesh.h5
heat: $(OUT)/heat.h5
seed: $(OUT)/seed.h5
sph: $(OUT)/sph.h5
pores: $(OUT)/pores.h5
report: $(OUT)/report.txt

$(OUT):
	mkdir -p $@

# The mesh: solidus-mesh's cylinder of mesh.ini, or (MESH_GEO) a Gmsh geometry meshed by gmsh and
# imported. gmsh runs without address-space randomisation (setarch -R): its 3D mesher orders
# elements by their addresses, so that otherwise one .geo gives a slightly different mesh each
# run (the same command in the same environment then gives the same file; another output path
# still gives another mesh).
MESH_GEO ?=
GMSH ?= gmsh
GMSH_ARGS ?=
ifeq ($(MESH_GEO),)
$(OUT)/mesh.h5: $(CASE)/mesh.ini $(MESH) | $(OUT)
	$(MESH) --config $(CASE)/mesh.ini --output $@
else
$(OUT)/mesh.msh: $(MESH_GEO) $(if $(GMSH_ARGS),$(CASE)/mesh.ini) | $(OUT)
	@command -v $(GMSH) >/dev/null || { echo "$@: needs gmsh (bash pipelines/setup-debian.sh --gmsh)" >&2; exit 2; }
	setarch $$(uname -m) -R $(GMSH) -3 -nt 1 -format msh41 $(GMSH_ARGS) $< -o $@.tmp > $@.log && mv $@.tmp $@
$(OUT)/mesh.h5: $(OUT)/mesh.msh $(MESH)
	$(MESH) --shape gmsh --gmsh $< --output $@
endif

# refined.geo's specimen and grips are taken from mesh.ini (the .geo's own defaults are the same),
# so that both meshes stay meshes of one specimen.
MESH_INI_AS_GEO = $(shell awk -F= '{sub(/\#.*/, ""); gsub(/[ \t"]/, "")} NF == 2 {v[$$1] = $$2} END {printf "-setnumber R %.15g \
  -setnumber L %.15g -setnumber grip_low_end %.15g -setnumber grip_high_start %.15g", v["diameter"] / 2, v["length"], \
  v["grip-low-start"] + v["grip-low-length"], v["grip-high-start"]}' $(CASE)/mesh.ini)
refined:
	$(MAKE) -f $(THIS_MAKEFILE) MESH_GEO=$(CASE)/refined.geo GMSH_ARGS='$(MESH_INI_AS_GEO)' \
	  OUT=$(TOP)/runs/gleeble-c45-refined all

# A heat stage that was killed left heat.h5.partial: this continues it (run-resumable-stage).
$(OUT)/heat.h5: $(OUT)/mesh.h5 $(CASE)/heat.ini $(MATERIAL) $(HEAT)
	$(call run-resumable-stage,$@,$(HEAT) --config $(CASE)/heat.ini --material $(MATERIAL) --input $< --output $@)

$(OUT)/seed.h5: $(OUT)/heat.h5 $(CASE)/seed.ini $(MATERIAL) $(SEED)
	$(SEED) --config $(CASE)/seed.ini --material $(MATERIAL) --input $< --output $@

# The hybrid stage: the seed checkpoint has the mesh, so solidus-sph solves the FE solid around
# the particles. A killed run left sph.h5.partial: this continues it.
$(OUT)/sph.h5: $(OUT)/seed.h5 $(CASE)/sph.ini $(MATERIAL) $(SPH)
	$(call run-resumable-stage,$@,$(SPH) --config $(CASE)/sph.ini --material $(MATERIAL) --input $< --output $@)

# The pores of the last (solidified) snapshot: pores.vdb (OpenVDB grids), pores.csv, pores.h5.
$(OUT)/pores.h5: $(OUT)/sph.h5 $(CASE)/pores.ini $(MATERIAL) $(PORES)
	$(PORES) --config $(CASE)/pores.ini --material $(MATERIAL) --input $< --output $(OUT)/pores.vdb \
	  --table $(OUT)/pores.csv --summary $@

$(OUT)/report.txt: $(OUT)/heat.h5 $(OUT)/sph.h5 $(OUT)/pores.h5 $(STUDY_BASE) $(STUDIES)/gleeble_hybrid_report.py
	$(STUDY).gleeble_hybrid_report --heat $(OUT)/heat.h5 --sph $(OUT)/sph.h5 --pores $(OUT)/pores.h5 > $@.tmp && mv $@.tmp $@

report: $(OUT)/report.txt
	@cat $<

$(OUT)/summary.txt: $(OUT)/pores.h5 $(INFO)
	$(INFO) $(OUT)/mesh.h5 $(OUT)/heat.h5 $(OUT)/seed.h5 $(OUT)/sph.h5 $(OUT)/pores.h5 > $@.tmp && mv $@.tmp $@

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

resume-sph:
	$(call run-resumable-stage,$(OUT)/sph.h5,$(SPH) --config $(CASE)/sph.ini --material $(MATERIAL) \
	  --input $(OUT)/seed.h5 --output $(OUT)/sph.h5,$(OUT)/sph.h5.stopped)
	rm -f $(OUT)/sph.h5.stopped

# restart-from-<stage> deletes that stage's output and every later one, then makes all.
# Deleting the stage's own file alone would do nothing: under .SECONDARY (conventions.mk) make
# does not remake a missing intermediate file while what was made from it is still newer than
# its other prerequisites. The rm stays on a line of its own: make runs a recipe line that
# mentions $(MAKE) even under `make -n`, so `rm ... && $(MAKE) ...` would delete on a dry run.
LATER_THAN_SEED := $(OUT)/sph.h5* $(OUT)/pores.* $(OUT)/report.txt $(OUT)/summary.txt
restart-from-mesh:
	rm -f $(OUT)/mesh.h5* $(OUT)/mesh.msh* $(OUT)/heat.h5* $(OUT)/seed.h5* $(LATER_THAN_SEED)
	$(MAKE) -f $(THIS_MAKEFILE) all
restart-from-heat:
	rm -f $(OUT)/heat.h5* $(OUT)/seed.h5* $(LATER_THAN_SEED)
	$(MAKE) -f $(THIS_MAKEFILE) all
restart-from-seed:
	rm -f $(OUT)/seed.h5* $(LATER_THAN_SEED)
	$(MAKE) -f $(THIS_MAKEFILE) all
restart-from-sph:
	rm -f $(LATER_THAN_SEED)
	$(MAKE) -f $(THIS_MAKEFILE) all
restart-from-pores:
	rm -f $(OUT)/pores.* $(OUT)/report.txt $(OUT)/summary.txt
	$(MAKE) -f $(THIS_MAKEFILE) all

clean:
	rm -rf $(OUT)

# Heat conduction between two liquid C45 blocks in contact (cases/contact-conduction), by SPH
# (the two blocks) and by FEM (the hot block against a face held at the mean temperature), each
# against its closed-form solution (solidus_studies.contact_conduction), and the sweeps behind
# the accuracy-against-cost chart (make -f pipelines/charts.mk contact-conduction).
#
#   make -f pipelines/contact-conduction.mk          # the case files' runs and their errors
#   make -f pipelines/contact-conduction.mk heat     # up to the FEM heat stage
#   make -f pipelines/contact-conduction.mk restart-from-mesh | restart-from-heat | restart-from-sph
#   make -f pipelines/contact-conduction.mk resume-heat | resume-sph   # continue a stage that stopped
#   make -j2 -f pipelines/contact-conduction.mk sweep  # every point of both sweeps, then their table
#
# Each stage's output is a real file target whose prerequisites are its input, its tool and its
# own parameters (mesh.ini, heat.ini, sph.ini and the material), so editing one re-runs that
# stage and what follows, nothing before it. Each run's wall time is kept beside it (.wall,
# pipelines/timed.sh) and its error against the reference in <run>.row.csv.
# The sweeps: SPH at every dp of SPH_DPS with every --thermal-dt-factor of SPH_CS; FEM at every
# element size of FEM_SIZES with every --dt of FEM_DTS; each point a file under $(OUT)/sweep/,
# one thread each, so `make -j2` runs two at a time and an interrupted sweep continues.
THIS_MAKEFILE := $(abspath $(lastword $(MAKEFILE_LIST)))
include $(dir $(THIS_MAKEFILE))conventions.mk

CASE ?= $(TOP)/cases/contact-conduction
OUT  ?= $(TOP)/runs/contact-conduction
MATERIAL := $(TOP)/cases/materials/c45.csv

MESH := $(BIN)/solidus-mesh/solidus-mesh
HEAT := $(BIN)/solidus-heat/solidus-heat
SPH  := $(BIN)/solidus-sph/solidus-sph
CONTACT_STUDY := $(STUDY_BASE) $(addprefix $(STUDIES)/,contact_conduction.py material_table.py)

SPH_DPS   ?= 0.001 0.0005 0.00025 0.000125
SPH_CS    ?= 0.05 0.1 0.2 0.4
FEM_SIZES ?= 0.002 0.001 0.0005 0.00025
FEM_DTS   ?= 0.2 0.1 0.05 0.025
SPH_POINTS := $(foreach d,$(SPH_DPS),$(foreach c,$(SPH_CS),sph-dp$(d)-C$(c)))
FEM_POINTS := $(foreach e,$(FEM_SIZES),$(foreach t,$(FEM_DTS),fem-e$(e)-dt$(t)))
# A point's settings from its name: $(call setting,dp|C|e|dt,STEM-WITHOUT-METHOD).
setting = $(patsubst $(1)%,%,$(filter $(1)%,$(subst -, ,$(2))))

.PHONY: all mesh heat sph errors sweep clean resume-heat resume-sph \
        restart-from-mesh restart-from-heat restart-from-sph
all: errors
mesh: $(OUT)/mesh.h5
heat: $(OUT)/heat.h5
sph: $(OUT)/sph.h5

$(OUT) $(OUT)/sweep:
	mkdir -p $@

# The case files' runs, stage by stage.
$(OUT)/mesh.h5: $(CASE)/mesh.ini $(MESH) | $(OUT)
	$(MESH) --quiet --config $(CASE)/mesh.ini --output $@
$(OUT)/heat.h5: $(OUT)/mesh.h5 $(CASE)/heat.ini $(MATERIAL) $(HEAT)
	$(call run-stage,$@,$(TIMED) $@.wall $(HEAT) --quiet --config $(CASE)/heat.ini --material $(MATERIAL) --input $< --output $@)
$(OUT)/sph.h5: $(CASE)/sph.ini $(MATERIAL) $(SPH) | $(OUT)
	$(call run-stage,$@,$(TIMED) $@.wall $(SPH) --quiet --config $(CASE)/sph.ini --material $(MATERIAL) --threads 1 --output $@)

# A run's error against its reference, its cost and settings (one row).
$(OUT)/%.row.csv: $(OUT)/%.h5 $(MATERIAL) $(CONTACT_STUDY)
	$(STUDY).contact_conduction point $< --material $(MATERIAL) --wall $<.wall --row $@

$(OUT)/errors.csv: $(OUT)/heat.row.csv $(OUT)/sph.row.csv
	$(call merge-csv,$@,$^)
errors: $(OUT)/errors.csv
	@column -s, -t < $<

# A stopped stage is kept as <stage>.h5.stopped (conventions.mk, run-stage); these continue it
# (its .wall then counts the resumed part only).
resume-heat:
	@test -f $(OUT)/heat.h5.stopped || { echo "resume-heat: no stopped heat stage to continue ($(OUT)/heat.h5.stopped)" >&2; exit 2; }
	$(call run-stage,$(OUT)/heat.h5,$(TIMED) $(OUT)/heat.h5.wall $(HEAT) --quiet --config $(CASE)/heat.ini \
	  --material $(MATERIAL) --input $(OUT)/mesh.h5 --resume $(OUT)/heat.h5.stopped --output $(OUT)/heat.h5)
	rm -f $(OUT)/heat.h5.stopped
resume-sph:
	@test -f $(OUT)/sph.h5.stopped || { echo "resume-sph: no stopped SPH stage to continue ($(OUT)/sph.h5.stopped)" >&2; exit 2; }
	$(call run-stage,$(OUT)/sph.h5,$(TIMED) $(OUT)/sph.h5.wall $(SPH) --quiet --config $(CASE)/sph.ini \
	  --material $(MATERIAL) --threads 1 --resume $(OUT)/sph.h5.stopped --output $(OUT)/sph.h5)
	rm -f $(OUT)/sph.h5.stopped

# restart-from-<stage> deletes that stage's output and every later one, then makes all (the rm
# on its own line: a recipe line that mentions $(MAKE) runs even under `make -n`).
restart-from-mesh:
	rm -f $(OUT)/mesh.h5* $(OUT)/heat.h5* $(OUT)/heat.row.csv $(OUT)/errors.csv
	$(MAKE) -f $(THIS_MAKEFILE) all
restart-from-heat:
	rm -f $(OUT)/heat.h5* $(OUT)/heat.row.csv $(OUT)/errors.csv
	$(MAKE) -f $(THIS_MAKEFILE) all
restart-from-sph:
	rm -f $(OUT)/sph.h5* $(OUT)/sph.row.csv $(OUT)/errors.csv
	$(MAKE) -f $(THIS_MAKEFILE) all

# The sweeps' points. A point's .wall is written when its run succeeds.
$(OUT)/sweep/mesh-e%.h5: $(CASE)/mesh.ini $(MESH) | $(OUT)/sweep
	$(MESH) --quiet --config $(CASE)/mesh.ini --element-size $* --output $@
.SECONDEXPANSION:
$(OUT)/sweep/fem-%.h5: $$(OUT)/sweep/mesh-e$$(call setting,e,$$*).h5 $(CASE)/heat.ini $(MATERIAL) $(HEAT)
	$(TIMED) $@.wall $(HEAT) --quiet --config $(CASE)/heat.ini --material $(MATERIAL) --input $< \
	  --dt $(call setting,dt,$*) --output $@
$(OUT)/sweep/sph-%.h5: $(CASE)/sph.ini $(MATERIAL) $(SPH) | $(OUT)/sweep
	$(TIMED) $@.wall $(SPH) --quiet --config $(CASE)/sph.ini --material $(MATERIAL) --threads 1 \
	  --dp $(call setting,dp,$*) --thermal-dt-factor $(call setting,C,$*) --output $@

$(eval $(call point-list,$(OUT)/sweep/points.txt,$(SPH_POINTS) $(FEM_POINTS)))
$(OUT)/sweep/table.csv: $(foreach p,$(SPH_POINTS) $(FEM_POINTS),$(OUT)/sweep/$(p).row.csv) $(OUT)/sweep/points.txt
	$(call merge-csv,$@,$(filter %.row.csv,$^))
sweep: $(OUT)/sweep/table.csv

clean:
	rm -rf $(OUT)

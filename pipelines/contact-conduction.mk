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
# The sweeps: SPH at every dp of SPH_DPS with every --thermal-dt-factor of SPH_CS (and with
# --h-factor SPH_HS at 0.1); FEM at every
# element size of FEM_SIZES with every --dt of FEM_DTS; each point a file under $(OUT)/sweep/,
# one thread each, so `make -j2` runs two at a time and an interrupted sweep continues.
THIS_MAKEFILE := $(abspath $(lastword $(MAKEFILE_LIST)))
include $(dir $(THIS_MAKEFILE))conventions.mk

CASE ?= $(TOP)/cases/contact-conduction
OUT  ?= $(TOP)/runs/contact-conduction
MATERIAL := $(TOP)/cases/materials/c45.csv

.PHONY: all
all: errors
SPH  := $(BIN)/solidus-sph/solidus-sph
INFO := $(BIN)/solidus-info/solidus-info
ROW_STUDY := contact_conduction
ROW_DEPS  := $(STUDY_BASE) $(addprefix $(STUDIES)/,contact_conduction.py material_table.py accuracy_chart.py study_options.py)
include $(dir $(THIS_MAKEFILE))fem-stages.mk

SPH_DPS   ?= 0.001 0.0005 0.00025 0.000125
SPH_CS    ?= 0.05 0.1 0.2 0.4
FEM_SIZES ?= 0.002 0.001 0.0005 0.00025
FEM_DTS   ?= 0.2 0.1 0.05 0.025
# and at C = 0.1 with every h/dp of SPH_HS beside the case file's 1.3 (above 1.6 the kernel of
# the mid-height rows would reach the free edges at dp = 1 mm)
SPH_HS    ?= 1.6
SPH_POINTS := $(foreach d,$(SPH_DPS),$(foreach c,$(SPH_CS),sph-dp$(d)-C$(c)) $(foreach h,$(SPH_HS),sph-dp$(d)-C0.1-h$(h)))
FEM_POINTS := $(foreach e,$(FEM_SIZES),$(foreach t,$(FEM_DTS),fem-e$(e)-dt$(t)))

.PHONY: sph errors sweep clean resume-sph restart-from-mesh restart-from-heat restart-from-sph
sph: $(OUT)/sph.h5

# The case files' runs, stage by stage (mesh and heat: fem-stages.mk).
$(OUT)/sph.h5: $(CASE)/sph.ini $(MATERIAL) $(SPH) | $(OUT)
	$(call run-stage,$@,$(TIMED) $@.wall $(SPH) --quiet --config $(CASE)/sph.ini --material $(MATERIAL) --threads 1 --output $@)

$(OUT)/errors.csv: $(OUT)/heat.row.csv $(OUT)/sph.row.csv
	$(call merge-csv,$@,$^)
errors: $(OUT)/errors.csv
	@column -s, -t < $<

# A stopped SPH stage is kept as sph.h5.stopped (conventions.mk, run-stage); this continues it
# (its .wall then counts the resumed part only; resume-heat: fem-stages.mk).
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

# The sweeps' SPH points (the FEM ones: fem-stages.mk). A point's .wall is written when its run
# succeeds or the blow-up guard stops it (a temperature runaway at a thermal-dt-factor past the
# explicit limit: a point that diverged, marked so in the table).
$(OUT)/sweep/sph-%.h5: $(CASE)/sph.ini $(MATERIAL) $(SPH) $(INFO) | $(OUT)/sweep
	$(TIMED) --keep-guard-stop $(INFO) $@.wall $(SPH) --quiet --config $(CASE)/sph.ini --material $(MATERIAL) --threads 1 \
	  --dp $(call setting,dp,$*) --thermal-dt-factor $(call setting,C,$*) \
	  $(if $(call setting,h,$*),--h-factor $(call setting,h,$*)) --output $@

$(eval $(call point-list,$(OUT)/sweep/points.txt,$(SPH_POINTS) $(FEM_POINTS)))
$(OUT)/sweep/table.csv: $(foreach p,$(SPH_POINTS) $(FEM_POINTS),$(OUT)/sweep/$(p).row.csv) $(OUT)/sweep/points.txt
	$(call merge-csv,$@,$(filter %.row.csv,$^))
sweep: $(OUT)/sweep/table.csv

clean:
	rm -rf $(OUT)

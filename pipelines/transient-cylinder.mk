# Cooling of a long cylinder with a convective surface, Bi = 1 (cases/transient-cylinder), by
# the FEM heat stage against Carslaw & Jaeger's Bessel series (solidus_studies.transient_cylinder),
# and the sweep behind its accuracy-against-cost chart (make -f pipelines/charts.mk
# transient-cylinder).
#
#   make -f pipelines/transient-cylinder.mk          # the case file's run and its error
#   make -f pipelines/transient-cylinder.mk restart-from-mesh | restart-from-heat
#   make -f pipelines/transient-cylinder.mk resume-heat   # continue a heat stage that stopped
#   make -j2 -f pipelines/transient-cylinder.mk sweep     # every point, then the table
#
# The sweep: element sizes R/3 ... R/24 (FEM_SIZES; each mesh a slice two elements thick),
# 10, 40, 160, 640 steps per unit of Fo (FEM_DTS), backward Euler and Crank-Nicolson; each point a
# file under $(OUT)/sweep/, so `make -j2` runs two at a time and an interrupted sweep continues.
THIS_MAKEFILE := $(abspath $(lastword $(MAKEFILE_LIST)))
include $(dir $(THIS_MAKEFILE))conventions.mk

CASE ?= $(TOP)/cases/transient-cylinder
OUT  ?= $(TOP)/runs/transient-cylinder
MATERIAL := $(CASE)/constant.csv

.PHONY: all
all: error
ROW_STUDY := transient_cylinder
ROW_DEPS  := $(STUDY_BASE) $(addprefix $(STUDIES)/,transient_cylinder.py material_table.py accuracy_chart.py study_options.py)
# A sweep's mesh is two of its elements long.
mesh-args = --length $(shell awk 'BEGIN { print 2 * $(1) }')
include $(dir $(THIS_MAKEFILE))fem-stages.mk

FEM_SIZES ?= 0.001667 0.000833 0.000417 0.000208
FEM_DTS   ?= 0.4083 0.1021 0.02552 0.00638
FEM_POINTS := $(foreach e,$(FEM_SIZES),$(foreach t,$(FEM_DTS),fem-e$(e)-dt$(t)-be fem-e$(e)-dt$(t)-cn))

.PHONY: error sweep clean restart-from-mesh restart-from-heat
error: $(OUT)/heat.row.csv
	@column -s, -t < $<

restart-from-mesh:
	rm -f $(OUT)/mesh.h5* $(OUT)/heat.h5* $(OUT)/heat.row.csv
	$(MAKE) -f $(THIS_MAKEFILE) all
restart-from-heat:
	rm -f $(OUT)/heat.h5* $(OUT)/heat.row.csv
	$(MAKE) -f $(THIS_MAKEFILE) all

$(eval $(call point-list,$(OUT)/sweep/points.txt,$(FEM_POINTS)))
$(OUT)/sweep/table.csv: $(foreach p,$(FEM_POINTS),$(OUT)/sweep/$(p).row.csv) $(OUT)/sweep/points.txt
	$(call merge-csv,$@,$(filter %.row.csv,$^))
sweep: $(OUT)/sweep/table.csv

clean:
	rm -rf $(OUT)

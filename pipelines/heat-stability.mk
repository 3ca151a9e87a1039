# The heat solvers' stability map: the two-phase Stefan problem with the mushy range and the
# liquid's conductivity varied, by solidus-sph and solidus-heat, each point judged against a
# fine finite-volume solution of the same equation (solidus_studies.heat_stability_map,
# docs/verification/heat-stability-map.md).
#
#   make -j2 -f pipelines/heat-stability.mk        # every point and the table
#
# Points: $(OUT)/<run>-w<width>-r<ratio>.row.csv for each mushy range of HEAT_WIDTHS [K], each
# k_liquid / k_solid of HEAT_RATIOS and each run of HEAT_RUNS: sph (dp HEAT_SPH_DP mm, h = 1.3 dp,
# the Stefan check's default) or fe<dt> (HEAT_FE_ELEMENT mm elements at that time step [s]: 0.2,
# the default, and 1); each material's reference $(OUT)/ref-w<width>-r<ratio>.csv (HEAT_REF_CELLS finite
# volumes over the 20 mm). A run the tool stops (exit 1) is a point ("guard"); any other failure
# fails it. About 14 minutes on both cores (the references and the SPH runs at k_l = 4 k_s most of it).
THIS_MAKEFILE := $(abspath $(lastword $(MAKEFILE_LIST)))
include $(dir $(THIS_MAKEFILE))conventions.mk

OUT             ?= $(TOP)/runs/heat-stability
HEAT_WIDTHS     ?= 0.01 0.1 1 4 16 82
HEAT_RATIOS     ?= 0.25 1 4
HEAT_RUNS       ?= sph fe0.2 fe1
HEAT_SPH_DP     ?= 0.125
HEAT_FE_ELEMENT ?= 0.25
HEAT_REF_CELLS  ?= 800
HEAT_STUDY := $(STUDY_BASE) $(STUDIES)/heat_stability_map.py
HEAT_TOOLS := $(BIN)/solidus-sph/solidus-sph $(BIN)/solidus-heat/solidus-heat $(BIN)/solidus-mesh/solidus-mesh

MATERIALS := $(foreach w,$(HEAT_WIDTHS),$(foreach r,$(HEAT_RATIOS),w$(w)-r$(r)))
POINTS    := $(foreach m,$(HEAT_RUNS),$(foreach x,$(MATERIALS),$(m)-$(x)))
# A stem's width and ratio: $(call part,w|r,STEM).
part = $(patsubst $(1)%,%,$(filter $(1)%,$(subst -, ,$(2))))

.PHONY: all
all: $(OUT)/table.csv
	@column -s, -t < $<

$(OUT):
	mkdir -p $@
$(OUT)/ref-%.csv: $(HEAT_STUDY) | $(OUT)
	$(STUDY).heat_stability_map reference --width $(call part,w,$*) --ratio $(call part,r,$*) \
	  --cells $(HEAT_REF_CELLS) --csv $@
# $(1): run (sph, fe<dt>), $(2): material stem.
define heat-point
$(OUT)/$(1)-$(2).row.csv: $(OUT)/ref-$(2).csv $(HEAT_STUDY) $(HEAT_TOOLS)
	$(STUDY).heat_stability_map point --method $(if $(filter fe%,$(1)),fe --dt $(patsubst fe%,%,$(1)),sph) \
	  --width $(call part,w,$(2)) --ratio $(call part,r,$(2)) --reference $$< --bin $(BIN) --out $(OUT)/runs \
	  --dp $(HEAT_SPH_DP) --element $(HEAT_FE_ELEMENT) --row $$@
endef
$(foreach m,$(HEAT_RUNS),$(foreach x,$(MATERIALS),$(eval $(call heat-point,$(m),$(x)))))
$(eval $(call point-list,$(OUT)/points.txt,$(POINTS) dp$(HEAT_SPH_DP) e$(HEAT_FE_ELEMENT) c$(HEAT_REF_CELLS)))
$(OUT)/table.csv: $(foreach p,$(POINTS),$(OUT)/$(p).row.csv) $(OUT)/points.txt
	$(call merge-csv,$@,$(filter %.row.csv,$^))

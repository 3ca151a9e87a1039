# Pictures rendered by ParaView from the checkpoints' XDMF files (pvbatch under xvfb-run;
# pipelines/setup-debian.sh --paraview installs them), into docs/figures/.
#
#   make -f pipelines/pictures.mk              # all of them
#   make -f pipelines/pictures.mk gleeble-cut  # the Gleeble specimen at the end of heating, cut through the axis
#   make -f pipelines/pictures.mk free-fall    # the free fall at FREE_FALL_TIMES (its run: about 2.5 min on 2 cores)
#
# Each picture's prerequisites are its checkpoint and the rendering script; the checkpoint is the
# case pipeline's to decide on (FORCE, as pipelines/charts.mk does for its heat stage).
include $(dir $(lastword $(MAKEFILE_LIST)))conventions.mk

FIG  ?= $(TOP)/docs/figures
RUNS ?= $(TOP)/runs
RENDER_PY := $(TOP)/pipelines/paraview/render.py
RENDER := $(TOP)/pipelines/paraview/pvbatch.sh $(RENDER_PY)
FREE_FALL_TIMES ?= 0.00 0.10 0.20 0.30
# The Gleeble cut shows the free span between the grips (z 42.5-82.5 mm of 125 mm) from
# 1300 degC, with the solidus and liquidus of C45 as isotherms where the specimen reaches them.
GLEEBLE_CUT := --z-range 0.0425 0.0825 --t-min 1300 --contour 1412.42 1494.79

.PHONY: all gleeble-cut free-fall
all: gleeble-cut free-fall

gleeble-cut: $(FIG)/gleeble_c45_heat_end_cut.png
$(FIG)/gleeble_c45_heat_end_cut.png: $(RUNS)/gleeble-c45/heat.h5 $(RENDER_PY)
	$(RENDER) heat-cut $< $@ $(GLEEBLE_CUT) 2> $@.log || { cat $@.log >&2; exit 1; }
	rm -f $@.log

free-fall: $(foreach t,$(FREE_FALL_TIMES),$(FIG)/free_fall_t$(t).png)
$(FIG)/free_fall_t%.png: $(RUNS)/free-fall/sph.h5 $(RENDER_PY)
	$(RENDER) particles $< $* $@ 2> $@.log || { cat $@.log >&2; exit 1; }
	rm -f $@.log

$(RUNS)/gleeble-c45/heat.h5: FORCE
	$(MAKE) -f $(TOP)/pipelines/gleeble-c45.mk OUT=$(RUNS)/gleeble-c45 heat
$(RUNS)/free-fall/sph.h5: FORCE
	$(MAKE) -f $(TOP)/pipelines/free-fall.mk OUT=$(RUNS)/free-fall sph

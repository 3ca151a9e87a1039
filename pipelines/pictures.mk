# Pictures rendered by ParaView from the checkpoints' XDMF files (pvbatch under xvfb-run;
# pipelines/setup-debian.sh --paraview installs them), into docs/figures/.
#
#   make -f pipelines/pictures.mk              # all of them
#   make -f pipelines/pictures.mk gleeble-cut  # the Gleeble specimen at the end of heating, cut through the axis
#   make -f pipelines/pictures.mk free-fall    # the free fall at FREE_FALL_TIMES (its run: about 2.5 min on 2 cores)
#   make -f pipelines/pictures.mk gleeble-solidification  # the hybrid stage: the section's solid fraction and temperature
#   make -f pipelines/pictures.mk gleeble-pore # the pore of the default case, OpenVDB's vdb_render on its level set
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

.PHONY: all gleeble-cut free-fall gleeble-solidification gleeble-pore
all: gleeble-cut free-fall gleeble-solidification gleeble-pore

# The hybrid stage's fluid particles, the half x <= 0 seen from +x: the solid fraction while the
# centre is mushy (1.5 s after the current off), the temperature at the end (4 s).
gleeble-solidification: $(FIG)/gleeble_c45_solid_fraction_t1.5.png $(FIG)/gleeble_c45_temperature_t4.png
$(FIG)/gleeble_c45_solid_fraction_t1.5.png: $(RUNS)/gleeble-c45/sph.h5 $(RENDER_PY)
	$(RENDER) section $< 1.5 solid_fraction $@ 2> $@.log || { cat $@.log >&2; exit 1; }
	rm -f $@.log
$(FIG)/gleeble_c45_temperature_t4.png: $(RUNS)/gleeble-c45/sph.h5 $(RENDER_PY)
	$(RENDER) section $< 4 temperature $@ 2> $@.log || { cat $@.log >&2; exit 1; }
	rm -f $@.log

# The pore as a surface: vdb_render of the "pores" level set, seen from above and aside of the
# mid-span (the camera 6 mm off in x, y and z from the pore's centre).
gleeble-pore: $(FIG)/gleeble_c45_pore.png
$(FIG)/gleeble_c45_pore.png: $(RUNS)/gleeble-c45/pores.h5
	vdb_render $(RUNS)/gleeble-c45/pores.vdb $@.tmp.png -name pores -res 600x450 -translate 0.006,0.006,0.068 \
	  -lookat 0,0.0029,0.0625 -up 0,1,0 -shader diffuse && mv $@.tmp.png $@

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
$(RUNS)/gleeble-c45/sph.h5: FORCE
	$(MAKE) -f $(TOP)/pipelines/gleeble-c45.mk OUT=$(RUNS)/gleeble-c45 sph
$(RUNS)/gleeble-c45/pores.h5: FORCE
	$(MAKE) -f $(TOP)/pipelines/gleeble-c45.mk OUT=$(RUNS)/gleeble-c45 pores
$(RUNS)/free-fall/sph.h5: FORCE
	$(MAKE) -f $(TOP)/pipelines/free-fall.mk OUT=$(RUNS)/free-fall sph

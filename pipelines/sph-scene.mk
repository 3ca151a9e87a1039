# The rules every one-stage SPH case shares (dam-break.mk, hydrostatic-tank.mk, free-fall.mk):
# the stage itself, its resume and restart, a summary, and two sweeps.
#
# The including pipeline sets THIS_MAKEFILE (its own name, taken before any include), INI (the
# case file), OUT (where the runs go) and, if it needs them, SPH_ARGS (options beside the case
# file's, e.g. --threads), then includes conventions.mk and this file.
#
#   sph                 $(OUT)/sph.h5, the case as its file gives it
#   summary             $(OUT)/summary.txt: solidus-info of it (the default target)
#   resume-sph          continue a stage that stopped (kept as sph.h5.stopped, conventions.mk)
#   restart-from-sph    delete the stage's output and what was made from it, then make all
#   sweep-resolution    one run per dp of DPS   ($(OUT)/sweep/dp-<dp>.h5),  one thread each
#   sweep-cfl           one run per CFL of CFLS ($(OUT)/sweep/cfl-<cfl>.h5), one thread each
#
# Each sweep point is its own file target, so `make -j2 sweep-resolution` runs two at a time and
# an interrupted sweep continues with the points still missing (make deletes the one it
# interrupted). A sweep's table ($(OUT)/sweep/<sweep>.txt) lists each point's status.
SPH  := $(BIN)/solidus-sph/solidus-sph
INFO := $(BIN)/solidus-info/solidus-info
SWEEP_ARGS ?= --threads 1 --quiet

.PHONY: all sph summary resume-sph restart-from-sph sweep-resolution sweep-cfl clean
all: summary
sph: $(OUT)/sph.h5

$(OUT) $(OUT)/sweep:
	mkdir -p $@

$(OUT)/sph.h5: $(INI) $(SPH) | $(OUT)
	$(call run-stage,$@,$(SPH) --config $(INI) $(SPH_ARGS) --output $@)

$(OUT)/summary.txt: $(OUT)/sph.h5 $(INFO)
	$(INFO) $< > $@.tmp && mv $@.tmp $@

summary: $(OUT)/summary.txt
	@cat $<

resume-sph:
	@test -f $(OUT)/sph.h5.stopped || { echo "resume-sph: no stopped SPH stage to continue ($(OUT)/sph.h5.stopped)" >&2; exit 2; }
	$(call run-stage,$(OUT)/sph.h5,$(SPH) --config $(INI) $(SPH_ARGS) --resume $(OUT)/sph.h5.stopped --output $(OUT)/sph.h5)
	rm -f $(OUT)/sph.h5.stopped

# The rm on its own line: a recipe line that mentions $(MAKE) runs even under `make -n`.
restart-from-sph:
	rm -f $(OUT)/sph.h5* $(OUT)/summary.txt
	$(MAKE) -f $(THIS_MAKEFILE) all

DPS  ?= 0.02 0.01 0.005
CFLS ?= 0.1 0.2 0.4
$(OUT)/sweep/dp-%.h5: $(INI) $(SPH) | $(OUT)/sweep
	$(SPH) --config $(INI) $(SPH_ARGS) $(SWEEP_ARGS) --dp $* --output $@
$(OUT)/sweep/cfl-%.h5: $(INI) $(SPH) | $(OUT)/sweep
	$(SPH) --config $(INI) $(SPH_ARGS) $(SWEEP_ARGS) --cfl $* --output $@

$(eval $(call point-list,$(OUT)/sweep/resolution.points,$(DPS)))
$(eval $(call point-list,$(OUT)/sweep/cfl.points,$(CFLS)))
$(OUT)/sweep/resolution.txt: $(foreach v,$(DPS),$(OUT)/sweep/dp-$(v).h5) $(OUT)/sweep/resolution.points $(INFO)
	$(INFO) $(filter %.h5,$^) | grep -E '^[^ ]|status:|snapshots:' > $@.tmp && mv $@.tmp $@
$(OUT)/sweep/cfl.txt: $(foreach v,$(CFLS),$(OUT)/sweep/cfl-$(v).h5) $(OUT)/sweep/cfl.points $(INFO)
	$(INFO) $(filter %.h5,$^) | grep -E '^[^ ]|status:|snapshots:' > $@.tmp && mv $@.tmp $@

sweep-resolution: $(OUT)/sweep/resolution.txt
	@cat $<
sweep-cfl: $(OUT)/sweep/cfl.txt
	@cat $<

clean:
	rm -rf $(OUT)

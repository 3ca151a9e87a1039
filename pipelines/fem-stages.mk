# The mesh and heat stages of a verification case, shared by contact-conduction.mk and
# transient-cylinder.mk: $(OUT)/mesh.h5 from $(CASE)/mesh.ini, $(OUT)/heat.h5 from it and
# $(CASE)/heat.ini with $(MATERIAL), its wall time beside it (.wall, timed.sh), resume-heat of a
# stopped heat stage, and a sweep's meshes ($(OUT)/sweep/mesh-e<size>.h5, MESH_ARGS(size) added)
# and heat runs ($(OUT)/sweep/fem-e<size>-dt<dt>[-be|-cn].h5: backward Euler, Crank-Nicolson,
# or without either the case file's scheme).
# The including pipeline sets THIS_MAKEFILE, CASE, OUT and MATERIAL first.
MESH := $(BIN)/solidus-mesh/solidus-mesh
HEAT := $(BIN)/solidus-heat/solidus-heat
# A point's settings from its name: $(call setting,e|dt|...,STEM).
setting = $(patsubst $(1)%,%,$(filter $(1)%,$(subst -, ,$(2))))
# A point's scheme from its name's last word: -be, -cn, or none (the case file's).
scheme-of = $(if $(filter cn,$(subst -, ,$(1))),--scheme crank-nicolson,$(if $(filter be,$(subst -, ,$(1))),--scheme backward-euler))
# $(call mesh-args,SIZE): options of a sweep's mesh of element size SIZE beside the case
# file's (the including pipeline may define it, e.g. a length that follows the size).

.PHONY: mesh heat resume-heat
mesh: $(OUT)/mesh.h5
heat: $(OUT)/heat.h5

$(OUT) $(OUT)/sweep:
	mkdir -p $@

$(OUT)/mesh.h5: $(CASE)/mesh.ini $(MESH) | $(OUT)
	$(MESH) --quiet --config $(CASE)/mesh.ini --output $@
$(OUT)/heat.h5: $(OUT)/mesh.h5 $(CASE)/heat.ini $(MATERIAL) $(HEAT)
	$(call run-stage,$@,$(TIMED) $@.wall $(HEAT) --quiet --config $(CASE)/heat.ini --material $(MATERIAL) --input $< --output $@)

# A stopped stage is kept as heat.h5.stopped (conventions.mk, run-stage); this continues it
# (its .wall then counts the resumed part only).
resume-heat:
	@test -f $(OUT)/heat.h5.stopped || { echo "resume-heat: no stopped heat stage to continue ($(OUT)/heat.h5.stopped)" >&2; exit 2; }
	$(call run-stage,$(OUT)/heat.h5,$(TIMED) $(OUT)/heat.h5.wall $(HEAT) --quiet --config $(CASE)/heat.ini \
	  --material $(MATERIAL) --input $(OUT)/mesh.h5 --resume $(OUT)/heat.h5.stopped --output $(OUT)/heat.h5)
	rm -f $(OUT)/heat.h5.stopped

$(OUT)/sweep/mesh-e%.h5: $(CASE)/mesh.ini $(MESH) | $(OUT)/sweep
	$(MESH) --quiet --config $(CASE)/mesh.ini --element-size $* $(call mesh-args,$*) --output $@
.SECONDEXPANSION:
$(OUT)/sweep/fem-%.h5: $$(OUT)/sweep/mesh-e$$(call setting,e,$$*).h5 $(CASE)/heat.ini $(MATERIAL) $(HEAT)
	$(TIMED) $@.wall $(HEAT) --quiet --config $(CASE)/heat.ini --material $(MATERIAL) --input $< \
	  --dt $(call setting,dt,$*) $(call scheme-of,$*) --output $@

# A run's error against its reference, its cost and settings (one row): ROW_STUDY is the
# study module, ROW_DEPS what it imports.
$(OUT)/%.row.csv: $(OUT)/%.h5 $(MATERIAL) $(ROW_DEPS)
	$(STUDY).$(ROW_STUDY) point $< --material $(MATERIAL) --wall $<.wall --row $@

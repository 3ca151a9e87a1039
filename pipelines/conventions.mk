# Make conventions shared by every pipeline:
# bash with strict flags, no built-in rules, delete a target whose recipe failed, keep
# intermediates. TOP and BIN locate the repository and the built tools.
SHELL := bash
.SHELLFLAGS := -eu -o pipefail -c
MAKEFLAGS += --no-builtin-rules --no-builtin-variables
.SUFFIXES:
.DELETE_ON_ERROR:
.SECONDARY:

TOP := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/..)
BIN := $(TOP)/build/tools
# Debian's Python, with python3-h5py, python3-numpy and python3-matplotlib (the comment on a
# line of its own: on the assignment's line its leading spaces would end up in $(PY)). The
# studies are modules of one package: $(STUDY).<module> runs one.
PY      := /usr/bin/python3
STUDIES := $(TOP)/pipelines/solidus_studies
STUDY   := PYTHONPATH=$(TOP)/pipelines $(PY) -m solidus_studies
# What every study imports: its package and the checkpoint reader and atomic writer.
STUDY_BASE := $(addprefix $(STUDIES)/,__init__.py checkpoint_input.py)
# timed.sh WALL COMMAND: COMMAND's wall time [s] into WALL when it succeeds (the sweeps' cost).
TIMED := $(TOP)/pipelines/timed.sh
# libgomp spins idle threads by default, which starves a shared 2-core machine (docs/performance.md, "Threads on a shared machine").
export OMP_WAIT_POLICY ?= passive

# $(call run-stage,OUTPUT,COMMAND): runs a stage's tool. A tool that stops (a step that does not
# converge, a blow-up, Ctrl-C, SIGTERM) commits what it has computed to OUTPUT as a stopped
# checkpoint, which make would then delete (.DELETE_ON_ERROR) or, after an interrupt, count as
# up to date. So the recipe moves a checkpoint this run wrote to OUTPUT.stopped and fails: the
# next `make` runs the stage again, and the pipeline's `resume-<stage>` continues the stopped
# one. The new inode tells this run's file from an older one (the tools rename a temporary file
# into place). The traps only make the shell wait for the tool, which handles the signal itself.
# (A signal that comes while the tool writes its final output leaves that output complete; it is
# moved all the same, and resume-<stage> then finishes at once.) The recipe echoes the tool's
# command only; COMMAND must not contain a single quote.
define run-stage
@echo '$(strip $(2))'; trap : INT TERM HUP; before=$$(stat -c %i $(1) 2>/dev/null || true); \
$(2) || { status=$$?; after=$$(stat -c %i $(1) 2>/dev/null || true); \
  if [ -n "$$after" ] && [ "$$after" != "$$before" ]; then \
    mv -f $(1) $(1).stopped && rm -f $(1).xmf && \
    echo "make: kept the stopped checkpoint as $(1).stopped (the target resume-$(notdir $(basename $(1))) continues it)" >&2; \
  fi; exit $$status; }
endef

# $(call run-resumable-stage,OUTPUT,COMMAND[,STOPPED]): run-stage for a stage that --resume
# continues (solidus-heat, solidus-sph). A run of it that was killed (SIGKILL: the
# out-of-memory killer, a batch system's limit, a lost node; or a full disk) leaves
# OUTPUT.partial, complete up to its last snapshot: the recipe continues it, and runs the
# stage from the start only when the tool refuses to (exit 2: the options changed since).
# With STOPPED (a resume-<stage> target), it continues the newer of STOPPED and OUTPUT.partial,
# and fails when there is neither. pipelines/continue-stage.sh does it.
run-resumable-stage = $(call run-stage,$(1),$(TOP)/pipelines/continue-stage.sh $(if $(3),--stopped $(3) )$(1) $(2))

# $(call merge-csv,OUTPUT,FILES): the rows of the CSV files FILES under the first one's header,
# written to a temporary file renamed onto OUTPUT (a sweep's table from its points' rows).
merge-csv = awk 'FNR == 1 && NR != 1 { next } { print }' $(2) > $(1).tmp && mv -f $(1).tmp $(1)

# $(eval $(call point-list,FILE,POINTS)): FILE holds a sweep's list of points and is rewritten
# only when the list changes. Under .SECONDARY every file is an intermediate one, which make does
# not remake while what was made from it is newer than its other prerequisites: a sweep's table
# made before points were added would stay up to date without them. With FILE among the
# table's prerequisites, a changed list remakes the table and so the new points.
define point-list
$(1): FORCE
	@mkdir -p $$(dir $$@); echo '$(strip $(2))' | cmp -s - $$@ || echo '$(strip $(2))' > $$@
endef
.PHONY: FORCE
FORCE:
# FORCE is this file's only rule: without this line it would become the default goal of every
# pipeline that includes the file first; emptied, the pipeline's own first target is.
.DEFAULT_GOAL :=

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

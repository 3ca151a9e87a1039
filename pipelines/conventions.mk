# Make conventions shared by every pipeline (docs: ../shared/spec/STYLE.md, "Make pipelines"):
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
# libgomp spins idle threads by default, which starves a shared 2-core machine (docs/sph.md).
export OMP_WAIT_POLICY ?= passive

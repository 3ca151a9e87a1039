# The dam break (cases/dam-break): one SPH stage, its sweeps.
#
#   make -f pipelines/dam-break.mk                      # the 2D case, then its summary
#   make -f pipelines/dam-break.mk DIM=3                # the 3D case (runs/dam-break-3d)
#   make -f pipelines/dam-break.mk resume-sph           # continue a stage that stopped
#   make -f pipelines/dam-break.mk restart-from-sph
#   make -j2 -f pipelines/dam-break.mk sweep-resolution DPS="0.005 0.0025"   # a/20, a/40
#   make -j2 -f pipelines/dam-break.mk sweep-cfl CFLS="0.1 0.2 0.4"
#
# The stage's output is a real file target whose prerequisites are the case file and the tool,
# so editing cases/dam-break/dam-break-2d.ini re-runs it. The surge front against the
# experiments is the chart `make -f pipelines/charts.mk dam-break` (its own resolution sweep).
THIS_MAKEFILE := $(abspath $(lastword $(MAKEFILE_LIST)))
include $(dir $(THIS_MAKEFILE))conventions.mk

DIM ?= 2
INI ?= $(TOP)/cases/dam-break/dam-break-$(DIM)d.ini
OUT ?= $(TOP)/runs/dam-break-$(DIM)d
DPS ?= 0.01 0.005 0.0025

include $(dir $(THIS_MAKEFILE))sph-scene.mk

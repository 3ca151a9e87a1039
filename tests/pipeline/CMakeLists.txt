# End to end: every stage chained through its checkpoints on a tiny specimen, twice, then
# solidus-info on every output, the provenance chain, and h5diff between the two runs.
add_test(NAME Pipeline.ChainIsCompleteAndReproducible
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_chain.sh ${PROJECT_BINARY_DIR}/tools
                 ${PROJECT_SOURCE_DIR}/cases/materials/c45.csv)
set_tests_properties(Pipeline.ChainIsCompleteAndReproducible PROPERTIES LABELS pipeline TIMEOUT 600)
# docs/tools.md is generated from the tools' --help and must match them.
add_test(NAME Docs.ToolReferenceMatchesHelp
         COMMAND bash ${PROJECT_SOURCE_DIR}/pipelines/tool-docs.sh --check)
set_tests_properties(Docs.ToolReferenceMatchesHelp PROPERTIES LABELS pipeline
                     ENVIRONMENT "SOLIDUS_BIN=${PROJECT_BINARY_DIR}/tools")
# Every link of README.md and docs/ names a file that exists and, after #, one of its headings.
add_test(NAME Docs.LinksResolve
         COMMAND python3 ${PROJECT_SOURCE_DIR}/pipelines/doc-links.py ${PROJECT_SOURCE_DIR})
set_tests_properties(Docs.LinksResolve PROPERTIES LABELS pipeline)
# The default pipeline keeps a heat stage that stopped (a failed step, SIGTERM) as
# heat.h5.stopped, and resume-heat finishes it equal to an uninterrupted run.
add_test(NAME Pipeline.MakeKeepsAStoppedStageForResume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_make_stopped_stage.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/tools)
set_tests_properties(Pipeline.MakeKeepsAStoppedStageForResume PROPERTIES LABELS pipeline TIMEOUT 600)
# restart-from-heat of the default pipeline: `make -n` deletes nothing, the real run rebuilds
# heat and seed (not the mesh) on a coarse copy of the case; charts.mk's heating chart sees a
# changed mesh.h5 through the pipeline's own rules.
add_test(NAME Pipeline.MakeRestartFromHeat
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_make_restart.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/tools)
set_tests_properties(Pipeline.MakeRestartFromHeat PROPERTIES LABELS pipeline TIMEOUT 600)
# The studies' package (pipelines/solidus_studies): every module imports as `python3 -m` runs it,
# and none edits sys.path.
add_test(NAME Pipeline.StudiesImportByName
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_studies_import.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Pipeline.StudiesImportByName PROPERTIES LABELS pipeline)
# pipeline_script_test(NAME SCRIPT): a test of this folder's SCRIPT given the repository and the
# built tools' folder (pipeline_test_lib.sh), label pipeline, at most 5 minutes.
function(pipeline_script_test name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tools)
  set_tests_properties(${name} PROPERTIES LABELS pipeline TIMEOUT 300)
endfunction()
# A tiny pipeline (pipelines/contact-conduction.mk) end to end, then one stage's parameters
# changed at a time: only that stage and the later ones re-run (modification times, make's
# output); an interrupted sweep makes only its missing point.
pipeline_script_test(Pipeline.MakeRerunsOnlyTheChangedStageAndLater test_make_later_stages.sh)
# The reduced charts (charts.mk SMALL=1 charts-smoke, -j2): the accuracy-against-cost chart and
# the SPH stability map with their CSVs, the guard-stopped points named by their criterion.
pipeline_script_test(Pipeline.ChartsSmoke test_charts_smoke.sh)
# The one-stage SPH pipelines (sph-scene.mk) keep an interrupted stage as sph.h5.stopped, and
# resume-sph finishes it equal to an uninterrupted run.
pipeline_script_test(Pipeline.MakeResumesAStoppedSphStage test_make_resume_sph.sh)
# ParaView (pvbatch under xvfb-run) opens a heat, a seed and two SPH checkpoints through their
# XDMF files and reads what the HDF5 files hold; skipped where ParaView is not installed
# (pipelines/setup-debian.sh --paraview).
pipeline_script_test(Pipeline.ParaViewOpensEveryCheckpoint test_paraview_opens_checkpoints.sh)
set_tests_properties(Pipeline.ParaViewOpensEveryCheckpoint PROPERTIES SKIP_RETURN_CODE 77)
# A Gmsh geometry (cases/gleeble-c45/refined.geo) meshed by Debian's gmsh, reproducibly, imported
# with the cylinder's tags, and heated as the case is: the centre as on solidus-mesh's own
# cylinder; skipped where gmsh is not installed (pipelines/setup-debian.sh --gmsh).
pipeline_script_test(Pipeline.GmshGeometryMeshesAndHeatsAsTheCylinder test_gmsh_geometry.sh)
set_tests_properties(Pipeline.GmshGeometryMeshesAndHeatsAsTheCylinder PROPERTIES SKIP_RETURN_CODE 77)

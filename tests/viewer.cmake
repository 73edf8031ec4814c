# Viewer tests (docs/viewer.md):
#   test_viewer_geometry  GL-free pieces (colour map, cameras, power geometry, glTF building) - GoogleTest
#   test_edit_session     the viewer's edit session: live drags, incremental geometry, undo - GoogleTest
#   test_viewer_render    offscreen renders vs tests/data/reference/*.png, per-view content checks - GoogleTest
#   test_viewer_blocks    blocks: geometry, view, hover pick, glTF nodes, STL/OBJ/CSV files - GoogleTest
#   test_surface_export   the surface as OBJ/STL and the edges as CSV: contents read back, refusals - GoogleTest
#   test_viewer_stand     "does it stand?": the stand and simulate steps, interface forces, poses - GoogleTest
#   test_viewer_tna       the TNA steps: horizontal parallel within the tolerance, vertical to zmax, self-weight - GoogleTest
#   viewer_gltf_validate  `voussoir export` of every example (.glb; also .gltf and --tubes) through the Khronos validator
#   viewer_window_drag    `voussoir view` under Xvfb: drag a power circle with xdotool, save, undo, quit
#   viewer_window_drag_keep_topology   the same with the QP edit (Liu Eq. 15): triangulation unchanged
#   viewer_window_bestfit_step  best-fit on the worker thread from the panel's step, then the same cancelled
#   viewer_window_drag_hidden_vertices  the drag test on examples/power/vault_hidden_vertices.json (6 hidden)
#   viewer_window_recovery  kill -9 after an edit, start again, Restore, save: the scene is the recovered one
#   viewer_window_unsaved   Ctrl+Q, Ctrl+O and closing the window ask before dropping unsaved changes
#   viewer_window_tna_steps horizontal then vertical to zmax with self-weight (--run-step twice), Save as, the
#                           saved scene checked: highest vertex at zmax, equilibrium residual, input untouched
#   viewer_window_compas    a COMPAS FormDiagram opened, horizontal and vertical, Ctrl+S proposes FORM.voussoir.json
#                           and refuses FORM.json, Export COMPAS; the input untouched, the export imports again
#   viewer_window_panel     at 1600x900: a status message moves nothing, the hover read-out is beside the
#                           cursor, the panel scrolls, F1 help, a dropped target mesh
#   viewer_window_display   at 1600x900: the Display section's colour scale (linear, log, quantile) recolours
#                           the networks, Grid and Axes off change the 3D pane only (screenshots compared)
if(TARGET test_viewer_render)
  target_link_libraries(test_viewer_render PRIVATE voussoir::stb)
endif()

set(viewer_test_scene ${PROJECT_SOURCE_DIR}/tests/data/power_grid_vault.json)
# viewer_gltf_validate: every example (solved, weights only, flat, unsolved best-fit input) and the test scene
# export to .glb that the Khronos validator passes with no error and no warning; the test scene also as .gltf
# and, like two examples, with --tubes.
add_test(NAME viewer_gltf_validate
  COMMAND bash -c "set -e
    '${PROJECT_SOURCE_DIR}/scripts/install-test-tools.sh' >/dev/null
    prefix=\"\${VOUSSOIR_NODE_PREFIX:-\${HOME:-/tmp}/.cache/voussoir-node}\"
    out='${CMAKE_BINARY_DIR}/viewer_gltf'; rm -rf \"\$out\"; mkdir -p \"\$out\"
    validate() { node \"\$prefix/validate-gltf.cjs\" \"\$1\" | tee \"\$1.txt\"; grep -q ' 0 errors, 0 warnings' \"\$1.txt\"; }
    test \$(find '${PROJECT_SOURCE_DIR}/examples' -name '*.json' | wc -l) -gt 20
    for scene in '${viewer_test_scene}' \$(find '${PROJECT_SOURCE_DIR}/examples' -name '*.json' | sort); do
      name=\$(basename \"\$scene\" .json)
      '$<TARGET_FILE:voussoir>' export \"\$scene\" -o \"\$out/\$name.glb\" >/dev/null
      validate \"\$out/\$name.glb\"
    done
    '$<TARGET_FILE:voussoir>' export '${viewer_test_scene}' -o \"\$out/power_grid_vault.gltf\" >/dev/null
    validate \"\$out/power_grid_vault.gltf\"
    for scene in '${viewer_test_scene}' '${PROJECT_SOURCE_DIR}/examples/square_vault.json' \\
                 '${PROJECT_SOURCE_DIR}/examples/bestfit/bumps.json'; do
      name=\$(basename \"\$scene\" .json)_tubes
      '$<TARGET_FILE:voussoir>' export \"\$scene\" --tubes -o \"\$out/\$name.glb\" >/dev/null
      validate \"\$out/\$name.glb\"
    done")
set_tests_properties(viewer_gltf_validate PROPERTIES TIMEOUT 300)

find_program(XVFB_RUN xvfb-run)
find_program(XDOTOOL xdotool)
if(XVFB_RUN AND XDOTOOL)
  add_test(NAME viewer_window_drag
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
            bash ${PROJECT_SOURCE_DIR}/tests/viewer_window_test.sh $<TARGET_FILE:voussoir> ${viewer_test_scene}
                 ${CMAKE_BINARY_DIR}/viewer_window_test)
  set_tests_properties(viewer_window_drag PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE)
  add_test(NAME viewer_window_drag_keep_topology
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
            bash ${PROJECT_SOURCE_DIR}/tests/viewer_window_test.sh $<TARGET_FILE:voussoir> ${viewer_test_scene}
                 ${CMAKE_BINARY_DIR}/viewer_window_test_keep_topology --keep-topology)
  set_tests_properties(viewer_window_drag_keep_topology PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE)
  add_test(NAME viewer_window_bestfit_step
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
            bash ${PROJECT_SOURCE_DIR}/tests/viewer_step_test.sh $<TARGET_FILE:voussoir>
                 ${PROJECT_SOURCE_DIR}/examples/bestfit/bumps.json ${CMAKE_BINARY_DIR}/viewer_step_test)
  set_tests_properties(viewer_window_bestfit_step PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
  add_test(NAME viewer_window_drag_hidden_vertices
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
            bash ${PROJECT_SOURCE_DIR}/tests/viewer_window_test.sh $<TARGET_FILE:voussoir>
                 ${PROJECT_SOURCE_DIR}/examples/power/vault_hidden_vertices.json ${CMAKE_BINARY_DIR}/viewer_window_hidden)
  add_test(NAME viewer_window_recovery
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
            bash ${PROJECT_SOURCE_DIR}/tests/viewer_recovery_test.sh $<TARGET_FILE:voussoir> ${viewer_test_scene}
                 ${CMAKE_BINARY_DIR}/viewer_recovery_test)
  add_test(NAME viewer_window_unsaved
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
            bash ${PROJECT_SOURCE_DIR}/tests/viewer_unsaved_test.sh $<TARGET_FILE:voussoir> ${viewer_test_scene}
                 ${CMAKE_BINARY_DIR}/viewer_unsaved_test)
  add_test(NAME viewer_window_panel
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x900x24"
            bash ${PROJECT_SOURCE_DIR}/tests/viewer_panel_test.sh $<TARGET_FILE:voussoir> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/viewer_panel_test)
  add_test(NAME viewer_window_display
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x900x24"
            bash ${PROJECT_SOURCE_DIR}/tests/viewer_display_test.sh $<TARGET_FILE:voussoir> ${viewer_test_scene}
                 ${CMAKE_BINARY_DIR}/viewer_display_test)
  add_test(NAME viewer_window_tna_steps
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
            bash ${PROJECT_SOURCE_DIR}/tests/viewer_tna_test.sh $<TARGET_FILE:voussoir>
                 ${PROJECT_SOURCE_DIR}/examples/square_vault.json ${CMAKE_BINARY_DIR}/viewer_tna_test)
  add_test(NAME viewer_window_compas
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
            bash ${PROJECT_SOURCE_DIR}/tests/viewer_compas_test.sh $<TARGET_FILE:voussoir>
                 ${PROJECT_SOURCE_DIR}/tests/data/compas/grid_solved.json ${CMAKE_BINARY_DIR}/viewer_compas_test)
  set_tests_properties(viewer_window_drag_hidden_vertices viewer_window_recovery viewer_window_unsaved
                       viewer_window_panel viewer_window_display viewer_window_tna_steps viewer_window_compas
                       PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

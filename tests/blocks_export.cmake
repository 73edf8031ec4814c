# Block export through the CLI (docs/viewer.md, "Blocks"):
#   blocks_gltf_validate  `voussoir export` of the block test scenes as .glb and .gltf through the Khronos
#                         validator (npm gltf-validator): one node per block must stay validator-clean
#   blocks_files_export   `voussoir export --format stl|obj`: the assembly, one file per block and the CSV;
#                         --content surface writes the surface alone; blocks asked of a scene without them
#                         fail with exit 2 and write nothing
#   viewer_blocks_hover   `voussoir view` under Xvfb: the blocks pane shows, hovering a block highlights it and its footprint
add_test(NAME blocks_gltf_validate
  COMMAND bash -c "set -e
    '${PROJECT_SOURCE_DIR}/scripts/install-test-tools.sh' >/dev/null
    prefix=\"\${VOUSSOIR_NODE_PREFIX:-\${HOME:-/tmp}/.cache/voussoir-node}\"
    out='${CMAKE_BINARY_DIR}/blocks_gltf'; mkdir -p \"\$out\"
    for name in blocks_barrel blocks_square_vault; do
      scene='${PROJECT_SOURCE_DIR}/tests/data/'\$name.json
      '$<TARGET_FILE:voussoir>' export \"\$scene\" -o \"\$out/\$name.glb\"
      '$<TARGET_FILE:voussoir>' export \"\$scene\" -o \"\$out/\$name.gltf\"
      node \"\$prefix/validate-gltf.cjs\" \"\$out/\$name.glb\"
      node \"\$prefix/validate-gltf.cjs\" \"\$out/\$name.gltf\"
    done")
set_tests_properties(blocks_gltf_validate PROPERTIES TIMEOUT 300)

add_test(NAME blocks_files_export
  COMMAND bash -c "set -e
    out='${CMAKE_BINARY_DIR}/blocks_files'; rm -rf \"\$out\"; mkdir -p \"\$out\"
    scene='${PROJECT_SOURCE_DIR}/tests/data/blocks_barrel.json'
    blocks=\$(python3 -c 'import json, sys; print(len(json.load(open(sys.argv[1]))[\"blocks\"][\"blocks\"]))' \"\$scene\")
    for format in stl obj; do
      '$<TARGET_FILE:voussoir>' export \"\$scene\" --format \$format -o \"\$out/barrel.\$format\"
      test -s \"\$out/barrel.\$format\"
      test \"\$(ls \"\$out\"/barrel_block_*.\$format | wc -l)\" -eq \"\$blocks\"
      test \"\$(wc -l < \"\$out/barrel_blocks.csv\")\" -eq \$((blocks + 1))
    done
    test -s \"\$out/barrel_block_0001.stl\"
    # The surface instead of the blocks: one file.
    '$<TARGET_FILE:voussoir>' export \"\$scene\" --content surface -o \"\$out/surface.stl\"
    test -s \"\$out/surface.stl\" && test ! -e \"\$out/surface_blocks.csv\"
    # Blocks asked of a scene without blocks: exit 2, nothing written.
    set +e
    '$<TARGET_FILE:voussoir>' export '${PROJECT_SOURCE_DIR}/examples/square_vault.json' --content blocks \\
      -o \"\$out/none.stl\" 2>/dev/null
    code=\$?
    set -e
    test \$code -eq 2
    test ! -e \"\$out/none.stl\" && test ! -e \"\$out/none_blocks.csv\"
    ! ls \"\$out\" | grep -q tmp-")
set_tests_properties(blocks_files_export PROPERTIES TIMEOUT 120)

# viewer_blocks_hover (xvfb-run + xdotool + ImageMagick): the blocks pane of `voussoir view`, and hovering a
# block there draws its highlight and its plan footprint in the form view (tests/viewer_blocks_window_test.sh).
find_program(XVFB_RUN xvfb-run)
find_program(XDOTOOL xdotool)
find_program(IMAGEMAGICK_CONVERT convert)
if(XVFB_RUN AND XDOTOOL AND IMAGEMAGICK_CONVERT)
  add_test(NAME viewer_blocks_hover
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
            bash ${PROJECT_SOURCE_DIR}/tests/viewer_blocks_window_test.sh $<TARGET_FILE:voussoir>
                 ${PROJECT_SOURCE_DIR}/tests/data/blocks_barrel.json ${CMAKE_BINARY_DIR}/viewer_blocks_window_test)
  set_tests_properties(viewer_blocks_hover PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# viewer_stand_steps (xvfb-run): `voussoir view --run-step stand` and `--run-step simulate` on the barrel
# assembly: the stand step replaces the scene with its verdict (the saved recovery file holds `stand`), the
# simulation finishes and says whether it stands.
if(XVFB_RUN)
  add_test(NAME viewer_stand_steps
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" bash -c "set -e
      out='${CMAKE_BINARY_DIR}/viewer_stand_steps'; rm -rf \"\$out\"; mkdir -p \"\$out\"
      scene='${PROJECT_SOURCE_DIR}/tests/data/blocks_barrel.json'
      '$<TARGET_FILE:voussoir>' view \"\$scene\" --size 1024x640 --log-edits \"\$out/stand.jsonl\" \
        --recovery \"\$out/stand_recovery.json\" --run-step stand --exit-when-idle > \"\$out/stand.out\" 2>&1
      grep -q '\"event\":\"step_finished\".*\"success\":true' \"\$out/stand.jsonl\"
      grep -q '\"label\":\"does it stand?\"' \"\$out/stand.jsonl\"
      grep -q 'does it stand? done' \"\$out/stand.out\"
      '$<TARGET_FILE:voussoir>' view \"\$scene\" --size 1024x640 --log-edits \"\$out/simulate.jsonl\" \
        --recovery \"\$out/simulate_recovery.json\" --run-step simulate --exit-when-idle > \"\$out/simulate.out\" 2>&1
      grep -q '\"event\":\"step_finished\".*\"success\":true' \"\$out/simulate.jsonl\"
      grep -Eq 'simulation done: it (stands|falls), [0-9]+ blocks moved' \"\$out/simulate.out\"")
  set_tests_properties(viewer_stand_steps PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

#!/usr/bin/env bash
# Sets up, builds and runs Voussoir's main job on the bundled default example
# (examples/square_vault.json, or the scene given as $1):
#  - with a display: opens the viewer;
#  - without one: solves the same pipeline headless and writes the solved
#    scene, a side-by-side PNG and a glTF into out/, printing their paths.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
BUILD_DIR=${VOUSSOIR_BUILD_DIR:-build}
bash scripts/configure-release.sh "$BUILD_DIR" >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)" --target voussoir
VOUSSOIR="$BUILD_DIR/bin/voussoir"
SCENE=${1:-examples/square_vault.json}
NAME=$(basename "$SCENE" .json)

# A command exists when the top-level help lists it among the subcommands.
# (Read the help into a variable: with pipefail, grep -q closing the pipe early
# would make the listing fail with SIGPIPE.)
HELP=$("$VOUSSOIR" --help)
has_command() { grep -qE "^ +$1( |$)" <<<"$HELP"; }

if [ -n "${DISPLAY:-}" ] && has_command view; then
  echo "Opening the viewer on $SCENE (close the window to quit)"
  exec "$VOUSSOIR" view "$SCENE"
fi

mkdir -p out
echo "No display: running the pipeline headless on $SCENE"
# A scene with power weights is parameterised by them (Liu et al. 2013): its
# mesh comes from the weights; any other network is solved for its heights.
if grep -q '"weights"' "$SCENE"; then
  "$VOUSSOIR" from-weights "$SCENE" -o "out/$NAME.solved.json"
else
  "$VOUSSOIR" equilibrium "$SCENE" -o "out/$NAME.solved.json"
fi
if has_command render; then
  "$VOUSSOIR" render "out/$NAME.solved.json" -o "out/$NAME.png"
  echo "image: out/$NAME.png"
fi
if has_command export; then
  "$VOUSSOIR" export "out/$NAME.solved.json" -o "out/$NAME.glb"
  echo "glTF:  out/$NAME.glb"
fi
echo "scene: out/$NAME.solved.json"

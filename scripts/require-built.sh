# Sourced by the reproduction and benchmark scripts:
#   require_built BUILD_DIR TARGET...
# Builds the targets in BUILD_DIR when one of their programs is missing (configuring the folder first if
# needed); a build folder that cannot be written (shared, read-only) must already hold them.
require_built() {
  local build=$1; shift
  local missing=()
  for target in "$@"; do [ -x "$build/bin/$target" ] || missing+=("$target"); done
  [ ${#missing[@]} -eq 0 ] && return 0
  if ! mkdir -p "$build" 2>/dev/null || [ ! -w "$build" ]; then
    echo "$build: ${missing[*]} not built and the folder is not writable (fix: build them there, or pass another BUILD_DIR)" >&2
    exit 1
  fi
  local root
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  [ -f "$build/build.ninja" ] || bash "$root/scripts/configure-release.sh" "$build" >/dev/null
  local args=()
  for target in "${missing[@]}"; do args+=(--target "$target"); done
  cmake --build "$build" -j"$(nproc)" "${args[@]}" >/dev/null
}

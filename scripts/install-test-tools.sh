#!/usr/bin/env bash
# Installs the test tools that are not Debian packages: the Khronos glTF
# validator (npm package gltf-validator) into a build-independent prefix,
# and writes the small node driver the tests call:
#     $PREFIX/validate-gltf.cjs FILE.glb|FILE.gltf   (exit 0: valid, 1: errors)
# PREFIX defaults to $VOUSSOIR_NODE_PREFIX or ~/.cache/voussoir-node.
# Does nothing when the validator is already installed.
set -euo pipefail

PREFIX="${VOUSSOIR_NODE_PREFIX:-${HOME:-/tmp}/.cache/voussoir-node}"
command -v npm >/dev/null || { echo "install-test-tools: npm missing: run scripts/install-deps.sh" >&2; exit 1; }
mkdir -p "$PREFIX"
if [ ! -f "$PREFIX/node_modules/gltf-validator/package.json" ]; then
  echo "install-test-tools: npm install gltf-validator into $PREFIX"
  npm install --no-audit --no-fund --silent --prefix "$PREFIX" gltf-validator
fi

cat > "$PREFIX/validate-gltf.cjs" <<'JS'
// Validates one .glb/.gltf with the Khronos glTF validator; prints the
// summary and every error; exits 1 when there are errors (warnings pass).
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');
const file = process.argv[2];
if (!file) { console.error('usage: validate-gltf.cjs FILE'); process.exit(2); }
const bytes = new Uint8Array(fs.readFileSync(file));
validator.validateBytes(bytes, {
  uri: path.basename(file),
  maxIssues: 200,
  externalResourceFunction: (uri) => Promise.reject(new Error('external resource ' + uri + ' not allowed')),
}).then((report) => {
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos, ` +
              `${issues.numHints} hints (gltf-validator ${report.validatorVersion})`);
  for (const m of issues.messages) {
    if (m.severity <= 1) console.log(`  [${m.severity === 0 ? 'error' : 'warning'}] ${m.code} ${m.pointer || ''}: ${m.message}`);
  }
  process.exit(issues.numErrors > 0 ? 1 : 0);
}, (error) => { console.error('validation failed: ' + error); process.exit(1); });
JS
echo "install-test-tools: validator ready: node $PREFIX/validate-gltf.cjs FILE"

#!/usr/bin/env bash
# The ctest `kubernetes_manifests`: validates deploy/kubernetes/ (the service and batch/) against
# the Kubernetes API's JSON schemas with the npm package kubernetes-models (validate.mjs), then
# checks that every deliberately broken manifest in broken/ is rejected, each for its reason.
#
# The npm packages (package.json, pinned by package-lock.json) are installed once with `npm ci`
# into ${ZERMELO_CACHE_DIR:-~/.cache/zermelo}/npm/, keyed by the lock file's hash, never into the
# clone; later runs only validate (seconds). Without node or npm, or when the install fails (no
# registry), the test is skipped (exit 77, ctest's SKIP_RETURN_CODE) with a line saying why.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
kube=$(dirname "$here")
skip() {
  echo "SKIP: kubernetes_manifests: $*"
  exit 77
}

command -v node >/dev/null || skip "node is not installed (bash scripts/setup.sh installs nodejs)"
command -v npm >/dev/null || skip "npm is not installed (bash scripts/setup.sh installs npm)"

cache_root="${ZERMELO_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/zermelo}/npm"
key=$(cat "$here/package.json" "$here/package-lock.json" | sha256sum | cut -c1-16)
install_dir="$cache_root/kubernetes-validate-$key"
if [[ ! -f "$install_dir/.complete" ]]; then
  mkdir -p "$cache_root"
  staging=$(mktemp -d "$cache_root/.install.XXXXXX")
  trap 'rm -rf "$staging"' EXIT
  cp "$here/package.json" "$here/package-lock.json" "$staging/"
  echo "kubernetes_manifests: npm ci into $install_dir (once per package-lock.json)"
  if ! (cd "$staging" && npm ci --no-audit --no-fund --loglevel=error --prefer-offline \
      --cache "$cache_root/cache" >"$staging/npm.log" 2>&1); then
    tail -5 "$staging/npm.log" | sed 's/^/  npm: /'
    skip "npm ci of kubernetes-models failed (no npm registry?)"
  fi
  touch "$staging/.complete"
  # Another run may have finished the same install meanwhile: either copy is good.
  mv -T "$staging" "$install_dir" 2>/dev/null || rm -rf "$staging"
  trap - EXIT
fi
modules="$install_dir/node_modules"

echo "== the manifests =="
node "$here/validate.mjs" --modules "$modules" "$kube" "$kube/batch"
echo "== the broken manifests (each must be rejected, for the reason its '# expect:' line names) =="
node "$here/validate.mjs" --modules "$modules" --expect-fail "$here/broken" \
  "$here/broken/kustomize-missing/kustomization.yaml"

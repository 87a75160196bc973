# Installs what the playground's build and tests need, from the registries this machine reaches
# (crates.io, npm, Debian's packages), and is a quick no-op when everything is present.
# Sourced by scripts/serve and scripts/test.
#
# Nothing here lets a tool download a binary of its own (wasm-pack's wasm-bindgen/wasm-opt,
# browser downloads): those fail on these machines, so each is installed by package name.

set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="$HOME/.cargo/bin:$PATH"

# Pinned: wasm-bindgen-cli must match the wasm-bindgen crate in Cargo.lock exactly.
WASM_PACK_VERSION=0.15.1
WASM_BINDGEN_VERSION="$(awk '/^name = "wasm-bindgen"$/ {getline; gsub(/version = |"/, ""); print; exit}' "$ROOT/Cargo.lock")"

say() { printf '\033[1m==> %s\033[0m\n' "$*" >&2; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

ensure_wasm_target() {
  local target=${1:-wasm32-unknown-unknown}
  rustup target list --installed | grep -qx "$target" && return
  say "rustup target add $target"
  rustup target add "$target"
}

ensure_wasm_pack() {
  if [ "$(wasm-pack --version 2>/dev/null)" = "wasm-pack $WASM_PACK_VERSION" ]; then return; fi
  say "cargo install wasm-pack $WASM_PACK_VERSION (a few minutes, once)"
  cargo install --locked wasm-pack --version "$WASM_PACK_VERSION"
}

ensure_wasm_bindgen() {
  [ -n "$WASM_BINDGEN_VERSION" ] || { say "no wasm-bindgen in Cargo.lock"; exit 1; }
  if [ "$(wasm-bindgen --version 2>/dev/null)" = "wasm-bindgen $WASM_BINDGEN_VERSION" ]; then return; fi
  say "cargo install wasm-bindgen-cli $WASM_BINDGEN_VERSION (a few minutes, once)"
  # Not --locked: its lockfile pins a webpki-roots release the registry no longer serves.
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION"
}

# Debian packages: chromium and its driver for the browser tests.
ensure_debs() {
  local missing=()
  for pkg in "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return
  say "apt-get install ${missing[*]}"
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
}

# npm packages (binaryen's wasm-opt, playwright-core), exactly as in the committed
# package-lock.json.
ensure_npm() {
  if [ -d "$ROOT/node_modules" ] && [ "$ROOT/node_modules/.package-lock.json" -nt "$ROOT/package-lock.json" ]; then return; fi
  say "npm ci"
  (cd "$ROOT" && npm ci --no-audit --no-fund --loglevel=error)
}

ensure_build_tools() {
  ensure_debs gcc libc6-dev # cargo install builds C (ring, zstd) and links with cc
  ensure_wasm_target
  ensure_wasm_pack
  ensure_wasm_bindgen
  ensure_npm
}

# wasm-opt from npm's binaryen. Not Debian's: binaryen 108 (Debian 12) rewrites the externref
# table that wasm-bindgen 0.2.130 emits into one that fails at instantiation.
WASM_OPT_FLAGS=(-O3 --enable-reference-types --enable-multivalue --enable-bulk-memory
  --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals)

# The page's wasm into www/pkg: the release profile (opt-level 3, LTO), then wasm-opt.
# The page's two modules in www/pkg: sepa.js + sepa_bg.wasm (every export: the workers, the map's
# drawing, the files) and sepa_lite.js + sepa_lite_bg.wasm (built without the crate's feature
# `full`: what the first plot needs, www/wasm.js).
build_www() {
  say "wasm-pack build --release --target web (www/pkg), then wasm-opt"
  (cd "$ROOT" && wasm-pack --quiet build --release --target web --out-dir www/pkg \
    --no-typescript --no-pack --mode no-install)
  "$ROOT/node_modules/.bin/wasm-opt" "${WASM_OPT_FLAGS[@]}" "$ROOT/www/pkg/sepa_bg.wasm" -o "$ROOT/www/pkg/sepa_bg.wasm"
  say "the first-load module: the same without the feature full (www/pkg/sepa_lite*)"
  (cd "$ROOT" && wasm-pack --quiet build --release --target web --out-dir target/pkg-lite \
    --out-name sepa_lite --no-typescript --no-pack --mode no-install -- \
    --no-default-features --features console_error_panic_hook)
  cp "$ROOT/target/pkg-lite/sepa_lite.js" "$ROOT/www/pkg/"
  "$ROOT/node_modules/.bin/wasm-opt" "${WASM_OPT_FLAGS[@]}" "$ROOT/target/pkg-lite/sepa_lite_bg.wasm" -o "$ROOT/www/pkg/sepa_lite_bg.wasm"
  local f
  for f in sepa_bg sepa_lite_bg; do
    say "www/pkg/$f.wasm: $(( $(stat -c %s "$ROOT/www/pkg/$f.wasm") / 1024 )) KiB, $(( $(gzip -9 -c "$ROOT/www/pkg/$f.wasm" | wc -c) / 1024 )) KiB gzipped"
  done
}

# The Python package's virtual environment target/venv with python/requirements.txt (pinned, from
# PyPI) installed; rebuilt only when the requirements change (a stamp of their hash).
VENV="$ROOT/target/venv"
ensure_venv() {
  local stamp
  stamp="$VENV/.requirements-$(sha256sum "$ROOT/python/requirements.txt" | cut -c1-16)"
  [ -f "$stamp" ] && return
  # Debian's python3 makes venvs with pip only with python3-venv (ensurepip).
  python3 -c 'import ensurepip' 2>/dev/null || ensure_debs python3-venv
  say "python3 -m venv target/venv, pip install -r python/requirements.txt (once)"
  rm -rf "$VENV"
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install --quiet --disable-pip-version-check -r "$ROOT/python/requirements.txt"
  touch "$stamp"
}

# `pip install ./python` into target/venv: the venv's maturin builds the extension and carries
# dist/sepa-element.js into it when bundled. Its cargo target dir is the root's target/, so the
# dependencies the root's build compiled with the same features (about 70 of its 97 crates) are
# reused and a rebuild compiles only what changed. The argument (default release, as a user's
# install) is the cargo profile.
install_python_package() {
  local profile=${1:-release}
  ensure_venv
  say "pip install ./python (cargo profile $profile) into target/venv"
  PATH="$VENV/bin:$PATH" CARGO_TARGET_DIR="$ROOT/target" MATURIN_PEP517_ARGS="--profile $profile" \
    "$VENV/bin/pip" install --quiet --disable-pip-version-check --no-deps --no-build-isolation \
    --force-reinstall "$ROOT/python"
}


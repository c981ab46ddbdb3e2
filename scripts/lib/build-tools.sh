#!/usr/bin/env bash
# The build tools of `cargo xtask dist`, installed only when missing (idempotent; the xtask
# runs this before every build, and scripts/lib/setup.sh runs it too):
#   - Debian packages: libclang-dev (bindgen in fmi-sys), binutils (objcopy/readelf for
#     stripping and the checks), gcc-mingw-w64-x86-64 (the win64 linker, and its objcopy),
#     gcc-aarch64-linux-gnu, libc6-arm64-cross and libc6-dev-arm64-cross (the aarch64
#     objcopy, and the compiler, glibc and headers of the C master that
#     tests/test_fmi_aarch64.py builds), qemu-user (qemu-aarch64, which runs that master);
#     `apt-get update` only when something is to be installed;
#   - the Rust targets x86_64-pc-windows-gnu (win64 DLLs) and aarch64-unknown-linux-gnu
#     (aarch64-linux shared libraries, linked by cargo-zigbuild like linux64);
#   - target/build-tools: a venv with the pinned scripts/lib/build-tools.txt (cargo-zigbuild
#     and ziglang, for linux64 binaries that need at most GLIBC_2.17), rebuilt only when that
#     file changes.
# With --host (what a host-only `cargo xtask dist` runs), only what the linux64 build needs:
# libclang-dev, binutils and target/build-tools; no cross compiler, no other Rust target.
# Prints nothing but what it installs, unless BUILD_TOOLS_VERBOSE is set.
set -euo pipefail
host_only=0
for arg in "$@"; do
    case "$arg" in
        --host) host_only=1 ;;
        *) echo "scripts/lib/build-tools.sh: unknown argument $arg (allowed: --host)" >&2; exit 2 ;;
    esac
done
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
say() { printf '[build-tools] %s\n' "$*" >&2; }

# shellcheck source=as_root.sh
source "$(dirname "${BASH_SOURCE[0]}")/as_root.sh"

apt_packages=(libclang-dev binutils)
cross_packages=(gcc-mingw-w64-x86-64 gcc-aarch64-linux-gnu libc6-arm64-cross libc6-dev-arm64-cross qemu-user)
[ "$host_only" -eq 1 ] || apt_packages+=("${cross_packages[@]}")
missing=()
for p in "${apt_packages[@]}"; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
    say "installing Debian packages: ${missing[*]}"
    as_root env DEBIAN_FRONTEND=noninteractive apt-get update -q >&2
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
        "${missing[@]}" >&2
fi

installed="$(rustup target list --installed 2>/dev/null)"
cross_targets=(x86_64-pc-windows-gnu aarch64-unknown-linux-gnu)
[ "$host_only" -eq 1 ] && cross_targets=()
for t in "${cross_targets[@]}"; do
    if ! grep -qx "$t" <<<"$installed"; then
        say "adding the Rust target $t"
        rustup target add "$t" >&2
    fi
done

venv="$ROOT/target/build-tools"
req="$ROOT/scripts/lib/build-tools.txt"
want="$(sha256sum "$req" | cut -d' ' -f1)"
have=""
[ -f "$venv/requirements.sha256" ] && have="$(cat "$venv/requirements.sha256")"
if [ ! -x "$venv/bin/cargo-zigbuild" ] || [ "$want" != "$have" ]; then
    say "creating target/build-tools from scripts/lib/build-tools.txt"
    rm -rf "$venv"
    "${PYTHON:-python3}" -m venv "$venv"
    "$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$req" >&2
    echo "$want" >"$venv/requirements.sha256"
fi
# zig itself on a fixed path (cargo-zigbuild's CARGO_ZIGBUILD_ZIG_PATH): found through
# `python -m ziglang`, cargo-zigbuild hands bindgen zig's include folders as relative paths,
# which fmi-sys's build script, run in another folder, cannot find.
if [ ! -x "$venv/bin/zig" ]; then
    zig="$("$venv/bin/python" -c 'import ziglang, os; print(os.path.join(os.path.dirname(ziglang.__file__), "zig"))')"
    ln -sfn "$zig" "$venv/bin/zig"
fi
[ -n "${BUILD_TOOLS_VERBOSE:-}" ] && say "ready: $venv/bin (cargo-zigbuild, python -m ziglang), x86_64-pc-windows-gnu, aarch64-unknown-linux-gnu"
exit 0

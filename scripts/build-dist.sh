#!/usr/bin/env bash
# Builds the Python distributions of tiretrac into target/dist/: the abi3 wheel
# (cp310-abi3, one wheel for CPython 3.10 and later on this platform) and the source
# distribution (sdist: the Rust workspace crates the extension needs, buildable with
# cargo and maturin). Earlier distributions there are removed first, so target/dist holds
# exactly one wheel and one sdist of the current version.
#
# Needs maturin (MATURIN, default: the one of the virtual environment VENV, default .venv,
# else maturin on the PATH), the ziglang package beside it, and cargo.
set -euo pipefail
cd "$(dirname "$0")/.."
venv="${VENV:-.venv}"
if [ -n "${MATURIN:-}" ]; then
  maturin="$MATURIN"
elif [ -x "$venv/bin/maturin" ]; then
  maturin="$venv/bin/maturin"
else
  maturin=maturin
fi
out=target/dist
rm -rf "$out"
mkdir -p "$out"
# Two calls, not `maturin build --sdist`: that builds the wheel from the unpacked sdist in a
# temporary directory with a target directory of its own (a full release build of every
# dependency each time); here the wheel reuses target/zig.
"$maturin" sdist --manifest-path crates/tiretrac-py/Cargo.toml --out "$out"
# The wheel for manylinux2014 (glibc 2.17 and later, not only the glibc of this machine):
# zig links it against the old glibc (maturin --zig, the ziglang package in the same
# environment as maturin), in a target directory of its own, since the zig linker changes
# the flags of every unit and would rebuild target/release for the other steps.
bin=$(dirname "$(command -v "$maturin")")
PATH="$bin:$PATH" CARGO_TARGET_DIR=target/zig "$maturin" build --release --zig \
  --compatibility manylinux2014 --manifest-path crates/tiretrac-py/Cargo.toml --out "$out"
ls -1 "$out"

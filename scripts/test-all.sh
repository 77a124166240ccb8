#!/usr/bin/env bash
# Runs every check of the project on a fresh machine: Rust formatting, lints, all tests,
# the no_std build of the core, a publish dry run of the crates, the Python wheel and sdist
# with the test suite, the documentation site, the wheel installed where no Rust is, the
# C ABI's example and the FMU (validated and simulated with FMPy).
# Needs only cargo, cc and python3 (>= 3.10) with pip; installs the Python tools into .venv.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n==> %s\n' "$*"; }

step "cargo fmt --check"
cargo fmt --all --check

step "layering of tiretrac-core (no circle, nine public traits, 25 root names, one list of models)"
python3 scripts/check-structure.py

step "cargo clippy (all targets, warnings are errors)"
cargo clippy --workspace --all-targets -- -D warnings

step "cargo test --workspace"
# Property tests run from a fixed seed so that CI is repeatable (failures found in longer
# campaigns are committed to tests/proptest-regressions/ and replayed first).
PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-20261213}" cargo test --workspace

step "tiretrac-core without default features (no_std, no std::error::Error)"
cargo build -p tiretrac-core --no-default-features
cargo build -p tiretrac-core --no-default-features --features simd

step "rustdoc (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc -p tiretrac-core --no-deps

step "crates: cargo publish --dry-run of the publishable crates (tiretrac-core, tiretrac-fit)"
# Packages each crate (its `include` list, licence texts, README) and builds the packaged
# sources on their own; `--workspace` lets tiretrac-fit resolve the unpublished
# tiretrac-core from the packaged one. --allow-dirty: the check is about packaging, not
# about the working tree's state.
# Cargo extracts the packaged crates into $CARGO_HOME/registry/src/<hash of the temporary
# registry's path>/<name>-<version> and reuses a directory that is already there: a
# previous run from the same path, on another commit with the same version, would be
# built instead of this tree (seen: sources from before a refactor failing to compile).
# Remove those extractions first; crates.io's own (`index.crates.io-*`) are left alone.
rm -rf "${CARGO_HOME:-$HOME/.cargo}"/registry/src/-*/tiretrac-core-* \
       "${CARGO_HOME:-$HOME/.cargo}"/registry/src/-*/tiretrac-fit-*
# For the same reason (a registry crate of a given version is taken to be immutable) the
# verification would link an earlier build of tiretrac-core 0.1.0 left in the target
# directory (seen: a method added since "not found"). The check builds in a target
# directory of its own, from which our two crates' artifacts are removed first; their
# dependencies stay built there.
publish_target=target/publish-check
rm -rf "$publish_target"/debug/.fingerprint/tiretrac-* "$publish_target"/debug/deps/*tiretrac_* \
       "$publish_target"/debug/build/tiretrac-*
CARGO_TARGET_DIR=$publish_target cargo publish --dry-run --workspace --allow-dirty --quiet

step "simulator examples (release): quarter car stops for every model at 1000 and 3000 N m (20 ms steps within 3 % of 1 ms), drives off at 300 N m without an Fx sign change, single-track step steer"
cargo build --release -p tiretrac-core --examples
stop_re='^stopped after ([0-9]+\.[0-9]+) m in [0-9]+\.[0-9]+ s$'
for model in $(cargo run -q --release -p tiretrac-core --example quarter_car -- --list-models); do
  for torque in 1000 3000; do
    fine=$(./target/release/examples/quarter_car --model "$model" --brake-torque "$torque" | tail -n 1)
    coarse=$(./target/release/examples/quarter_car --model "$model" --brake-torque "$torque" --dt 0.02 | tail -n 1)
    echo "quarter_car $model $torque N m: $fine; at dt = 0.02 s: $coarse"
    [[ "$fine" =~ $stop_re ]] || { echo "unexpected last line"; exit 1; }
    d_fine=${BASH_REMATCH[1]}
    [[ "$coarse" =~ $stop_re ]] || { echo "unexpected last line at dt = 0.02 s"; exit 1; }
    d_coarse=${BASH_REMATCH[1]}
    awk -v a="$d_fine" -v b="$d_coarse" 'BEGIN { e = (b - a) / a; if (e < 0) e = -e; exit !(e <= 0.03) }' \
      || { echo "stopping distance at dt = 0.02 s more than 3 % from dt = 0.001 s"; exit 1; }
  done
  # Exits 1 if Fx changes sign; the last line reports the drive-off.
  drive=$(./target/release/examples/quarter_car --model "$model" --drive-torque 300 --dt 0.02 | tail -n 2)
  echo "quarter_car $model drive-off 300 N m at dt = 0.02 s: ${drive//$'\n'/; }"
  [[ "$drive" =~ Fx\ sign\ changes:\ 0$'\n'reached\ [0-9]+\.[0-9]+\ m/s\ after\ [0-9]+\.[0-9]+\ m\ in\ [0-9]+\.[0-9]+\ s$ ]] || { echo "unexpected drive-off"; exit 1; }
  ./target/release/examples/single_track --model "$model" | tail -n 1
done

if [ -f crates/tiretrac-py/pyproject.toml ]; then
  step "Python: venv, wheel, pytest"
  venv=.venv
  [ -x "$venv/bin/python" ] || python3 -m venv "$venv"
  "$venv/bin/python" -m pip install --quiet --upgrade pip
  # pandas and xarray are optional for users; installed here so that the table
  # conversions (to_pandas, to_xarray) are tested. dask.distributed likewise, so that
  # the scale-out example of tiretrac.fitting runs on a LocalCluster (about 1.5 s).
  # The documentation tools (as scripts/build-docs.sh pins them) also for pytest:
  # tests/test_api_reference.py builds the API reference and checks every public name.
  # ziglang: the linker of the manylinux2014 wheel (scripts/build-dist.sh).
  "$venv/bin/python" -m pip install --quiet "maturin>=1.5,<2" "ziglang>=0.13" "numpy>=1.21" "pytest>=7" matplotlib \
    "pandas>=1.5,<4" "xarray>=2023.1" "dask[distributed]>=2023.1" \
    "mkdocs>=1.6,<2" "mkdocstrings[python]>=0.26,<2" "pymdown-extensions>=10,<11"
  # The distributions (abi3 wheel, sdist) into target/dist; the tests run the wheel a user
  # installs (uninstalled first: pip keeps an installed wheel of the same version).
  VENV="$venv" bash scripts/build-dist.sh
  ls target/dist/*.whl | grep -q 'manylinux_2_17_' || { echo "the wheel is not manylinux2014"; exit 1; }
  "$venv/bin/python" -m pip uninstall --quiet --yes tiretrac
  "$venv/bin/python" -m pip install --quiet target/dist/tiretrac-*.whl
  # JAX (CPU) and PyTorch, optional for users, so that tiretrac.jax and tiretrac.torch
  # are tested (test_jax.py, test_torch.py, examples/python/fit_jax.py). PyPI's torch for
  # Linux x86-64 brings the CUDA libraries (3.3 GB to download, 5.7 GB installed); uv
  # fetches them in parallel: 66 s from a cold cache here, against 374 s for pip.
  "$venv/bin/python" -m pip install --quiet "uv>=0.5"
  "$venv/bin/uv" pip install --quiet --python "$venv/bin/python" "jax[cpu]>=0.4.34" "torch>=2.0"
  "$venv/bin/python" -m pytest -q crates/tiretrac-py/tests

  step "documentation site (mkdocs --strict: warnings are errors; rustdoc copied in)"
  untracked_docs() { git ls-files --others -- docs | sort; }  # ignored files included
  docs_before=$(untracked_docs)
  VENV="$venv" bash scripts/build-docs.sh
  [ "$(untracked_docs)" = "$docs_before" ] || {
    echo "the documentation build wrote into docs/:"; diff <(echo "$docs_before") <(untracked_docs); exit 1; }

  step "wheel without Rust: fresh venv, no cargo on the PATH, smoke test; the wheel again from the sdist"
  smoke="$PWD/target/smoke-venv"
  bare="$smoke/bin:/usr/bin:/bin"
  rm -rf "$smoke" target/sdist-wheel
  python3 -m venv "$smoke"
  if env PATH="$bare" sh -c 'command -v cargo || command -v rustc'; then
    echo "cargo or rustc is on the PATH of the smoke test"; exit 1
  fi
  # The README's install line, then the smoke test from outside the source tree.
  env PATH="$bare" python -m pip install --quiet target/dist/tiretrac-*.whl
  (cd "$smoke" && env PATH="$bare" python "$OLDPWD/scripts/smoke-wheel.py")
  # pip builds the sdist's wheel in a directory of its own; with the workspace's target
  # directory cargo reuses every unit whose sources and manifests are the same, and a file
  # missing from the sdist fails the build.
  CARGO_TARGET_DIR="$PWD/target" "$venv/bin/python" -m pip wheel --quiet --no-deps \
    --no-build-isolation --wheel-dir target/sdist-wheel target/dist/tiretrac-*.tar.gz
  env PATH="$bare" python -m pip install --quiet --force-reinstall --no-deps target/sdist-wheel/tiretrac-*.whl
  (cd "$smoke" && env PATH="$bare" python "$OLDPWD/scripts/smoke-wheel.py")
fi
step "C ABI: the C example against libtiretrac.a and libtiretrac.so equals the Rust API's output"
# The header's freshness is the test `header` of tiretrac-capi (cargo test above). The
# reference is the Rust API in the dev profile (built by cargo test above; a release
# build would compile cbindgen, a dev-dependency, again), the C side the release library.
cargo build -p tiretrac-capi --example capi_reference
cargo build --release -p tiretrac-capi
capi=crates/tiretrac-capi
cc -std=c99 -Wall -Wextra -Werror -I "$capi/include" "$capi/examples/c/evaluate.c" \
  target/release/libtiretrac.a -lm -lpthread -ldl -o target/release/evaluate-c-static
cc -std=c99 -Wall -Wextra -Werror -I "$capi/include" "$capi/examples/c/evaluate.c" \
  -L target/release -ltiretrac -o target/release/evaluate-c-shared
./target/debug/examples/capi_reference c-example > target/release/evaluate-c.expected
./target/release/evaluate-c-static | diff target/release/evaluate-c.expected -
LD_LIBRARY_PATH=target/release ./target/release/evaluate-c-shared | diff target/release/evaluate-c.expected -
tail -n 2 target/release/evaluate-c.expected

step "FMU: build target/fmu/tiretrac_wheel.fmu, fmpy.validate_fmu, simulate against the Rust Wheel"
bash scripts/build-fmu.sh
venv=.venv
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/python" -m pip install --quiet "fmpy>=0.3.20,<0.4" "numpy>=1.21"
"$venv/bin/python" "$capi/fmu/check_fmu.py" target/fmu/tiretrac_wheel.fmu target/debug/examples/capi_reference

step "no_std proof: #![no_std] staticlib consumer with its own panic handler, linked from C"
bash tests/no-std-consumer/check.sh

step "fuzz target: replay seeds and corpus, cargo-fuzz build (stable, -s none), bounded run"
FUZZ_SECONDS="${FUZZ_SECONDS:-60}" bash fuzz/ci.sh

step "all checks passed"

#!/usr/bin/env bash
# The package as a user gets it (`pipx install .`): build the wheel, install it into a fresh
# venv outside the checkout, and run the product from a folder outside it. Any failure fails.
# Needs the checkout's .venv (make setup) for the interpreter and the versions tested there.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
started=$SECONDS
work="$(mktemp -d "${TMPDIR:-/tmp}/parsec-wheel.XXXXXX")"
trap 'rm -rf "$work"' EXIT
case "$work" in "$repo"/*) echo "installed-wheel check: $work is inside the checkout" >&2; exit 1;; esac
step() { echo "installed-wheel check [$((SECONDS - started)) s]: $*"; }
# pip's configured local indexes that this machine lacks make one warning line per package
quiet_pip() { "$@" 2> >(grep -v '^WARNING: Location .* is ignored' >&2); }

dev_python="$repo/.venv/bin/python"
quiet_pip "$dev_python" -m pip wheel -q --no-deps -w "$work/dist" "$repo"
wheel=("$work"/dist/parsec_tui-*.whl)
step "built $(basename "${wheel[0]}") ($(unzip -Z1 "${wheel[0]}" | wc -l) files, $(du -k "${wheel[0]}" | cut -f1) kB)"

# The interpreter set-up chose, and the versions `make test` just passed with (pip's cache
# has their wheels, so nothing is downloaded again); no .pyc compiling for a one-off venv.
"$("$dev_python" -c 'import sys; print(sys._base_executable)')" -m venv "$work/venv"
"$dev_python" -m pip freeze --exclude-editable | grep -v ' @ ' > "$work/tested-versions.txt"
quiet_pip "$work/venv/bin/python" -m pip install -q --disable-pip-version-check --no-compile \
    -c "$work/tested-versions.txt" "${wheel[0]}"
step "installed into a fresh venv"

# From outside the checkout, with nothing of the user's: fresh data, cache and config dirs
# (so WordNet is built on first use, as on a new machine).
cd "$work"
unset PYTHONPATH PARSEC_CACHE_DIR PARSEC_VOSK_MODEL
export XDG_DATA_HOME="$work/home/data" XDG_CACHE_HOME="$work/home/cache" XDG_CONFIG_HOME="$work/home/config"
bin="$work/venv/bin"
step "$("$bin/parsec-tui" --version); python -m parsec_tui: $("$bin/python" -m parsec_tui --version)"
"$bin/python" - <<'PY'
import sys

import parsec_tui
from parsec_tui.resources import data_root, models_dir, scenarios_dir

# the installed copy with its own data, not the checkout's
for path in (parsec_tui.__file__, data_root()):
    assert str(path).startswith(sys.prefix), f"{path} is not inside {sys.prefix}"
assert (models_dir() / "package.xml").is_file() and (scenarios_dir() / "handoff.yaml").is_file()
PY
"$bin/parsec-tui" ask handoff "keep the cup upright" --simulate --json > ask.json
"$bin/python" -c 'import json, sys; r = json.load(open("ask.json")); sys.exit(not r["found"])'
step "ask handoff: found $("$bin/python" -c 'import json; print(json.load(open("ask.json"))["constraint"])')"
test -f "$XDG_DATA_HOME/parsec-tui/nltk_data/corpora/wordnet/lexnames"  # built on first use
"$bin/parsec-tui" run pouring --simulate --explanation "pour it into the bowl" --json > run.json
"$bin/python" -c 'import json, sys; r = json.load(open("run.json")); sys.exit(not r["repaired"])'
step "run pouring: repaired; passed"

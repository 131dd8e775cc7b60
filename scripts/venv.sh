# Sourced by scripts/demo.sh and scripts/test.sh (bash): makes sure the
# project's virtual environment exists and puts it first on PATH. The
# system's Python and its pip are never changed: everything is installed
# into the environment, which PEP 668 ("externally-managed-environment",
# Debian 12, Ubuntu 23.04 and later) allows.
#
# Where: $JERKPLAN_VENV, default .venv at the repository root (git-ignored).
# Which Python: $PYTHON, default python3 (3.9 or later).
#
# How, most robust first:
#   1. `python3 -m venv`: works wherever the venv module comes with pip
#      (python.org, pyenv, Homebrew, Debian/Ubuntu with python3-venv).
#   2. Debian and Ubuntu without python3-venv: `venv` itself is there but
#      ensurepip is not, so the environment is made `--without-pip` and pip
#      is bootstrapped into it from PyPI's pip wheel (its SHA-256 checked
#      against PyPI's index), run straight from the wheel as get-pip does.
#      The system's pip, if any, is not used: its version is unknown (and on
#      Debian it refuses to run in some configurations).
# A broken or half-made environment (no working bin/python, or no pip in
# it) is made again.

jerkplan_venv() {
  local py="${PYTHON:-python3}"
  local venv="${JERKPLAN_VENV:-.venv}"
  if ! command -v "$py" >/dev/null 2>&1; then
    echo "error: $py not found (set PYTHON to a Python 3.9+ interpreter)" >&2
    return 1
  fi
  if ! "$py" -c 'import sys; sys.exit(sys.version_info < (3, 9))'; then
    echo "error: $("$py" --version 2>&1) is too old: jerkplan needs Python 3.9 or later" >&2
    return 1
  fi
  if ! { "$venv/bin/python" -c '' && "$venv/bin/python" -m pip --version; } >/dev/null 2>&1; then
    echo "== Python environment: creating $venv with $("$py" --version 2>&1) ($(command -v "$py"))"
    rm -rf "$venv"
    if ! "$py" -m venv "$venv" >/dev/null 2>&1; then
      rm -rf "$venv"
      echo "   ($py -m venv failed: no ensurepip, e.g. Debian/Ubuntu without python3-venv;"
      echo "    creating it without pip and bootstrapping pip from PyPI into it)"
      "$py" -m venv --without-pip "$venv"
      "$venv/bin/python" - "$venv" <<'EOF'
# Fetch the newest pip wheel listed by PyPI's JSON API, check its SHA-256,
# and run pip from the wheel to install that same wheel into this venv.
import hashlib, json, os, subprocess, sys, tempfile, urllib.parse, urllib.request

index = os.environ.get("JERKPLAN_PYPI_JSON", "https://pypi.org/pypi/pip/json")
with urllib.request.urlopen(index, timeout=60) as r:
    meta = json.load(r)
wheels = [u for u in meta["urls"] if u["packagetype"] == "bdist_wheel"]
if not wheels:
    sys.exit("error: PyPI lists no pip wheel")
w = wheels[0]
# A mirror may list the file relative to the index page.
with urllib.request.urlopen(urllib.parse.urljoin(index, w["url"]), timeout=120) as r:
    data = r.read()
if hashlib.sha256(data).hexdigest() != w["digests"]["sha256"]:
    sys.exit("error: the pip wheel's SHA-256 does not match PyPI's")
with tempfile.TemporaryDirectory() as d:
    whl = os.path.join(d, w["filename"])
    with open(whl, "wb") as f:
        f.write(data)
    subprocess.run(
        [sys.executable, os.path.join(whl, "pip"), "install", "--quiet", "--no-index", whl],
        check=True,
    )
EOF
    fi
  fi
  # What `activate` does, without its prompt handling (and safe under set -u).
  VIRTUAL_ENV="$(cd "$venv" && pwd)"
  export VIRTUAL_ENV
  export PATH="$VIRTUAL_ENV/bin:$PATH"
  unset PYTHONHOME
}

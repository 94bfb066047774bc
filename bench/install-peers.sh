#!/usr/bin/env bash
# Installs the peers of `cargo bench -p geom --bench jacobi` (Debian bookworm, run as root):
#   - a venv at bench/.venv (or $VENV) with numpy, scipy (SuperLU), pypardiso (MKL PARDISO) and
#     scikit-sparse 0.4.12 (CHOLMOD) built against Debian's SuiteSparse;
#   - OpenBLAS (libopenblas0-pthread), which becomes the libblas.so.3 alternative CHOLMOD links;
#   - Surface Evolver (evolver-nox).
# A peer that cannot be installed is reported as skipped with its reason; the script still exits 0.
# Afterwards: PYTHON=bench/.venv/bin/python cargo bench -p geom --bench jacobi
set -u
here="$(cd "$(dirname "$0")" && pwd)"
venv="${VENV:-$here/.venv}"
python="${PYTHON_FOR_VENV:-python3}"
status=()
report() { status+=("$1"); echo "== $1"; }

if apt-get install -y --no-install-recommends libsuitesparse-dev libopenblas0-pthread evolver-nox >/tmp/install-peers-apt.log 2>&1 \
    || { apt-get update >/dev/null 2>&1 && apt-get install -y --no-install-recommends libsuitesparse-dev libopenblas0-pthread evolver-nox >/tmp/install-peers-apt.log 2>&1; }; then
  report "apt: libsuitesparse-dev libopenblas0-pthread evolver-nox installed"
else
  report "apt: failed (see /tmp/install-peers-apt.log); CHOLMOD and Surface Evolver may be skipped"
fi

if [ ! -x "$venv/bin/python" ]; then
  "$python" -m venv "$venv" || { report "venv: cannot create $venv with $python; all Python peers skipped"; printf '%s\n' "${status[@]}"; exit 0; }
fi
pip() { "$venv/bin/python" -m pip --disable-pip-version-check -q "$@"; }
pip install --upgrade pip >/dev/null 2>&1

if pip install numpy scipy; then report "numpy + scipy (SuperLU): installed"; else report "numpy + scipy: skipped (pip install failed); every Python peer skipped"; fi
if pip install pypardiso; then report "pypardiso (MKL PARDISO): installed"; else report "pypardiso: skipped (pip install failed)"; fi
# The newest scikit-sparse expects CHOLMOD 5; bookworm ships SuiteSparse 5.12 (CHOLMOD 3), which
# 0.4.12 compiles against with Cython < 3.1 and the system headers.
if pip install "cython<3.1" setuptools wheel \
    && CFLAGS="-I/usr/include/suitesparse" pip install --no-build-isolation --no-deps "scikit-sparse==0.4.12"; then
  report "scikit-sparse 0.4.12 (CHOLMOD): installed"
else
  report "scikit-sparse: skipped (build against Debian SuiteSparse failed)"
fi
echo "BLAS behind libblas.so.3 (what CHOLMOD calls): $(readlink -f /usr/lib/"$(uname -m)"-linux-gnu/libblas.so.3 2>/dev/null || echo unknown)"
command -v evolver-nox-d >/dev/null && report "Surface Evolver: $(command -v evolver-nox-d)" || report "Surface Evolver: skipped (evolver-nox-d not found)"
printf '%s\n' "${status[@]}"

#!/usr/bin/env bash
# One trial of docs/studies/2026-12-22-low-friction.md: fit learn.h5 (swerve generate
# grids/learn.toml -o learn.h5) under the current environment (the knobs of
# experiment-hooks.patch), replay the fit on grids/learn.toml's training scenarios with
# the optimiser's references cached in learn.cache, and print one row of the table.
# Run it in a work directory holding learn.h5:
#   SWERVE_XDLOW=1.25 SWERVE_XBR=1.0,1.04 path/to/exp.sh TAG
set -euo pipefail
tag=$1; shift
ROOT=$(cd "$(dirname "$0")/../../../.." && pwd)
S="$ROOT/${BUILD_DIR:-build}/cli/swerve"
mkdir -p exp
"$S" fit learn.h5 -o "exp/$tag.fll" --quiet "$@" > "exp/$tag.fit.txt"
"$S" replay "exp/$tag.fll" "$ROOT/grids/learn.toml" -o "exp/$tag.h5" --cache learn.cache --threads 2 --quiet > "exp/$tag.rep.txt"
/usr/bin/python3 - "exp/$tag.h5" "$tag" <<'PY'
import h5py, sys, numpy as np
S = h5py.File(sys.argv[1])['summary'][()]
name = lambda x: x.decode() if isinstance(x, bytes) else x
opt = S['optimiser_success'].astype(bool); fz = S['fuzzy_success'].astype(bool); br = S['brake_success'].astype(bool)
per = []
for s in ['dry', 'wet', 'snow', 'ice']:
    m = np.array([name(x) == s for x in S['surface']])
    per.append(f"{s} {np.sum(fz & opt & m)}/{np.sum(opt & m)}")
sw = opt & fz & ~br  # the swerves both solve
ratio = np.median(S['fuzzy_peak_ay_mps2'][sw] / S['optimiser_peak_ay_mps2'][sw]) if sw.any() else float('nan')
print(f"{sys.argv[2]:14s} fuzzy {fz.sum():3d}  of opt {np.sum(fz & opt)}/{opt.sum()}  {'  '.join(per)}  brake {np.sum(fz & br)}/{br.sum()}  ratio {ratio:.3f}")
PY

"""Reading and analysing the outputs of examples/shear_thickening/in.shear:
wall stress time series, fluid velocity profile, cluster size distribution and
cluster snapshots. Every reader fails with a clear message on malformed input."""
import math
import os

import numpy as np

from .lammps import BadInput, read_rows


def read_stress(path):
    """stress.dat of in.shear: columns step strain sigma sweeps min_gap largest spanning
    n_avg w_avg (the cluster columns may be absent in older files)."""
    rows = read_rows(path)
    width = min(len(r) for r in rows)
    if width < 5:
        raise BadInput(f"{path}: expected at least 5 columns (step strain sigma sweeps min_gap), got {width}")
    return np.array([r[:width] for r in rows])


def read_chunks(path):
    """Last block of a fix ave/chunk file with one value: array of (coord, count, value)."""
    blocks, block = [], None
    for r in read_rows(path):
        if len(r) == 3:
            block = []
            blocks.append(block)
        elif len(r) == 4 and block is not None:
            block.append(r[1:])
        else:
            raise BadInput(f"{path}: not a fix ave/chunk file with one value per chunk")
    if not blocks or not blocks[-1]:
        raise BadInput(f"{path}: no chunk block")
    return np.array(blocks[-1])


def read_vector_blocks(path):
    """Blocks of a fix ave/time mode vector file: list of (step, array of rows)."""
    out, current, left = [], None, 0
    for r in read_rows(path):
        if left == 0:
            if len(r) != 2:
                raise BadInput(f"{path}: expected a 'step rows' header line, got {r}")
            current = (int(r[0]), [])
            out.append(current)
            left = int(r[1])
        else:
            current[1].append(r[1:])
            left -= 1
    if not out:
        raise BadInput(f"{path}: no blocks")
    return [(s, np.array(b)) for s, b in out]


def read_sweep(path):
    """The points of a tools/shear_sweep table (sweep.dat): dicts with f0,
    gamma_star, sigma_star, eta_r, se and, where present, largest (cluster)
    and big (fraction of solids in clusters of two or more)."""
    if not os.path.exists(path):
        raise BadInput(f"{path}: no such file")
    rows = []
    for number, line in enumerate(open(path), 1):
        if line.startswith("#") or not line.strip():
            continue
        try:
            p = [float(w) for w in line.split()]
        except ValueError:
            raise BadInput(f"{path}:{number}: not numbers") from None
        if len(p) < 5:
            raise BadInput(f"{path}:{number}: {len(p)} columns, a sweep point has at least 5")
        row = dict(f0=p[0], gamma_star=p[1], sigma_star=p[2], eta_r=p[3], se=p[4])
        if len(p) >= 8:
            row.update(largest=p[5], big=p[7])
        rows.append(row)
    if not rows:
        raise BadInput(f"{path}: no sweep points")
    return rows


def mean_and_error(values):
    """Mean of independent values and its standard error."""
    values = np.asarray(values, float)
    return float(values.mean()), float(values.std(ddof=1) / math.sqrt(len(values)))


def block_means(values, nblock):
    """The means of nblock consecutive blocks of values."""
    return np.array([b.mean() for b in np.array_split(np.asarray(values, float), nblock)])


def block_mean(values, nblock=5):
    """Mean and its standard error from nblock consecutive blocks."""
    if len(values) < nblock:
        raise BadInput(f"only {len(values)} samples for {nblock} blocks: run longer")
    return mean_and_error(block_means(values, nblock))


def shear_rate(y, vx, ly, fraction=0.75):
    """Slope of vx(y) fitted over the central `fraction` of the channel."""
    lo, hi = 0.5 * (1 - fraction) * ly, 0.5 * (1 + fraction) * ly
    keep = (y > lo) & (y < hi)
    if keep.sum() < 3:
        raise BadInput("fewer than 3 profile layers in the fit window")
    slope, offset = np.polyfit(y[keep], vx[keep], 1)
    return float(slope), float(offset), (lo, hi)


def viscosity(stress, profile, eta, ly, skip):
    """Relative viscosity sigma/(eta gammadot_eff) with its standard error."""
    keep = stress[:, 1] >= skip
    if keep.sum() == 0:
        raise BadInput(f"no stress samples after strain {skip}")
    sigma, se = block_mean(stress[keep, 2])
    slope, _, _ = shear_rate(profile[:, 0], profile[:, 2], ly)
    return dict(sigma=sigma, sigma_se=se, shear_rate=slope, eta_r=sigma / (eta * slope),
                eta_r_se=se / (eta * slope))


def _dump_lines(path):
    """The lines of a dump custom file and where its snapshots start."""
    if not os.path.exists(path):
        raise BadInput(f"{path}: no such file")
    lines = open(path).read().splitlines()
    starts = [k for k, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP")]
    if not starts:
        raise BadInput(f"{path}: not a LAMMPS dump")
    return lines, starts


def _dump_snapshot(path, lines, k):
    """The snapshot starting at line k: (step, dict column -> array, box)."""
    try:
        step, n = int(lines[k + 1]), int(lines[k + 3])
        box = [[float(v) for v in lines[k + 5 + d].split()[:2]] for d in range(3)]
        cols = lines[k + 8].split()[2:]
        data = np.array([[float(v) for v in l.split()] for l in lines[k + 9:k + 9 + n]])
    except (IndexError, ValueError):
        raise BadInput(f"{path}: malformed snapshot at line {k + 1}")
    if data.shape != (n, len(cols)):
        raise BadInput(f"{path}: truncated snapshot at step {step}")
    return step, {c: data[:, i] for i, c in enumerate(cols)}, box


def read_dump_frames(path):
    """Every snapshot of a dump custom file, in order: (step, dict column ->
    array, box [[lo, hi] x 3])."""
    lines, starts = _dump_lines(path)
    for k in starts:
        yield _dump_snapshot(path, lines, k)


def read_dump_last(path):
    """Last snapshot of a dump custom file: dict column -> array, the box, the step
    (only that snapshot is parsed)."""
    lines, starts = _dump_lines(path)
    step, snap, box = _dump_snapshot(path, lines, starts[-1])
    return snap, box, step

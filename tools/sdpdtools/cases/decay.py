"""Shared machinery of the viscous decay cases (Taylor-Green 2D, shear wave 3D):
run a resolution series, fit the exponential decay rate of the mode amplitude,
compare with the analytic rate the input writes next to it (column 3 of
amplitude.dat), and check convergence with resolution."""
import os
import numpy as np

from ..lammps import run, read_fix_ave_time
from ..report import save_png


def fitted_rate(path, skip_fraction=0.1):
    """Decay rate of ln A(t) by a least-squares line after the first 10 % (sound
    transient); returns (fitted, analytic, t, A)."""
    data = read_fix_ave_time(path)
    t, amp = data[:, 1], data[:, 2]
    analytic = data[0, 3] if data.shape[1] > 3 else float("nan")
    keep = (t >= skip_fraction * t[-1]) & (amp > 0)
    slope, _ = np.polyfit(t[keep], np.log(amp[keep]), 1)
    return -slope, analytic, t, amp


def series(case, script, resolutions, workroot, extra=None):
    """Run each resolution; return a list of dicts n, rate, analytic, error_pct, t, amp."""
    out = []
    for n in resolutions:
        wd = os.path.join(workroot, f"n{n}")
        run(script, wd, dict(n=n, **(extra or {})))
        rate, analytic, t, amp = fitted_rate(os.path.join(wd, "amplitude.dat"))
        err = 100 * abs(rate - analytic) / analytic
        out.append(dict(n=n, rate=rate, analytic=analytic, error_pct=err, t=t, amp=amp))
        print(f"  {case} n = {n}: fitted rate {rate:.6g}, analytic {analytic:.6g} ({err:.3g}%)",
              flush=True)
    return out


def verdicts(case, results, v, limit_pct):
    """Finest-resolution error within limit_pct and errors decreasing with resolution."""
    last = results[-1]
    v.check(case, last["rate"], last["analytic"], limit_pct, what=f"decay rate at n={last['n']}")
    if len(results) > 1:
        v.check_decreasing(case, [r["error_pct"] for r in results])


def plot(path, results, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for r in results:
        a1.semilogy(r["t"], r["amp"] / r["amp"][0], ".", ms=3, label=f"n={r['n']}")
    last = results[-1]
    a1.semilogy(last["t"], np.exp(-last["analytic"] * (last["t"] - last["t"][0])), "k-", lw=1,
                label="analytic")
    a1.set_xlabel("t")
    a1.set_ylabel("A(t)/A(0)")
    a1.legend()
    a2.loglog([r["n"] for r in results], [r["error_pct"] for r in results], "o-")
    a2.set_xlabel("resolution n")
    a2.set_ylabel("decay-rate error (%)")
    a2.grid(True, which="both", alpha=0.3)
    fig.suptitle(title)
    save_png(fig, path)

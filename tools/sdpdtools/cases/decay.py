"""Shared machinery of the viscous decay cases (Taylor-Green 2D, shear wave 3D):
run a resolution series, fit the exponential decay rate of the mode amplitude,
compare with the analytic rate and check convergence."""
import os
import numpy as np

from ..lammps import TOP, run, read_fix_ave_time


def fitted_rate(path, skip_fraction=0.1):
    """Decay rate of ln A(t) by a least-squares line, after the first 10 % (sound transient)."""
    data = read_fix_ave_time(path)
    t, amp = data[:, 1], data[:, 2]
    keep = (t >= skip_fraction * t[-1]) & (amp > 0)
    slope, _ = np.polyfit(t[keep], np.log(amp[keep]), 1)
    return -slope, t, amp


def series(case, script, resolutions, workroot, analytic_rate, extra=None):
    """Run each resolution; return list of (n, rate, t, amp)."""
    out = []
    for n in resolutions:
        wd = os.path.join(workroot, f"n{n}")
        run(script, wd, dict(n=n, **(extra or {})))
        rate, t, amp = fitted_rate(os.path.join(wd, "amplitude.dat"))
        out.append((n, rate, t, amp))
        print(f"  {case} n = {n}: fitted rate {rate:.6g}, analytic {analytic_rate:.6g}", flush=True)
    return out


def verdicts(case, results, analytic_rate, v, limit_pct):
    """Finest-resolution error within limit_pct and errors decreasing with resolution."""
    errors = [100 * abs(r - analytic_rate) / analytic_rate for _, r, _, _ in results]
    n, rate = results[-1][0], results[-1][1]
    v.check(case, rate, analytic_rate, limit_pct, what=f"decay rate at n={n}")
    if len(results) > 1:
        v.check_decreasing(case, errors)
    return errors


def plot(path, case, results, analytic_rate, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for n, rate, t, amp in results:
        a1.semilogy(t, amp / amp[0], ".", ms=3, label=f"n={n}")
    t = results[-1][2]
    a1.semilogy(t, np.exp(-analytic_rate * (t - t[0])), "k-", lw=1, label="analytic")
    a1.set_xlabel("t")
    a1.set_ylabel("A(t)/A(0)")
    a1.legend()
    ns = np.array([r[0] for r in results], float)
    errs = np.array([abs(r[1] - analytic_rate) / analytic_rate * 100 for r in results])
    a2.loglog(ns, errs, "o-")
    a2.set_xlabel("particles per side n")
    a2.set_ylabel("decay-rate error (%)")
    a2.grid(True, which="both", alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def results_dir(case):
    return os.path.join(TOP, "examples", "validation", case, "results")

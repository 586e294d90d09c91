"""The one-line verdict every validation case prints, and result files."""
import os
import time

from .lammps import TOP


def results_dir(case):
    """examples/validation/CASE/results/, created if missing: where a full case
    writes its numbers and plots (committed)."""
    path = os.path.join(TOP, "examples", "validation", case, "results")
    os.makedirs(path, exist_ok=True)
    return path


def save_png(fig, path):
    """Write a matplotlib figure as the cases' PNGs are written, and free it."""
    import matplotlib.pyplot as plt
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_table(path, header, rows, first=".6g"):
    """A results table: the header as one # line, then each row's numbers to 6
    digits (the first column in the format first)"""
    with open(path, "w") as f:
        f.write(f"# {header}\n")
        for row in rows:
            f.write(" ".join([f"{row[0]:{first}}"] + [f"{x:.6g}" for x in row[1:]]) + "\n")


def write_summary(path, case, check_lines):
    """summary.txt of a full case: a new header line, the notes (# lines) of the
    file there kept below it (its old header replaced), then the check lines."""
    notes = []
    if os.path.exists(path):
        with open(path) as f:
            notes = [l.rstrip("\n") for l in f if l.startswith("#") and not l.startswith("# tools/validate")]
    header = f"# tools/validate {case}  ({time.strftime('%Y-%m-%d')}, {os.uname().machine}, {os.cpu_count()} cores)"
    with open(path, "w") as f:
        f.write("\n".join([header, *notes, *check_lines]) + "\n")


class Verdicts:
    def __init__(self):
        self.lines = []
        self.failed = 0

    def check(self, case, measured, reference, limit_pct, what="", error_pct=None, fmt=".6g"):
        """CASE: measured X, reference Y, error Z% (limit L%) PASS|FAIL"""
        if error_pct is None:
            error_pct = 100.0 * abs(measured - reference) / abs(reference)
        ok = error_pct <= limit_pct
        return self._record(case, what, ok, f"measured {measured:{fmt}}, reference {reference:{fmt}}, "
                                            f"error {error_pct:.3g}% (limit {limit_pct:g}%)")

    def check_abs(self, case, measured, limit, what=""):
        """For quantities whose reference is 0: measured X, reference 0, limit L."""
        ok = abs(measured) <= limit
        return self._record(case, what, ok, f"measured {measured:.4g}, reference 0, error {abs(measured):.4g} "
                                            f"(limit {limit:.3g})")

    def _record(self, case, what, ok, figures):
        """Print and keep the line 'CASE WHAT: FIGURES PASS|FAIL'; returns ok"""
        self.failed += not ok
        line = f"{case}{' ' + what if what else ''}: {figures} {'PASS' if ok else 'FAIL'}"
        print(line, flush=True)
        self.lines.append(line)
        return ok

    def write(self, path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write("\n".join(self.lines) + "\n")

    def check_decreasing(self, case, errors_pct, what="convergence", slack=1.05):
        """Errors must not grow under refinement (within a 5 % slack for round-off)."""
        ok = all(e2 <= e1 * slack for e1, e2 in zip(errors_pct, errors_pct[1:]))
        seq = " > ".join(f"{e:.3g}%" for e in errors_pct)
        return self._record(case, what, ok, f"measured errors {seq}, reference decreasing")

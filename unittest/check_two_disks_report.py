"""two_disks (M1) reported again from its committed trajectories: every study
takes each run's Stokes reference from its results file instead of solving it
again from the six digits there, so it writes every .dat file byte for byte as
committed and solves nothing (no reference cache appears); and full()'s check
lines are those of the committed summary.txt (numbers to 1e-5).
Arguments: tools folder, scratch folder.
Prints "two_disks_report: OK" when all hold."""
import filecmp
import glob
import os
import shutil
import sys

sys.path.insert(0, sys.argv[1])
from expectations import expect, finish, scratch_folder  # noqa: E402
from sdpdtools.cases import two_disks  # noqa: E402
from sdpdtools.report import Verdicts, results_dir  # noqa: E402

work = scratch_folder(sys.argv[2])
committed = results_dir(two_disks.NAME)
copy = os.path.join(work, "results")
shutil.copytree(committed, copy)
two_disks.results_dir = lambda case: copy     # the studies write into the copy
runs = os.path.join(work, "runs")

v = Verdicts()
two_disks.full(runs, v, committed=True)
two_disks.deep_start_study(runs, committed=True)
two_disks.tangential_study(runs, committed=True)
two_disks.lubrication_off_study(runs, committed=True)
for (start, box) in two_disks.RATE_RUNS:
    two_disks.reynolds_study(runs, box=box, committed=True, start=start)

dat = sorted(os.path.basename(p) for p in glob.glob(os.path.join(committed, "*.dat")))
changed = [name for name in dat if not filecmp.cmp(os.path.join(committed, name), os.path.join(copy, name),
                                                     shallow=False)]
expect(not changed, f"{len(dat)} trajectory files written again as committed (changed: {changed})")
solved = sorted(glob.glob(os.path.join(runs, "confined_*.dat")))
expect(not solved, f"no Stokes reference solved again ({[os.path.basename(p) for p in solved]})")
with open(os.path.join(committed, "summary.txt")) as f:
    summary = [line.rstrip("\n") for line in f if not line.startswith("#")]


def number(token):
    try:
        return float(token.rstrip("%,)"))
    except ValueError:
        return None


def same_line(got, want):
    """the same words, and numbers within 1e-5 (a reference read from six digits may move the sixth)"""
    a, b = got.split(), want.split()
    return len(a) == len(b) and all(x == y or (number(x) is not None and number(y) is not None and
                                                abs(number(x) - number(y)) <= 1e-5 * max(abs(number(x)), 1e-30))
                                    for x, y in zip(a, b))


differ = [(got, want) for got, want in zip(v.lines, summary) if not same_line(got, want)]
expect(len(v.lines) == len(summary) and not differ,
       f"full()'s {len(v.lines)} check lines are the committed summary's {len(summary)} (numbers to 1e-5)")
for got, want in differ:
    print(f"  got  {got}\n  want {want}")
finish("two_disks_report")

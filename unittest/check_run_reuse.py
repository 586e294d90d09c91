"""sdpdtools.lammps.run(reuse=True): a finished run of the same input with the
same variables is not run again; other variables, a different input or an
unfinished log run it (a variable passed with the input's index default is the
run without it), and so do an edited input, a data file (named by a
variable) whose content changed and a rebuilt lmp; a data file written again
with the same content does not, nor does moving the run folder with its data
file; a folder whose run is still active is refused; a finished run that a
run with other settings replaces is first copied to FOLDER.replaced-N.
Arguments: tools folder, lmp binary, scratch folder.
Prints "run_reuse: OK" when all hold."""
import glob
import os
import shutil
import sys

sys.path.insert(0, sys.argv[1])
from expectations import expect, finish, scratch_folder  # noqa: E402
from sdpdtools import lammps  # noqa: E402

os.environ["SDPD_LMP"] = sys.argv[2]
work = scratch_folder(sys.argv[3])


def drop_replaced():
    """Remove the FOLDER.replaced-N copies; return how many there were"""
    copies = glob.glob(work + ".replaced-*")
    for old in copies:
        shutil.rmtree(old)
    return len(copies)


drop_replaced()
script = os.path.join(work, "in.count")
with open(script, "w") as f:
    # every real run appends one line to runs.txt, so the number of lines counts them
    f.write('variable x index 1\nprint "x ${x}" append runs.txt screen no\n')


def runs():
    return len(open(os.path.join(work, "runs.txt")).read().splitlines())


lammps.run(script, work, dict(x=1), reuse=True)
lammps.run(script, work, dict(x=1), reuse=True)
expect(runs() == 1, f"same input and variables: {runs()} run(s) (1)")
lammps.run(script, work, {}, reuse=True)
lammps.run(script, work, dict(x="1"), reuse=True)
expect(runs() == 1, f"x passed with the input's default, or not at all, is one run: {runs()} run(s) (1)")
lammps.run(script, work, dict(x=2), reuse=True)
expect(runs() == 2, f"another value: {runs()} runs (2)")
kept = os.path.join(work + ".replaced-1", "runs.txt")
expect(os.path.exists(kept) and open(kept).read() == "x 1\n" and not os.path.exists(work + ".replaced-2"),
       "the finished run with x 1 is kept in FOLDER.replaced-1 before x 2 replaces it")
lammps.run(script, work, dict(x=2))
expect(runs() == 3, f"reuse off: {runs()} runs (3)")
with open(os.path.join(work, "log.lammps"), "a") as f:
    f.truncate(0)             # as if the run had been killed
lammps.run(script, work, dict(x=2), reuse=True)
expect(runs() == 4, f"unfinished log: {runs()} runs (4)")
# another live process (this one's parent) holds the folder: no run, a clear error
with open(os.path.join(work, "log.lammps.pid"), "w") as f:
    f.write(str(os.getppid()))
try:
    lammps.run(script, work, dict(x=3))
    refused = False
except RuntimeError as exc:
    refused = "still active" in str(exc)
expect(refused and runs() == 4, f"a run active in the folder: refused {refused}, {runs()} runs (4)")
# an empty pid file (a run killed while it wrote it) is stale, not a lock
with open(os.path.join(work, "log.lammps.pid"), "w") as f:
    f.write("")
lammps.run(script, work, dict(x=3))
expect(runs() == 5, f"an empty pid file: {runs()} runs (5)")
lammps.run(script, work, dict(x=3.0), reuse=True)
expect(runs() == 5, f"an int and a float of the same value are one run: {runs()} runs (5)")

# what the run depends on beyond its variables
def data_file(text):
    with open(os.path.join(work, "data.txt"), "w") as f:
        f.write(text)


data_file("one\n")
lammps.run(script, work, dict(x=4, data="data.txt"), reuse=True)
data_file("one\n")
lammps.run(script, work, dict(x=4, data="data.txt"), reuse=True)
expect(runs() == 6, f"the data file written again, same content: {runs()} runs (6)")
data_file("two\n")
lammps.run(script, work, dict(x=4, data="data.txt"), reuse=True)
expect(runs() == 7, f"the data file's content changed: {runs()} runs (7)")
with open(script, "a") as f:
    f.write("# edited\n")
lammps.run(script, work, dict(x=4, data="data.txt"), reuse=True)
expect(runs() == 8, f"the input edited: {runs()} runs (8)")
# the run folder moved with its data file (named by its absolute path): reused
moved = work + "-moved"
shutil.rmtree(moved, ignore_errors=True)
shutil.copytree(work, moved)
lammps.run(script, moved, dict(x=4, data=os.path.join(moved, "data.txt")), reuse=True)
moved_runs = len(open(os.path.join(moved, "runs.txt")).read().splitlines())
expect(moved_runs == 8, f"the run folder moved with its data file: {moved_runs} runs (8)")
lammps.run(script, work, dict(x=4, data=os.path.join(work, "data.txt")), reuse=True)
expect(runs() == 8, f"the data file by its absolute path: {runs()} runs (8)")
shutil.rmtree(moved)
rebuilt = os.path.join(work, "lmp")
shutil.copy2(sys.argv[2], rebuilt)
os.environ["SDPD_LMP"] = rebuilt
lammps.run(script, work, dict(x=4, data="data.txt"), reuse=True)
expect(runs() == 9, f"another lmp: {runs()} runs (9)")
lammps.run(script, work, dict(x=4, data="data.txt"), reuse=True)
os.utime(rebuilt, ns=(os.stat(rebuilt).st_atime_ns, os.stat(rebuilt).st_mtime_ns + 10 ** 9))
lammps.run(script, work, dict(x=4, data="data.txt"), reuse=True)
expect(runs() == 10, f"the same lmp unchanged, then rebuilt (newer): {runs()} runs (10)")
replaced = drop_replaced()
expect(replaced == 6, f"finished runs kept before they were replaced: {replaced} (6)")
finish("run_reuse")

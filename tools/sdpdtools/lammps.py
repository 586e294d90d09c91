"""Running LAMMPS (build/lmp) and reading what it writes."""
import hashlib
import os
import re
import shutil
import subprocess
import numpy as np

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def lmp_binary():
    """The lmp executable: $SDPD_LMP, else build/lmp (or $SDPD_BUILD_DIR/lmp)."""
    path = os.environ.get("SDPD_LMP") or os.path.join(
        os.environ.get("SDPD_BUILD_DIR", os.path.join(TOP, "build")), "lmp")
    if not os.access(path, os.X_OK):
        raise SystemExit(f"error: no LAMMPS executable at {path}: run tools/setup first "
                         "(or set SDPD_LMP)")
    return path


def mpirun_prefix(nprocs):
    if nprocs <= 1:
        return []
    mpirun = shutil.which("mpirun")
    if not mpirun:
        raise SystemExit("error: mpirun not found (Debian package openmpi-bin)")
    return [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)]


def run(script, workdir, variables=None, nprocs=1, log="log.lammps", timeout=None, reuse=False):
    """Run one LAMMPS input in workdir with -var NAME VALUE pairs; return the log text.
    reuse: return the log of a finished run in workdir of the same input with the
    same variables instead (LOG.key records them, see run_key) - for long
    validation runs; a finished run there with other settings (or another lmp)
    is copied aside first (keep_replaced), not overwritten."""
    os.makedirs(workdir, exist_ok=True)
    args = []
    for name, value in (variables or {}).items():
        args += ["-var", name, str(value)]
    logpath, keypath = os.path.join(workdir, log), os.path.join(workdir, log + ".key")
    key = run_key(script, variables or {}, workdir)
    if reuse and os.path.exists(keypath) and finished(logpath):
        if open(keypath).read() == key:
            return open(logpath).read()
        keep_replaced(workdir)
    pidpath = os.path.join(workdir, log + ".pid")
    guard_active_run(pidpath)
    if os.path.exists(keypath):
        os.remove(keypath)          # this run replaces the one it described
    cmd = mpirun_prefix(nprocs) + [lmp_binary(), "-in", os.path.abspath(script), "-log", log,
                                   "-echo", "none", "-screen", "none", "-nocite"] + args
    with open(pidpath, "w") as f:
        f.write(str(os.getpid()))
    try:
        proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout)
    finally:
        os.remove(pidpath)
    text = open(logpath).read() if os.path.exists(logpath) else ""
    if proc.returncode != 0 or "ERROR" in text:
        err = [l for l in text.splitlines() if "ERROR" in l]
        raise RuntimeError(f"LAMMPS failed in {workdir} ({' '.join(cmd)}):\n"
                           + "\n".join(err or [proc.stderr[-2000:]]))
    with open(keypath, "w") as f:
        f.write(key)
    return text


def keep_replaced(workdir):
    """Copy the folder of a finished run that is about to be replaced to
    WORKDIR.replaced-N (the first free N): a long validation run is not lost
    to a changed setting or a rebuilt lmp by mistake."""
    n = 1
    while os.path.exists(f"{workdir}.replaced-{n}"):
        n += 1
    shutil.copytree(workdir, f"{workdir}.replaced-{n}")
    print(f"note: the finished run in {workdir} has other settings or another lmp; "
          f"it is kept in {workdir}.replaced-{n} and run again", flush=True)


def _digest(path):
    with open(path, "rb") as f:
        return hashlib.sha1(f.read()).hexdigest()[:16]


def _canonical(value):
    """a variable's value as the key spells it: 60, 60.0 and "60" are one value"""
    try:
        return repr(float(value)) if not isinstance(value, bool) else str(value)
    except (TypeError, ValueError):
        return str(value)


def index_defaults(script):
    """The input's own values of its single-valued index variables
    (variable NAME index VALUE): -var NAME VALUE does not change the run."""
    defaults = {}
    for line in open(script):
        words = line.split("#", 1)[0].split()
        if len(words) == 4 and words[0] == "variable" and words[2] == "index":
            defaults[words[1]] = _canonical(words[3])
    return defaults


def run_key(script, variables, workdir):
    """What a run's result depends on: the input (path and text), the lmp
    executable (path, size and time of its build), the variables that differ
    from the input's own defaults, and every file a variable names (data
    files, relative to workdir as LAMMPS reads them) by its content and its
    place relative to workdir: a rebuilt lmp, an edited input or a regenerated
    data file that differs is run again; a variable passed with its default
    value is the run without it, and a run folder moved with its files keeps
    its key."""
    binary = lmp_binary()
    stat = os.stat(binary)
    parts = [os.path.relpath(os.path.abspath(script), TOP), _digest(script),
             f"{os.path.realpath(binary)}:{stat.st_size}:{stat.st_mtime_ns}"]
    defaults = index_defaults(script)
    for name, value in variables.items():
        path = os.path.join(workdir, value) if isinstance(value, str) else ""
        if os.path.isfile(path):     # by its place from the run folder: a moved folder keeps its key
            parts += ["-var", name, os.path.relpath(path, workdir), f"({_digest(path)})"]
        elif defaults.get(name) != _canonical(value):
            parts += ["-var", name, _canonical(value)]
    return " ".join(parts)


def guard_active_run(pidpath):
    """Refuse to start a run in a folder while another process still runs one
    there (pidpath, LOG.pid, names it): the new run would overwrite its output."""
    if not os.path.exists(pidpath):
        return
    try:
        pid = int(open(pidpath).read())
        if pid <= 0:                # kill(0, ...) would probe this process group
            return
        os.kill(pid, 0)
    except (OSError, ValueError):
        return                      # a stale or unreadable file of a run that was killed
    raise RuntimeError(f"a LAMMPS run is still active in {os.path.dirname(pidpath)} (process {pid}); "
                       "wait for it or stop it first")


def finished(logpath):
    """the LAMMPS log at logpath is that of a run that ended normally"""
    return os.path.exists(logpath) and "Total wall time" in open(logpath).read()


def thermo_blocks(logtext):
    """All thermo tables of a log, as lists of dicts column -> numpy array."""
    blocks, lines = [], logtext.splitlines()
    i = 0
    while i < len(lines):
        if lines[i].strip().startswith("Step") and re.match(r"^\s*Step\s", lines[i]):
            cols = lines[i].split()
            rows = []
            i += 1
            while i < len(lines):
                parts = lines[i].split()
                if len(parts) != len(cols):
                    break
                try:
                    rows.append([float(p) for p in parts])
                except ValueError:
                    break
                i += 1
            if rows:
                arr = np.array(rows)
                blocks.append({c: arr[:, k] for k, c in enumerate(cols)})
        else:
            i += 1
    return blocks


class BadInput(ValueError):
    """A LAMMPS output file that is missing or malformed."""


def read_rows(path):
    """Numeric rows of a LAMMPS output file (fix ave/time, ave/chunk, print), comment
    and blank lines skipped; a clear error for a missing file or a bad line."""
    if not os.path.exists(path):
        raise BadInput(f"{path}: no such file")
    rows = []
    with open(path) as f:
        for k, line in enumerate(f, 1):
            if line.startswith("#") or not line.strip():
                continue
            try:
                rows.append([float(x) for x in line.split()])
            except ValueError:
                raise BadInput(f"{path}:{k}: not numbers: {line.strip()[:60]}")
    if not rows:
        raise BadInput(f"{path}: no data rows")
    return rows


def data_atoms(path):
    """The rows of the Atoms section of a LAMMPS data file, each as its list of
    words (atom_style bond: id mol type x y z [ix iy iz])."""
    rows, inside = [], False
    with open(path) as f:
        for line in f:
            words = line.split()
            if line.startswith("Atoms"):
                inside = True
            elif inside and words:
                if not words[0].isdigit():
                    break
                rows.append(words)
            elif inside and rows:
                break
    if not rows:
        raise BadInput(f"{path}: no Atoms section")
    return rows


def cell_mass(data, dx, dim, solid_volume):
    """The mass in the cell of a data file: its fluid particles (type 1, rho
    dx^dim each, rho = 1) and the full solids' volume"""
    return sum(w[2] == "1" for w in data_atoms(data)) * dx ** dim + solid_volume


def read_fix_ave_time(path):
    """Rows of a fix ave/time file as a 2-D array."""
    return np.array(read_rows(path))


def read_dump_sorted(path):
    """Last snapshot of a dump custom file with id and x y z (or xu yu zu), sorted by id."""
    with open(path) as f:
        lines = f.readlines()
    starts = [k for k, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP")]
    if not starts:
        raise ValueError(f"{path}: not a LAMMPS dump")
    blk = lines[starts[-1]:]
    n = int(blk[3])
    header = blk[8].split()[2:]
    data = np.array([[float(x) for x in l.split()] for l in blk[9:9 + n]])
    data = data[np.argsort(data[:, header.index("id")])]
    columns = ("xu", "yu", "zu") if "xu" in header else ("x", "y", "z")
    return data[:, header.index("id")], data[:, [header.index(c) for c in columns]]


def rank_invariance(script, work, variables, nprocs_list=(1, 2, 4)):
    """Run one input on several rank counts (each in work/npN); return the logs and
    the largest difference of the final.dump positions from the first run."""
    logs, ref, worst = [], None, 0.0
    for nprocs in nprocs_list:
        wd = os.path.join(work, f"np{nprocs}")
        logs.append(run(script, wd, variables, nprocs=nprocs))
        _, xyz = read_dump_sorted(os.path.join(wd, "final.dump"))
        if ref is None:
            ref = xyz
        else:
            worst = max(worst, float(np.max(np.abs(xyz - ref))))
    return logs, ref, worst

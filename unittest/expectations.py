"""The ok/FAIL lines of the Python checks and their closing verdict, which
ctest matches ("NAME: OK")."""
import os
import shutil
import sys

_fails = []


def expect(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        _fails.append(what)


def finish(name):
    print(f"{name}: OK" if not _fails else f"{name}: {len(_fails)} FAILED")
    sys.exit(1 if _fails else 0)


def scratch_folder(path):
    """path, emptied: a check's own folder, so nothing from an earlier run counts"""
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path

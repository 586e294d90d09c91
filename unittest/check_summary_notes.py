"""sdpdtools.report.write_summary: a full case's rerun replaces the header line
and the check lines of summary.txt and keeps the notes (# lines) written by
hand after earlier runs, in their order; a new file has the header and the
checks only. Arguments: tools folder, scratch folder.
Prints "summary_notes: OK" when all hold."""
import os
import sys

sys.path.insert(0, sys.argv[1])
from expectations import expect, finish, scratch_folder  # noqa: E402
from sdpdtools.report import write_summary  # noqa: E402

work = scratch_folder(sys.argv[2])
path = os.path.join(work, "summary.txt")

write_summary(path, "case", ["case a: measured 1 PASS"])
lines = open(path).read().splitlines()
expect(len(lines) == 2 and lines[0].startswith("# tools/validate case  (") and lines[1] == "case a: measured 1 PASS",
       f"new file: {lines}")

with open(path, "w") as f:
    f.write("# tools/validate case  (2020-01-01, x86_64, 2 cores)\n# note one\ncase a: measured 1 PASS\n"
            "# note two\ncase b: measured 2 FAIL\n")
write_summary(path, "case", ["case a: measured 3 PASS", "case b: measured 4 PASS"])
lines = open(path).read().splitlines()
expect(lines[0].startswith("# tools/validate case  (") and "2020-01-01" not in lines[0], f"header: {lines[0]}")
expect(lines[1:3] == ["# note one", "# note two"], f"notes kept in order: {lines[1:3]}")
expect(lines[3:] == ["case a: measured 3 PASS", "case b: measured 4 PASS"], f"old checks replaced: {lines[3:]}")
expect(sum(l.startswith("# tools/validate") for l in lines) == 1, "one header line")
finish("summary_notes")

#!/usr/bin/env python3
"""Every option that `imufreq --help` or `imufreq <command> --help` prints appears in the
man page (man/imufreq.1.scd), and every command of the table has a man page entry."""
import os
import re
import subprocess
import sys
import tempfile

exe = os.environ["IMUFREQ"]
src = os.environ["IMUFREQ_SRC"]
# Under `meson test --setup=valgrind` each run goes through the shell tests' wrapper
# (tests/valgrind-imufreq.sh) and its logs are checked at the end (tests/valgrind-logs.sh).
vglog = None
if os.environ.get("IMUFREQ_VALGRIND") == "1":
    vglog = tempfile.TemporaryDirectory(prefix="imufreq-vg.")
    os.environ["IMUFREQ_BIN"] = exe
    os.environ["IMUFREQ_VG_LOGDIR"] = vglog.name
    exe = os.path.join(src, "tests", "valgrind-imufreq.sh")
with open(os.path.join(src, "man", "imufreq.1.scd"), encoding="utf-8") as f:
    man = f.read()

def run(*args):
    return subprocess.run([exe, *args], capture_output=True, text=True, check=True).stdout

top = run("--help")
commands = re.findall(r"^  ([a-z]+) ", top, re.M)
missing = []
for opt in set(re.findall(r"(?<![\w-])(--?[A-Za-z][\w-]*)", top)):
    if opt not in man:
        missing.append(("(global)", opt))
for c in commands:
    if not re.search(r"^\*%s\*" % re.escape(c), man, re.M):
        missing.append((c, "command entry"))
    for opt in set(re.findall(r"(?<![\w-])(--[A-Za-z][\w-]*|-[A-Za-z])\b", run(c, "--help"))):
        if opt not in man:
            missing.append((c, opt))
n = 0
for c, o in sorted(missing):
    n += 1
    print(f"not ok {n} - {c}: {o} is in --help but not in man/imufreq.1.scd")
print(f"{len(commands)} commands checked, {len(missing)} missing")
vg_bad = 0
if vglog is not None:
    vg = subprocess.run([os.path.join(src, "tests", "valgrind-logs.sh"), vglog.name],
                        capture_output=True, text=True)
    print(vg.stdout, end="")
    vg_bad = vg.returncode
    vglog.cleanup()
sys.exit(1 if missing or vg_bad else 0)

#!/usr/bin/env python3
"""Why a k-induction step fails: yosys's own SAT engine on build/formal/BLOCK/model.il
(`sat -tempinduct-inductonly`, every signal shown), then the assertions false
in the last step (file:line) and the named signals asked for, step by step.
For writing invariants; make formal itself does not use it.

  tests/formal/why.py BLOCK K [signal-substring ...]
  tests/formal/why.py --blame BLOCK K   each assertion with the others assumed (ABC)
"""
import os
import re
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def main():
    if sys.argv[1] == "--blame":
        work = os.path.join(os.environ.get("FORMAL_OUT", os.path.join(ROOT, "build", "formal")), sys.argv[2])
        blame(work, int(sys.argv[3]))
        return
    block, k = sys.argv[1], int(sys.argv[2])
    pats = sys.argv[3:]
    work = os.path.join(ROOT, "build", "formal", block)
    if len(sys.argv) > 1 and os.environ.get("FORMAL_OUT"):
        work = os.path.join(os.environ["FORMAL_OUT"], block)
    ys = ("read_rtlil model.il\nmemory_map\nopt -fast\n"
          "sat -tempinduct -tempinduct-inductonly -prove-asserts -set-assumes -set-def-inputs "
          "-maxsteps %d -show-all -dump_vcd why.vcd\n" % k)
    open(os.path.join(work, "why.ys"), "w").write(ys)
    subprocess.call(["yosys", "-q", "-l", "why.log", "why.ys"], cwd=work,
                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    log = open(os.path.join(work, "why.log")).read()
    if "failed" not in log.split("Reached maximum")[0][-2000:] and "SUCCESS" in log:
        print("induction at %d succeeds" % k)
        return
    # the last model printed
    last = log.rsplit("Induction step failed", 1)[-1]
    rows = {}
    for line in last.splitlines():
        m = re.match(r"^\s+(init|\d+)\s+(\S+(?: \[\d+:\d+\])?)\s+(\S+)\s+(\S+)\s+(\S+)\s*$", line)
        if m:
            rows.setdefault(m.group(2), {})[m.group(1)] = m.group(4)
    steps = sorted({s for r in rows.values() for s in r if s != "init"}, key=int)
    lastv = steps[-1] if steps else None
    print("steps:", steps)
    checks, ens = {}, {}
    for name, r in rows.items():
        m = re.search(r"formal\$(.*?:\d+)\$(\d+)_(CHECK|EN)", name)
        if m:
            (checks if m.group(3) == "CHECK" else ens)[(m.group(1), m.group(2))] = r
    for key, r in sorted(checks.items()):
        if r.get(lastv) == "0" and ens.get(key, {}).get(lastv) == "1":
            print("FALSE at step %s: %s (an assert, or an assume on a free input)" % (lastv, key[0]))
    for name, r in sorted(rows.items()):
        if pats and any(p in name for p in pats) and "$" not in name:
            print("%-50s %s" % (name[-50:], " ".join("%10s" % r.get(s, "-") for s in ["init"] + steps)))




def blame(work, k):
    """Each assertion alone, the others assumed: those not k-inductive even so."""
    out = subprocess.run(["yosys", "-p", "read_rtlil model.il; select -list t:$assert"], cwd=work,
                         stdout=subprocess.PIPE, text=True).stdout
    cells = [l.split("/", 1)[1] for l in out.splitlines() if "$assert$" in l and "/" in l]
    bad = {}
    for c in cells:
        esc = c.replace("$", "\\$")
        ys = ("read_rtlil model.il\nchformal -assert2assume t:$assert c:%s %%d\nmemory_map\nopt -fast\n"
              "techmap\nopt -fast\ndffunmap\nabc -g AND -fast\nopt_clean\n"
              "write_aiger -zinit blame.aig\n" % esc)
        open(os.path.join(work, "blame.ys"), "w").write(ys)
        subprocess.call(["yosys", "-q", "blame.ys"], cwd=work, stdout=subprocess.DEVNULL,
                        stderr=subprocess.DEVNULL)
        r = subprocess.run(["yosys-abc", "-c", "read_aiger blame.aig; fold; strash; orpos; ind -F %d" % k],
                           cwd=work, stdout=subprocess.PIPE, text=True).stdout
        if "UNDECIDED" in r or "failed" in r.lower():
            src = re.search(r"([\w.]+\.sv:\d+)", c)
            bad[src.group(1) if src else c] = bad.get(src.group(1) if src else c, 0) + 1
    for s, n in sorted(bad.items()):
        print("not %d-inductive alone: %s (%d cell%s)" % (k, s, n, "s" if n > 1 else ""))
    if not bad:
        print("every assertion is %d-inductive given the others" % k)


if __name__ == "__main__":
    main()

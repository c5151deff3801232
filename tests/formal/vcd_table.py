#!/usr/bin/env python3
"""Prints signals of a yosys-smtbmc VCD trace as a table, one row per step.

  tests/formal/vcd_table.py build/formal/BLOCK/bmc.vcd aw_valid 'u_fv.f_' ...

Each argument selects the signals whose hierarchical name contains it (every
signal when none is given); values are hex.
"""
import sys


def parse(path):
    ids, values, times = {}, {}, []
    cur = {}
    scope = []
    with open(path) as f:
        for line in f:
            tok = line.split()
            if not tok:
                continue
            if tok[0] == "$scope":
                scope.append(tok[2])
            elif tok[0] == "$upscope":
                scope.pop()
            elif tok[0] == "$var":
                name = ".".join(scope[1:] + [tok[4]])
                ids.setdefault(tok[3], []).append(name)
            elif tok[0].startswith("#"):
                if times:
                    values[times[-1]] = dict(cur)
                times.append(int(tok[0][1:]))
            elif tok[0][0] in "01xz" and len(tok) == 1:
                for n in ids.get(tok[0][1:], []):
                    cur[n] = tok[0][0]
            elif tok[0][0] == "b":
                for n in ids.get(tok[1], []):
                    cur[n] = tok[0][1:]
    if times:
        values[times[-1]] = dict(cur)
    return times, values


def fmt(v):
    if v is None:
        return "-"
    if any(c in v for c in "xz"):
        return v
    return "%x" % int(v, 2)


def main():
    times, values = parse(sys.argv[1])
    keys = sorted({k for t in times for k in values[t]})
    sel = [k for k in keys if not sys.argv[2:] or any(s in k for s in sys.argv[2:])]
    # yosys-smtbmc writes step i at time 10 i (the clock edge at 10 i + 5)
    steps = [t for t in times if t % 10 == 0]
    print("%-48s " % "signal" + " ".join("%8d" % i for i in range(len(steps))))
    for k in sel:
        print("%-48s " % k[-48:] + " ".join("%8s" % fmt(values[t].get(k))[-8:] for t in steps))


if __name__ == "__main__":
    main()

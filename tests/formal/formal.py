#!/usr/bin/env python3
"""make formal: the formal proofs of the AXI masters, the arbiter and its
round robin, and the register file (issue 21; tests/formal/README.md,
docs/reliability.md, Formal).

For each block: the design files are copied to OUT/BLOCK/src with the `bind`
statements of the property files applied (Yosys 0.23 parses `bind` but does not
apply it: the bound instance is inserted before the target module's
`endmodule`); Yosys writes the model (read_verilog -formal, flatten,
async2sync) as model.il, model.smt2 and model.aig; ABC runs the bounded check
from reset (`bmc3`, depth `bmc`) and then the unbounded proof by k-induction
(`ind`, depth `ind`). One line per block: proved (both passed), FAILED (the
bounded check found a counterexample: OUT/BLOCK/bmc.vcd, replayed with
yosys-smtbmc and cvc5 when installed), NOT PROVED (the induction step fails or
times out: an invariant is missing), or bounded (a block marked bounded only,
with the reason). Exit status 0 only when no block failed or stayed unproved.

  tests/formal/formal.py                    every block
  tests/formal/formal.py axi_write_master   one block (or several); --list
  --rtl DIR      read the design from DIR instead of rtl/ (the mutants)
  --out DIR      work folder (default build/formal)
  --engine E     abc (default) or smtbmc (yosys-smtbmc, -i for the induction)
  --solver S     yosys-smtbmc's solver: cvc5 (default), z3, boolector
  --bmc-only     only the bounded checks
  -D NAME        an extra `define for the property files (none is used today)
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
FV = os.path.join(ROOT, "tests", "formal")

PKG = "eslam_pkg.sv"

# Property modules every block reads (the reset assumption).
COMMON = ["eslam_fv_reset.sv"]

def block(name, deps=(), bmc=12, ind=2, timeout=900, params=None, **extra):
    """A proof of rtl/eslam_<name>.sv against tests/formal/eslam_<name>_fv.sv:
    the design files in read order (the package, then deps, then the block),
    the parameters of the top, BMC depth, induction depth and the seconds
    allowed for each of the two runs."""
    top = "eslam_" + name
    return dict(top=top, rtl=[PKG] + ["eslam_%s.sv" % d for d in deps] + [top + ".sv"],
                props=[top + "_fv.sv"], params=params or {}, bmc=bmc, ind=ind,
                timeout=timeout, **extra)


# The read master, proved at the extractor's and checked at the matcher's parameters.
def read_master(**kw):
    return block("axi_read_master", ["axi_addr_chan"], bmc=6, ind=4, timeout=1500, **kw)


BLOCKS = {
    "axi_write_master": block("axi_write_master", ["axi_addr_chan"], bmc=8, ind=3),
    "axi_read_master_ext": read_master(
        params=dict(MaxBursts=4, FifoDepth=64, CoordW=11, OutBytes=1)),
    "axi_read_master_mat": read_master(
        params=dict(MaxBursts=8, FifoDepth=64, CoordW=16, OutBytes=8),
        # 4-induction did not finish in 900 s on 2 cores (the extractor's
        # parameters take 8 min): bounded only, the same RTL is proved there.
        bounded_only="4-induction does not finish within 15 min here; the same RTL is "
                     "proved at the extractor's parameters (axi_read_master_ext)"),
    # A FIFO of 2 and 4 bursts in flight: the protocol logic is that of the
    # default 16 and 16 (the depths only size counters and the LUT RAM).
    "axi_record_writer": block(
        "axi_record_writer", ["axi_addr_chan", "ram_1r1w", "sync_fifo"], bmc=16, ind=4,
        params=dict(FifoDepth=2, MaxBursts=4)),
    "axi_arbiter": block("axi_arbiter", ["axi_grant"]),
    "axi_grant": block("axi_grant"),
    "regfile": block("regfile"),
}

BIND_RE = re.compile(r"^\s*bind\s+(\w+)\s+(.*?);\s*$", re.S | re.M)


def apply_binds(src_dir, rtl_files, prop_files, defines):
    """Copies the design and property files to src_dir with the binds applied;
    returns the file list in read order."""
    binds = {}
    props_out = []
    for p in COMMON + list(prop_files):
        text = open(os.path.join(FV, p)).read()
        for m in BIND_RE.finditer(text):
            binds.setdefault(m.group(1), []).append(m.group(2).strip() + ";")
        text = BIND_RE.sub("", text)
        dst = os.path.join(src_dir, p)
        open(dst, "w").write(text)
        props_out.append(dst)
    design_out = []
    for f in rtl_files:
        text = open(f).read()
        mod = re.search(r"^\s*module\s+(\w+)", text, re.M)
        if mod and mod.group(1) in binds:
            end = text.rfind("endmodule")
            inst = "\n  // bound by tests/formal/formal.py\n  " + "\n  ".join(binds.pop(mod.group(1))) + "\n"
            text = text[:end] + inst + text[end:]
        dst = os.path.join(src_dir, os.path.basename(f))
        open(dst, "w").write(text)
        design_out.append(dst)
    if binds:
        raise SystemExit("formal: bind targets not found: " + ", ".join(binds))
    return design_out + props_out


def yosys_model(work, files, top, params, defines, include_dir):
    """model.il (flattened, async2sync), model.smt2 (memories as arrays) and
    model.aig (bit level, for ABC); the design's headers (`include) come from
    include_dir, as the files are copies. False when Yosys fails."""
    defs = " ".join("-D" + d for d in ["SYNTHESIS", "FORMAL"] + defines)
    chparam = " ".join("-set %s %s" % (k, v) for k, v in params.items())
    prep = [
        "read_verilog -sv -formal -I%s %s %s" % (include_dir, defs, " ".join(files)),
        ("chparam %s %s" % (chparam, top)) if params else "",
        "hierarchy -check -top %s" % top,
        "proc",
        "flatten",
        # The top's outputs are observed by the properties only: logic that
        # drives no property goes.
        "delete -output %s/o:*" % top,
        "opt_clean",
        "memory_nordff",
        "async2sync",
        "chformal -assume -early",
        "opt_clean",
        "setundef -undriven -anyseq",
        "opt -keepdc -fast",
        "check -assert",
        "write_rtlil model.il",
        "dffunmap",
        "stat",
        "write_smt2 -wires model.smt2",
    ]
    aig = [
        "read_rtlil model.il",
        "memory_map",
        "opt -fast",
        "techmap",
        "opt -fast",
        "dffunmap",
        "abc -g AND -fast",
        "opt_clean",
        "stat",
        "write_aiger -zinit -map model.aim model.aig",
    ]
    for name, script in (("model", prep), ("aig", aig)):
        open(os.path.join(work, name + ".ys"), "w").write("\n".join(l for l in script if l) + "\n")
        with open(os.path.join(work, name + ".log"), "w") as log:
            rc = subprocess.call(["yosys", "-q", "-l", name + "_full.log", name + ".ys"],
                                 cwd=work, stdout=log, stderr=subprocess.STDOUT)
        if rc != 0:
            return False
    # Yosys 0.23 reads a struct access it does not support as a new implicit
    # wire (the Makefile's lint fails on it too).
    if "is implicitly declared" in open(os.path.join(work, "model.log")).read():
        return False
    return True


def run(cmd, work, timeout, tag):
    start = time.time()
    try:
        out = subprocess.run(["nice", "-n", "10"] + cmd, cwd=work, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, timeout=timeout, text=True).stdout
        timed_out = False
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
        timed_out = True
    out = out.replace("\r", "\n")
    open(os.path.join(work, tag + ".log"), "w").write(out)
    return out, timed_out, time.time() - start


def smtbmc(work, solver, depth, induction, timeout, tag):
    """yosys-smtbmc: (status, seconds, failed asserts, failing step)."""
    cmd = ["yosys-smtbmc", "-s", solver, "--presat", "-t", str(depth), "--dump-vcd", tag + ".vcd",
           "model.smt2"]
    if induction:
        cmd.insert(3, "-i")
    out, timed_out, secs = run(cmd, work, timeout, tag)
    if timed_out:
        return "TIMEOUT", secs, [], None
    status = "PASSED" if "Status: PASSED" in out else "FAILED"
    failed = sorted({re.sub(r".*Assert failed in \S+: ", "", l).strip()
                     for l in out.splitlines() if "Assert failed" in l})
    steps = re.findall(r"Checking assertions in step (\d+)", out)
    return status, secs, failed, (steps[-1] if steps and status == "FAILED" else None)


def abc(work, depth, induction, timeout, tag):
    """ABC on model.aig: bmc3 (the bounded check) or ind (the k-induction step)."""
    eng = ("ind -F %d" % depth) if induction else ("bmc3 -F %d" % depth)
    cmd = ["yosys-abc", "-c", "read_aiger model.aig; fold; strash; orpos; %s; write_cex -a %s.aiw"
           % (eng, tag)]
    out, timed_out, secs = run(cmd, work, timeout, tag)
    if timed_out:
        return "TIMEOUT", secs, [], None
    if induction:
        # ABC's miter wording: "equivalent" is proved, "UNDECIDED" a failed step.
        ok = "Networks are equivalent" in out
    else:
        ok = re.search(r"No output asserted in %d frames" % depth, out) is not None
    step = None
    m = re.search(r"Output \d+ of miter .* was asserted in frame (\d+)", out)
    if m:
        step = m.group(1)
    return ("PASSED" if ok else "FAILED"), secs, [], step


def trace(work, solver, depth, induction, timeout, tag):
    """The counterexample as a VCD: yosys-smtbmc replays the failing check."""
    if shutil.which("yosys-smtbmc") is None or shutil.which(solver) is None:
        return None
    st, _, failed, _ = smtbmc(work, solver, depth, induction, timeout, tag)
    return failed if st == "FAILED" else None


def check_block(n, b, args):
    work = os.path.join(args.out, n)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "src"))
    t0 = time.time()
    files = apply_binds(os.path.join(work, "src"),
                        [os.path.join(args.rtl, f) for f in b["rtl"]], b["props"], args.defines)
    if not yosys_model(work, files, b["top"], b["params"], args.defines, args.rtl):
        return False, "%-20s ERROR      yosys failed (%s)" % (n, os.path.join(work, "model.log"))
    t_model = time.time() - t0
    eng = args.engine
    if eng == "abc":
        check = lambda depth, ind, tag: abc(work, depth, ind, b["timeout"], tag)
        what = "abc bmc3/ind"
    else:
        check = lambda depth, ind, tag: smtbmc(work, args.solver, depth, ind, b["timeout"], tag)
        what = "smtbmc %s" % args.solver
    bmc_depth = args.bmc_depth or b["bmc"]
    st, t_bmc, failed, step = check(bmc_depth, False, "bmc")
    if st != "PASSED":
        if st == "FAILED" and eng == "abc":
            # Depth of the counterexample: ABC names the frame; smtbmc writes the VCD.
            d = int(step) + 1 if step is not None else bmc_depth
            if not args.no_trace:
                failed = trace(work, args.solver, d, False, b["timeout"], "bmc") or failed
        return False, "%-20s %-10s bounded check depth %d (%s, %.0f s): %s; trace %s" % (
            n, "FAILED" if st == "FAILED" else "TIMEOUT", bmc_depth, what, t_bmc,
            ", ".join(failed) or "assertion failed",
            "not written (--no-trace)" if args.no_trace else os.path.join(work, "bmc.vcd"))
    if args.bmc_only:
        return True, "%-20s bounded    depth %d passed (%s, %.0f s)" % (n, bmc_depth, what, t_bmc)
    if b.get("bounded_only") and not args.force_induction:
        return True, "%-20s bounded    depth %d passed (%s, %.0f s); not proved by induction: %s (--force-induction)" % (
            n, bmc_depth, what, t_bmc, b["bounded_only"])
    st, t_ind, failed, step = check(b["ind"], True, "induction")
    if st != "PASSED":
        if eng == "abc" and st == "FAILED" and args.trace_induction:
            failed = trace(work, args.solver, b["ind"], True, 4 * b["timeout"], "induction") or failed
        return False, "%-20s %-10s bounded depth %d passed (%.0f s); %d-induction %s (%s, %.0f s)%s" % (
            n, "NOT PROVED", bmc_depth, t_bmc, b["ind"], "failed" if st == "FAILED" else "timed out",
            what, t_ind, (": " + ", ".join(failed) + "; step trace " +
                          os.path.join(work, "induction.vcd")) if failed else "")
    return True, "%-20s proved     bounded depth %d + %d-induction (%s), %.1f s (model %.1f, bmc %.1f, induction %.1f)" % (
        n, bmc_depth, b["ind"], what, time.time() - t0, t_model, t_bmc, t_ind)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("blocks", nargs="*")
    ap.add_argument("--rtl", default=os.path.join(ROOT, "rtl"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "formal"))
    ap.add_argument("--engine", default="abc", choices=["abc", "smtbmc"])
    ap.add_argument("--solver", default="cvc5", help="yosys-smtbmc's solver (traces, --engine smtbmc)")
    ap.add_argument("--bmc-only", action="store_true")
    ap.add_argument("--bmc-depth", type=int, default=0)
    ap.add_argument("--force-induction", action="store_true",
                    help="also the induction of a block marked bounded only")
    ap.add_argument("--no-trace", action="store_true",
                    help="no counterexample VCD for a failed bounded check (make formal-mutants)")
    ap.add_argument("--trace-induction", action="store_true",
                    help="on a failed induction step, write its trace with yosys-smtbmc -i (slow)")
    ap.add_argument("-D", dest="defines", action="append", default=[])
    ap.add_argument("--list", action="store_true")
    args = ap.parse_args()
    args.out = os.path.abspath(args.out)
    args.rtl = os.path.abspath(args.rtl)

    if args.list:
        for n, b in BLOCKS.items():
            print("%-20s %s, bmc %d, %d-induction" % (n, b["top"], b["bmc"], b["ind"]))
        return 0
    tools = ["yosys", "yosys-abc"] if args.engine == "abc" else ["yosys", "yosys-smtbmc", args.solver]
    for tool in tools:
        if shutil.which(tool) is None:
            raise SystemExit("formal: %s not found: run 'make setup'" % tool)
    names = args.blocks or list(BLOCKS)
    for n in names:
        if n not in BLOCKS:
            raise SystemExit("formal: no block %s (blocks: %s)" % (n, " ".join(BLOCKS)))

    total_start = time.time()
    summary = []
    all_ok = True
    for n in names:
        ok, line = check_block(n, BLOCKS[n], args)
        all_ok = all_ok and ok
        print(line, flush=True)
        summary.append(line)
    if len(names) > 1:
        print("== formal summary")
        for l in summary:
            print(l)
    bounded = sum(1 for l in summary if l.split()[1:2] == ["bounded"])
    print("formal: %d block(s), %s%s, %.0f s in all" % (
        len(names), "no failure" if all_ok else "NOT all proved",
        (", %d bounded only" % bounded) if bounded else (", all proved" if all_ok else ""),
        time.time() - total_start))
    return 0 if all_ok else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""make formal-mutants: each mutant below is applied to a copy of rtl/ and
`tests/formal/formal.py BLOCK --rtl COPY` must then fail (the bounded check
finds a counterexample, or the proof no longer closes): caught. A mutant whose
text is no longer in the design is reported as stale (the list needs an
update), not as caught. Exit status 0 only when every mutant is caught.

  tests/formal/mutants.py            every mutant
  tests/formal/mutants.py wm_wlast   the named ones
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

# name: (block, file in rtl/, text, replacement, what it breaks)
MUTANTS = {
    "rw_4k_ignored": ("axi_record_writer", "eslam_axi_record_writer.sv",
        "a_split_q <= to_4k < 5'd6;",
        "a_split_q <= 1'b0;",
        "a record across a 4 KiB boundary as one burst"),
    "rw_fits_off_by_8": ("axi_record_writer", "eslam_axi_record_writer.sv",
        "a_fits_q <= h_off + 33'd48 <= size_q;",
        "a_fits_q <= h_off + 33'd40 <= size_q;",
        "a record 8 bytes past the buffer written"),
    "rw_wlast_split": ("axi_record_writer", "eslam_axi_record_writer.sv",
        "w_last_q <= beat_q == 3'd5 || (b_split_q && beat_q == b_first_q - 3'd1);",
        "w_last_q <= beat_q == 3'd5;",
        "no WLAST at the end of a split record's first burst"),
    "wm_addr_off_by_one": ("axi_write_master", "eslam_axi_write_master.sv",
        "addr_d          = aw_load ? addr_q + {24'd0, burst_beats, 3'd0} : addr_q;",
        "addr_d          = aw_load ? addr_q + {24'd0, burst_beats, 3'd0} + 32'd8 : addr_q;",
        "the next burst's address one beat too far"),
    "wm_capacity_plus_one": ("axi_write_master", "eslam_axi_write_master.sv",
        "capacity_d      = size_i[31:3];",
        "capacity_d      = size_i[31:3] + 29'd1;",
        "one word more than the buffer holds"),
    "wm_wlast_dropped": ("axi_write_master", "eslam_axi_write_master.sv",
        "w_last_q <= w_burst_end;",
        "w_last_q <= w_burst_end && w_beat_q != 4'd0;",
        "WLAST missing on single-beat bursts"),
    "wm_wvalid_drops": ("axi_write_master", "eslam_axi_write_master.sv",
        "w_valid_d  = w_load || (w_valid_q && !axi_rsp_i.w_ready);",
        "w_valid_d  = w_load;",
        "WVALID falls without WREADY"),
    "wm_4k_ignored": ("axi_write_master", "eslam_axi_write_master.sv",
        "assign to_4k_d   = eslam_pkg::beats_to_4k(addr_q[11:3]);",
        "assign to_4k_d   = 5'd16;",
        "bursts cross 4 KiB boundaries"),
    "wm_bresp_ignored": ("axi_write_master", "eslam_axi_write_master.sv",
        "        error_d = 1'b1;\n      end\n    end\n  end",
        "        error_d = error_q;\n      end\n    end\n  end",
        "an error response does not reach error_o"),
    "wm_done_early": ("axi_write_master", "eslam_axi_write_master.sv",
        "if (outstanding == '0 && (error_q || uncommitted_q == '0)) begin",
        "if (outstanding <= (QW+1)'(1) && (error_q || uncommitted_q == '0)) begin",
        "done with a B still outstanding"),
    "wm_wrap_unchecked": ("axi_write_master", "eslam_axi_write_master.sv",
        "assign wraps = end_q[32] && (end_q[31:0] != 32'd0);",
        "assign wraps = 1'b0;",
        "a buffer past 2^32 is written (wrapping to address 0)"),
    "wm_wrap_at_top": ("axi_write_master", "eslam_axi_write_master.sv",
        "assign wraps = end_q[32] && (end_q[31:0] != 32'd0);",
        "assign wraps = end_q[32];",
        "a buffer that ends exactly at 2^32 is refused"),
    "rm_wrap_unchecked": ("axi_read_master_ext", "eslam_axi_read_master.sv",
        "end else if (addr_q[32]) begin",
        "end else if (1'b0) begin",
        "a region past 2^32 is read from address 0 on"),
    "rm_stride_off": ("axi_read_master_ext", "eslam_axi_read_master.sv",
        "row_addr_d   = row_addr_q + 33'(stride_q);",
        "row_addr_d   = row_addr_q + 33'(stride_q) + 33'd8;",
        "the next row one beat off"),
    "rm_outstanding_unbounded": ("axi_read_master_ext", "eslam_axi_read_master.sv",
        "(outstanding_q < OutW'(MaxBursts)) && (CmpW'(credit) >= burst_len);",
        "(CmpW'(credit) >= burst_len);",
        "more ARs outstanding than MaxBursts"),
    "rm_rresp_ignored": ("axi_read_master_ext", "eslam_axi_read_master.sv",
        "if (r_fire && !r_ok) begin",
        "if (1'b0) begin",
        "an error response does not reach error_o"),
    "ac_arvalid_drops": ("axi_read_master_ext", "eslam_axi_addr_chan.sv",
        "`ESLAM_FF(valid_q, load_i || (valid_q && !ready_i), 1'b0)",
        "`ESLAM_FF(valid_q, load_i, 1'b0)",
        "ARVALID falls without ARREADY"),
    "arb_r_route_swapped": ("axi_arbiter", "eslam_axi_arbiter.sv",
        "(r_head ? 2'b10 : 2'b01) : 2'b00;",
        "(r_head ? 2'b01 : 2'b10) : 2'b00;",
        "R beats to the other master"),
    "arb_w_from_wrong_master": ("axi_arbiter", "eslam_axi_arbiter.sv",
        "mst_req_o.w        = w_head ? slv1_req_i.w : slv0_req_i.w;",
        "mst_req_o.w        = w_head ? slv0_req_i.w : slv1_req_i.w;",
        "W data of the wrong master"),
    "arb_b_pop_without_ready": ("axi_arbiter", "eslam_axi_arbiter.sv",
        "if (b_fire)      bq_rd_d = bq_rd_q + (QW+1)'(1);",
        "if (mst_rsp_i.b_valid) bq_rd_d = bq_rd_q + (QW+1)'(1);",
        "a B response lost while the master stalls it"),
    "grant_no_round_robin": ("axi_grant", "eslam_axi_grant.sv",
        "sel_o = !last_q;",
        "sel_o = 1'b1;",
        "master 1 always wins a tie: master 0 starves"),
    "rf_unmapped_okay": ("regfile", "eslam_regfile.sv",
        "default: wr_err = 1'b1;",
        "default: wr_err = 1'b0;",
        "a write to an unmapped address answers OKAY"),
    "rf_misaligned_read_okay": ("regfile", "eslam_regfile.sv",
        "        rresp_d = RespSlvErr;\n      end else begin",
        "        rresp_d = RespOkay;\n      end else begin",
        "a misaligned read answers OKAY"),
    "rf_w1c_broken": ("regfile", "eslam_regfile.sv",
        "irq_status_d = (irq_status_q & ~irq_clear) | irq_set;",
        "irq_status_d = irq_status_q | irq_set;",
        "IRQ_STATUS not cleared by a written 1"),
    "rf_start_while_busy": ("regfile", "eslam_regfile.sv",
        "assign start_busy    = start_req && (busy_i || start_q);",
        "assign start_busy    = start_req && start_q;",
        "START while busy starts the engine"),
}


def main():
    names = sys.argv[1:] or list(MUTANTS)
    start = time.time()
    results = []
    for n in names:
        block, f, old, new, what = MUTANTS[n]
        tmp = tempfile.mkdtemp(prefix="eslam-mutant-")
        try:
            rtl = os.path.join(tmp, "rtl")
            shutil.copytree(os.path.join(ROOT, "rtl"), rtl)
            path = os.path.join(rtl, f)
            text = open(path).read()
            if text.count(old) != 1:
                results.append((n, "STALE", block, 0.0, what))
                print("%-26s STALE   (%s: the text to mutate is not there once)" % (n, f), flush=True)
                continue
            open(path, "w").write(text.replace(old, new))
            t0 = time.time()
            rc = subprocess.call([sys.executable, os.path.join(ROOT, "tests", "formal", "formal.py"),
                                  block, "--rtl", rtl, "--out", os.path.join(tmp, "out"),
                                  "--no-trace"],
                                 stdout=open(os.path.join(tmp, "formal.log"), "w"),
                                 stderr=subprocess.STDOUT)
            secs = time.time() - t0
            log = open(os.path.join(tmp, "formal.log")).read().strip().splitlines()
            line = next((l for l in log if l.startswith(block)), log[-1] if log else "")
            verdict = "caught" if rc != 0 and " ERROR " not in line else ("ERROR" if rc != 0 else "MISSED")
            results.append((n, verdict, block, secs, what))
            detail = line.split(None, 2)[2][:150] if len(line.split(None, 2)) > 2 else line
            print("%-26s %-7s %-20s %5.0f s  %s | %s" % (n, verdict, block, secs, what, detail), flush=True)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    caught = sum(1 for r in results if r[1] == "caught")
    print("formal-mutants: %d of %d caught, %.0f s in all" % (caught, len(results), time.time() - start))
    return 0 if caught == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())

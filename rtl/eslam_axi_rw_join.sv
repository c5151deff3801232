// eslam_axi_rw_join: one AXI4 master port from a master that only reads and
// one that only writes (the AXI Interface of paper Fig. 3: the ORB Extractor's
// and the BRIEF Matcher's read and write masters), as pulp-platform/axi's
// axi_rw_join.
//
// Job:        AR and R are those of rd_req_i / rd_rsp_o, AW, W and B those of
//             wr_req_i / wr_rsp_o; the read and write channels of AXI are
//             independent, so the two never interact. Each side sees the
//             other side's handshakes low (its READYs of AW / W, VALID of B;
//             READY of AR, VALID of R) and the payloads of both.
// Latency:    none: wires.
// Throughput: that of the port.
// Stalls:     passed through.
module eslam_axi_rw_join (
  input  eslam_pkg::axi_req_t rd_req_i,   // reads only: AW, W, B idle
  output eslam_pkg::axi_rsp_t rd_rsp_o,
  input  eslam_pkg::axi_req_t wr_req_i,   // writes only: AR, R idle
  output eslam_pkg::axi_rsp_t wr_rsp_o,

  output eslam_pkg::axi_req_t axi_req_o,
  input  eslam_pkg::axi_rsp_t axi_rsp_i
);

  always_comb begin
    axi_req_o          = rd_req_i;
    axi_req_o.aw       = wr_req_i.aw;
    axi_req_o.aw_valid = wr_req_i.aw_valid;
    axi_req_o.w        = wr_req_i.w;
    axi_req_o.w_valid  = wr_req_i.w_valid;
    axi_req_o.b_ready  = wr_req_i.b_ready;
  end

  always_comb begin
    rd_rsp_o          = axi_rsp_i;
    rd_rsp_o.aw_ready = 1'b0;
    rd_rsp_o.w_ready  = 1'b0;
    rd_rsp_o.b_valid  = 1'b0;
    wr_rsp_o          = axi_rsp_i;
    wr_rsp_o.ar_ready = 1'b0;
    wr_rsp_o.r_valid  = 1'b0;
  end

  // The idle half of each request.
  logic unused_idle;
  assign unused_idle = ^{rd_req_i.aw, rd_req_i.aw_valid, rd_req_i.w, rd_req_i.w_valid,
                         rd_req_i.b_ready, wr_req_i.ar, wr_req_i.ar_valid, wr_req_i.r_ready};

`ifndef SYNTHESIS
  // The reader never writes, the writer never reads.
  always_comb begin
    a_rd_no_writes: assert (!rd_req_i.aw_valid && !rd_req_i.w_valid);
    a_wr_no_reads: assert (!wr_req_i.ar_valid);
  end
`endif

endmodule

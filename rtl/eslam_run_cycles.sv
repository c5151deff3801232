// eslam_run_cycles: the cycle count of an engine's run (the CYCLES and
// MATCH_CYCLES registers of eslam_regfile), shared by the ORB Extractor and
// the BRIEF Matcher.
//
// Job:        start_i (the cycle the run starts, idle) sets the count to 1;
//             every later cycle with run_i (the run is on: busy and not in
//             its done cycle) adds 1. The count of the last run holds until
//             the next start_i, so cycles_o = the clock cycles from start to
//             done.
// Latency:    registered: cycles_o counts the cycle after it.
// Throughput: one count per cycle.
// Stalls:     none.
module eslam_run_cycles (
  input  logic        clk_i,
  input  logic        rst_ni,

  input  logic        start_i,
  input  logic        run_i,
  output logic [31:0] cycles_o
);

  logic [31:0] cycles_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cycles_q <= 32'd0;
    end else if (start_i) begin
      cycles_q <= 32'd1;
    end else if (run_i) begin
      cycles_q <= cycles_q + 32'd1;
    end
  end

  assign cycles_o = cycles_q;

endmodule

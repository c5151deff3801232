// eslam_axi_grant_fv: the round robin of eslam_axi_grant has a bounded wait
// (tests/formal/README.md; issue 21), bound into the design by
// tests/formal/formal.py.
//
// Environment (assume, inputs only), as eslam_axi_arbiter wires the grant
// (checked there: eslam_axi_arbiter_fv a_grant_env): reset in the first cycle;
// a master keeps asking (AxVALID) until its address is accepted; fire_i and
// hold_i only for the master granted and asking, never both.
//
// Guarantees (assert):
//   a_bounded_wait  while master k asks and is not accepted, the other master
//                   is accepted at most once: with a slave that accepts, k
//                   waits at most two bursts of the other
//   a_hold          a held grant stays with the same master
module eslam_axi_grant_fv (
  input logic       clk_i, rst_ni,
  input logic [1:0] req_i,
  input logic       hold_i, fire_i, sel_o,
  input logic       lock_q, sel_q, last_q  // internal state
);

  logic f_on, f_past_on;   // after the reset cycle; and a cycle ago
  eslam_fv_reset u_fv_reset (.clk_i, .rst_ni, .on_o(f_on), .past_on_o(f_past_on));

  logic [1:0] f_wait;        // k asked last cycle and was not accepted
  logic [1:0] f_other [2];   // the other's acceptances while k waits
  logic       f_hold, f_sel;
  always @(posedge clk_i) begin
    f_hold <= hold_i;
    f_sel  <= sel_o;
  end

  // Per master k: its wait, and the other's acceptances during it.
  for (genvar k = 0; k < 2; k++) begin : g_wait
    localparam logic K = k != 0;
    always @(posedge clk_i) begin
      if (!rst_ni || !req_i[k] || (fire_i && sel_o == K)) begin
        f_wait[k]  <= 1'b0;
        f_other[k] <= 2'd0;
      end else begin
        f_wait[k] <= 1'b1;
        if (fire_i && f_other[k] != 2'd3) f_other[k] <= f_other[k] + 2'd1;
      end
    end
  end

  always @* begin
    if (f_on) begin
      if (fire_i || hold_i) assume (req_i[sel_o] && !(fire_i && hold_i));
      if (f_past_on && f_wait[0]) assume (req_i[0]);
      if (f_past_on && f_wait[1]) assume (req_i[1]);
      a_bounded_wait: assert (f_other[0] <= 2'd1 && f_other[1] <= 2'd1);
      if (f_past_on && f_hold) a_hold: assert (sel_o == f_sel);
      // Invariants: after the other was accepted, k is next.
      // (no loops: Yosys 0.23 misreads a cast of the loop variable)
      if (f_other[0] != 2'd0) assert (last_q == 1'b1 && (!lock_q || sel_q == 1'b0) && f_wait[0]);
      if (f_other[1] != 2'd0) assert (last_q == 1'b0 && (!lock_q || sel_q == 1'b1) && f_wait[1]);
      if (lock_q) assert (f_hold && sel_q == f_sel);
    end
  end

endmodule

bind eslam_axi_grant eslam_axi_grant_fv u_fv (.*);

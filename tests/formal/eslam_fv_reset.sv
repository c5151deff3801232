// eslam_fv_reset: the reset every property module of tests/formal/ assumes:
// rst_ni low in the first cycle only. on_o: after that cycle (the design is
// out of reset); past_on_o: on_o a cycle ago (for properties about the cycle
// before). Read with every block's property files (formal.py, COMMON).
module eslam_fv_reset (
  input  logic clk_i,
  input  logic rst_ni,
  output logic on_o,
  output logic past_on_o
);
  logic init_q = 1'b1;
  logic past_on_q = 1'b0;
  always @(posedge clk_i) init_q <= 1'b0;
  always @* begin
    if (init_q) assume (!rst_ni);
    else assume (rst_ni);
  end
  assign on_o = !init_q && rst_ni;
  always @(posedge clk_i) past_on_q <= on_o;
  assign past_on_o = past_on_q;
endmodule

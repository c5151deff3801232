// eslam_raster_counter: the position of the next pixel of a raster stream, for
// the blocks that take a level's pixels (Image Cache, row packer).
//
// Job:        start_i (one cycle) sets (x_o, y_o) = (0, 0). Each step_i (the
//             block's pixel handshake) moves on by one pixel: x_o + 1, or
//             (0, y_o + 1) after column width_i - 1; start_i wins over step_i.
//             row_end_o = x_o is the last column (the next step ends a row).
//             width_i is sampled at start_i (its last column kept in a
//             register, so row_end_o is an equality of two registers: issue
//             16) and may change after it.
// Latency:    the position is registered: it moves in the cycle after step_i.
// Throughput: one step per cycle.
// Stalls:     none; the caller steps only on its handshake.
module eslam_raster_counter #(
  parameter int CoordW = 11
) (
  input  logic              clk_i,
  input  logic              rst_ni,

  input  logic              start_i,
  input  logic              step_i,
  input  logic [CoordW-1:0] width_i,

  output logic [CoordW-1:0] x_o,
  output logic [CoordW-1:0] y_o,
  output logic              row_end_o
);

  logic [CoordW-1:0] x_q, y_q, last_q;

  assign row_end_o = x_q == last_q;

  always_ff @(posedge clk_i) begin
    if (start_i) begin
      last_q <= width_i - CoordW'(1);
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      x_q <= '0;
      y_q <= '0;
    end else if (start_i) begin
      x_q <= '0;
      y_q <= '0;
    end else if (step_i) begin
      if (row_end_o) begin
        x_q <= '0;
        y_q <= y_q + CoordW'(1);
      end else begin
        x_q <= x_q + CoordW'(1);
      end
    end
  end

  assign x_o = x_q;
  assign y_o = y_q;

endmodule

// eslam_row_packer: packs a raster byte stream into 64-bit words for the AXI
// write master, each row starting on a new word (row stride = width rounded
// up to a multiple of 8 bytes); used to store a pyramid level made by
// eslam_image_resizer in the scratch buffer.
//
// Job:        byte k of a row goes to lane k % 8 of word k / 8 of that row
//             (little-endian); the last word of a row is padded with zeros;
//             out_last_o marks the last word of the last row. start_i (one
//             cycle, idle) starts a frame of width_i x height_i bytes (both
//             sampled at start_i).
// Latency:    1 cycle from the byte that completes a word to the word.
// Throughput: one byte per cycle.
// Stalls:     a byte that completes a word is taken only when the output
//             register is free or being emptied; other bytes are always taken.
module eslam_row_packer #(
  parameter int CoordW = 11
) (
  input  logic              clk_i,
  input  logic              rst_ni,
  input  logic              start_i,
  input  logic [CoordW-1:0] width_i,
  input  logic [CoordW-1:0] height_i,

  input  logic              in_valid_i,
  output logic              in_ready_o,
  input  logic [7:0]        in_data_i,

  output logic              out_valid_o,
  input  logic              out_ready_i,
  output logic [63:0]       out_data_o,
  output logic              out_last_o
);

  logic [CoordW-1:0] x, y;        // position of the next byte
  logic [CoordW-1:0] last_row_q;  // height_i - 1, from start_i
  logic [55:0]       acc_q;       // lanes 0..6 of the word being filled
  logic              valid_q, last_q;
  logic [63:0]       word_q;
  logic              row_end, completes, take;
  logic [63:0]       word_d;

  eslam_raster_counter #(.CoordW(CoordW)) u_pos (
    .clk_i, .rst_ni, .start_i, .step_i(take), .width_i,
    .x_o(x), .y_o(y), .row_end_o(row_end)
  );

  logic unused_x;   // only the lane of x counts; the counter finds the row end
  assign unused_x   = ^x[CoordW-1:3];
  assign completes  = (x[2:0] == 3'd7) || row_end;
  assign in_ready_o = !completes || !valid_q || out_ready_i;
  assign take       = in_valid_i && in_ready_o;

  // The word with this byte in its lane and zeros above it.
  // (Lane by lane with constant selects: an index computed from x made a
  // shifter with a 32-bit add in front, 5.1 ns in the timing estimate.)
  always_comb begin
    for (int lane = 0; lane < 8; lane++) begin
      if (3'(lane) == x[2:0]) begin
        word_d[8*lane +: 8] = in_data_i;
      end else if (lane < 7 && 3'(lane) < x[2:0]) begin
        word_d[8*lane +: 8] = acc_q[8*(lane % 7) +: 8];
      end else begin
        word_d[8*lane +: 8] = 8'd0;
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= 1'b0;
      last_q  <= 1'b0;
    end else if (start_i) begin
      valid_q <= 1'b0;
      last_q  <= 1'b0;
    end else begin
      if (valid_q && out_ready_i) begin
        valid_q <= 1'b0;
      end
      if (take && completes) begin
        valid_q <= 1'b1;
        last_q  <= row_end && (y == last_row_q);
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (start_i) begin
      last_row_q <= height_i - CoordW'(1);
    end
    if (take) begin
      acc_q <= completes ? 56'd0 : word_d[55:0];
      if (completes) begin
        word_q <= word_d;
      end
    end
  end

  assign out_valid_o = valid_q;
  assign out_data_o  = word_q;
  assign out_last_o  = last_q;

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i && !start_i |=> out_valid_o && $stable({out_data_o, out_last_o}));
`endif

endmodule

// eslam_image_resizer: the Image Resizing module (paper section 3): makes
// pyramid level n + 1 from the pixel stream of level n while level n is
// processed, by nearest-neighbour downsampling with scale 1.2 (docs/spec.md, 1).
//
// Job:        of every run of 6 source columns (rows) the one at offset 5 is
//             dropped, and the output stops after next_width_i columns and
//             next_height_i rows, next = (5 n + 3) / 6 (n / 1.2 rounded half
//             up; eslam_level_sizes computes it once a frame). Output pixel
//             (i, j) is source pixel (i + i/5, j + j/5).
// Latency:    1 cycle (registered output).
// Throughput: one source pixel per cycle; 25 of 36 produce an output.
// Stalls:     in_ready_o = !out_valid_o || out_ready_i; a dropped pixel is
//             accepted without an output. start_i (one cycle, nothing in
//             flight) restarts at source pixel (0, 0).
module eslam_image_resizer #(
  parameter int CoordW = 11
) (
  input  logic              clk_i,
  input  logic              rst_ni,

  input  logic              start_i,
  input  logic [CoordW-1:0] width_i,       // source level
  input  logic [CoordW-1:0] next_width_i,  // the level made
  input  logic [CoordW-1:0] next_height_i,

  input  logic              in_valid_i,
  output logic              in_ready_o,
  input  logic [7:0]        in_data_i,

  output logic              out_valid_o,
  input  logic              out_ready_i,
  output logic [7:0]        out_data_o
);

  logic [CoordW-1:0] x_q;              // source column of the next input
  logic [2:0]        xm_q, ym_q;       // x mod 6, y mod 6
  logic [CoordW-1:0] ox_q, oy_q;       // output position of the next kept pixel
  logic              valid_q;
  logic [7:0]        data_q;
  logic              keep;
  logic              load;

  assign in_ready_o = !valid_q || out_ready_i;
  assign load       = in_valid_i && in_ready_o;
  assign keep       = (xm_q != 3'd5) && (ym_q != 3'd5) &&
                      (ox_q < next_width_i) && (oy_q < next_height_i);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      x_q     <= '0;
      xm_q    <= 3'd0;
      ym_q    <= 3'd0;
      ox_q    <= '0;
      oy_q    <= '0;
      valid_q <= 1'b0;
    end else if (start_i) begin
      {x_q, xm_q, ym_q, ox_q, oy_q, valid_q} <= '0;   // as after reset
    end else begin
      if (in_ready_o) begin
        valid_q <= load && keep;
      end
      if (load) begin
        if (x_q == width_i - CoordW'(1)) begin
          // End of a source row: the next row, and the output row advances
          // unless this source row was the dropped one.
          x_q  <= '0;
          xm_q <= 3'd0;
          ox_q <= '0;
          ym_q <= (ym_q == 3'd5) ? 3'd0 : ym_q + 3'd1;
          if (ym_q != 3'd5) begin
            oy_q <= oy_q + CoordW'(1);
          end
        end else begin
          x_q  <= x_q + CoordW'(1);
          xm_q <= (xm_q == 3'd5) ? 3'd0 : xm_q + 3'd1;
          if (xm_q != 3'd5) begin
            ox_q <= ox_q + CoordW'(1);
          end
        end
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (load && keep) begin
      data_q <= in_data_i;
    end
  end

  assign out_valid_o = valid_q;
  assign out_data_o  = data_q;

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i && !start_i |=> out_valid_o && $stable(out_data_o));
`endif

endmodule

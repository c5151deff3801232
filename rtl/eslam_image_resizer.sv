// eslam_image_resizer: the Image Resizing module (paper section 3): makes
// pyramid level n + 1 from the pixel stream of level n while level n is
// processed, by nearest-neighbour downsampling with scale 1.2 (docs/spec.md, 1).
//
// Job:        of every run of 6 source columns (rows) the one at offset 5 is
//             dropped, and the output stops after next_width_i columns and
//             next_height_i rows, next = (5 n + 3) / 6 (n / 1.2 rounded half
//             up; eslam_level_sizes computes it once a frame). Output pixel
//             (i, j) is source pixel (i + i/5, j + j/5). The source comes
//             as beats of Lanes pixels (1, 2 or 4: the feature pipeline's beats,
//             a row ceil(width_i / Lanes) beats, lane k of beat b column
//             b * Lanes + k, lanes past the row's end padding); each beat
//             gives the pixels it keeps, in order, as one output of
//             out_count_o (1 .. Lanes) bytes in the low lanes of out_data_o
//             (a beat that keeps none gives no output).
// Latency:    1 cycle (registered output).
// Throughput: one source beat per cycle; 25 of 36 pixels produce an output.
// Stalls:     in_ready_o = !out_valid_o || out_ready_i; a beat that keeps no
//             pixel is accepted without an output. start_i (one cycle,
//             nothing in flight) restarts at source pixel (0, 0).
module eslam_image_resizer #(
  parameter int CoordW = 11,
  parameter int Lanes  = 1
) (
  input  logic              clk_i,
  input  logic              rst_ni,

  input  logic              start_i,
  input  logic [CoordW-1:0] width_i,       // source level
  input  logic [CoordW-1:0] next_width_i,  // the level made
  input  logic [CoordW-1:0] next_height_i,

  input  logic                     in_valid_i,
  output logic                     in_ready_o,
  input  logic [8*Lanes-1:0]       in_data_i,    // lane k at [8k +: 8]

  output logic                     out_valid_o,
  input  logic                     out_ready_i,
  output logic [8*Lanes-1:0]       out_data_o,   // byte i at [8i +: 8], i < out_count_o
  output logic [$clog2(Lanes+1)-1:0] out_count_o
);

  localparam int CntW = $clog2(Lanes + 1);

  if (Lanes != 1 && Lanes != 2 && Lanes != 4) begin : gen_lanes_check
    $error("eslam_image_resizer: Lanes must be 1, 2 or 4");
  end

  logic [CoordW-1:0] x_q;              // source column of the next beat's lane 0
  logic [2:0]        xm_q, ym_q;       // x mod 6, y mod 6
  logic [CoordW-1:0] ox_q, oy_q;       // output position of the next kept pixel
  logic              valid_q;
  logic [8*Lanes-1:0] data_q, data_d;
  logic [CntW-1:0]   count_q, count_d;
  logic              load, row_last;
  logic [2:0]        xm_next;
  logic [CoordW-1:0] ox_next;

  assign in_ready_o = !valid_q || out_ready_i;
  assign load       = in_valid_i && in_ready_o;
  assign row_last   = x_q >= width_i - CoordW'(Lanes);   // the row's last beat

  // Each lane's column mod 6 and output column; the kept pixels packed low.
  logic [2:0]        xm;
  logic [CoordW-1:0] ox;
  logic              keep;
  always_comb begin
    xm      = xm_q;
    ox      = ox_q;
    count_d = '0;
    data_d  = '0;
    for (int k = 0; k < Lanes; k++) begin
      keep = (x_q + CoordW'(k) < width_i) && (xm != 3'd5) && (ym_q != 3'd5) &&
             (ox < next_width_i) && (oy_q < next_height_i);
      if (keep) begin
        for (int i = 0; i < Lanes; i++) begin
          if (count_d == CntW'(i)) data_d[8*i +: 8] = in_data_i[8*k +: 8];
        end
        count_d = count_d + CntW'(1);
      end
      if (xm != 3'd5) ox = ox + CoordW'(1);
      xm = (xm == 3'd5) ? 3'd0 : xm + 3'd1;
    end
    xm_next = xm;
    ox_next = ox;
  end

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
        valid_q <= load && (count_d != '0);
      end
      if (load) begin
        if (row_last) begin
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
          x_q  <= x_q + CoordW'(Lanes);
          xm_q <= xm_next;
          ox_q <= ox_next;
        end
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (load && count_d != '0) begin
      data_q  <= data_d;
      count_q <= count_d;
    end
  end

  assign out_valid_o = valid_q;
  assign out_data_o  = data_q;
  assign out_count_o = count_q;

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i && !start_i |=> out_valid_o && $stable({out_data_o, out_count_o}));
`endif

endmodule

// eslam_window_buffer: the Image Cache of the ORB Extractor (paper Fig. 4 and
// 5), as a streaming line buffer: it turns a raster stream of pixels into the
// stream of every full Size x Size window, one per pixel.
//
// Job:        pixels of one level arrive in raster order (width_i columns per
//             row, set before start_i). Column x of the last Size - 1 rows is
//             kept in one wide memory word per column (Size - 1 rows of DataW
//             bits: block RAM, read and written once per pixel), and the
//             Size x Size window is a register array shifted by one column per
//             pixel. For the pixel at (x, y) the window centred on
//             (x - R, y - R), R = (Size - 1) / 2, is emitted when it lies fully
//             inside the image (x >= 2R, y >= 2R); with EmitPartial = 1 also
//             the windows of the first 2R columns of each row (y >= 2R), whose
//             left columns still hold the previous row: consumers that keep
//             running sums along a row need every column (col_o says which
//             column came in, full_o whether the window is inside). Window pixel (dx, dy),
//             dx, dy in -R..R, is at [DataW * ((dy + R) * Size + dx + R) +: DataW].
//             This replaces the paper's three ping-pong cache lines of 8
//             columns: same job, one read and one write per pixel, any width.
// Latency:    2 cycles from a pixel to the window it completes.
// Throughput: one pixel per cycle.
// Stalls:     the pipeline holds while out_valid_o && !out_ready_i;
//             in_ready_o = !(stage 2 holds a window that is not taken).
//             start_i (one cycle, while no pixel is in flight) resets the
//             position to (0, 0).
module eslam_window_buffer #(
  parameter int Size     = 9,     // odd window size
  parameter int DataW    = 8,     // bits per element
  parameter int MaxWidth = 1280,  // longest row
  parameter int CoordW   = 11,    // bits of x and y
  parameter int EmitPartial = 0     // 1: also emit the windows of the first 2R columns
) (
  input  logic                       clk_i,
  input  logic                       rst_ni,

  input  logic                       start_i,
  input  logic [CoordW-1:0]          width_i,

  input  logic                       in_valid_i,
  output logic                       in_ready_o,
  input  logic [DataW-1:0]           in_data_i,

  output logic                       out_valid_o,
  input  logic                       out_ready_i,
  output logic [Size*Size*DataW-1:0] win_o,
  output logic [CoordW-1:0]          x_o,          // centre of the window
  output logic [CoordW-1:0]          y_o,
  output logic                       row_start_o,  // first window of its row
  output logic [CoordW-1:0]          col_o,        // the column that came in (x_o + R)
  output logic                       full_o        // the window lies inside the image
);

  localparam int R     = (Size - 1) / 2;
  localparam int LineW = (Size - 1) * DataW;   // one column of the stored rows
  localparam int AddrW = $clog2(MaxWidth);

  if (Size < 3 || Size % 2 != 1) begin : gen_size_check
    $error("eslam_window_buffer: Size must be odd and at least 3");
  end

  // Column store: word x holds column x of rows y-Size+1 .. y-1, the oldest
  // row in the lowest DataW bits.
  logic [LineW-1:0] lines_q [MaxWidth];

  logic              advance;
  logic              s1_valid_q, s2_valid_q;
  logic [CoordW-1:0] x, y;                     // position of the next input pixel
  logic [CoordW-1:0] s1_x_q, s1_y_q;
  logic [DataW-1:0]  s1_data_q;
  logic [LineW-1:0]  s1_col_q;                 // the stored column read for s1
  logic [Size*Size*DataW-1:0] win_q;
  logic [CoordW-1:0] s2_x_q, s2_y_q, s2_col_q;
  logic              s2_emit_q, s2_full_q;

  logic [Size*DataW-1:0] column;               // stored rows + the new pixel, top first

  assign advance    = !(s2_valid_q && s2_emit_q) || out_ready_i;
  assign in_ready_o = advance;
  assign column     = {s1_data_q, s1_col_q};

  // Input position.
  logic unused_row_end;
  eslam_raster_counter #(.CoordW(CoordW)) u_pos (
    .clk_i, .rst_ni, .start_i, .step_i(advance && in_valid_i), .width_i,
    .x_o(x), .y_o(y), .row_end_o(unused_row_end)
  );

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_valid_q <= 1'b0;
      s2_valid_q <= 1'b0;
    end else if (start_i) begin
      s1_valid_q <= 1'b0;
      s2_valid_q <= 1'b0;
    end else if (advance) begin
      s1_valid_q <= in_valid_i;
      s2_valid_q <= s1_valid_q;
    end
  end

  // Stage 1: read the stored column of this x (block RAM, registered read).
  always_ff @(posedge clk_i) begin
    if (advance && in_valid_i) begin
      s1_col_q  <= lines_q[AddrW'(x)];
      s1_data_q <= in_data_i;
      s1_x_q    <= x;
      s1_y_q    <= y;
    end
  end

  // Stage 2: store the column shifted by one row, shift the window left by
  // one column and put the new column in on the right.
  always_ff @(posedge clk_i) begin
    if (advance && s1_valid_q) begin
      lines_q[AddrW'(s1_x_q)] <= column[Size*DataW-1:DataW];
      for (int r = 0; r < Size; r++) begin
        for (int c = 0; c < Size - 1; c++) begin
          win_q[DataW*(r*Size + c) +: DataW] <= win_q[DataW*(r*Size + c + 1) +: DataW];
        end
        win_q[DataW*(r*Size + Size - 1) +: DataW] <= column[DataW*r +: DataW];
      end
      s2_x_q    <= s1_x_q - CoordW'(R);
      s2_y_q    <= s1_y_q - CoordW'(R);
      s2_col_q  <= s1_x_q;
      s2_full_q <= (s1_x_q >= CoordW'(2*R)) && (s1_y_q >= CoordW'(2*R));
      s2_emit_q <= ((EmitPartial != 0) || (s1_x_q >= CoordW'(2*R))) && (s1_y_q >= CoordW'(2*R));
    end
  end

  assign out_valid_o = s2_valid_q && s2_emit_q;
  assign win_o       = win_q;
  assign x_o         = s2_x_q;
  assign y_o         = s2_y_q;
  assign col_o       = s2_col_q;
  assign full_o      = s2_full_q;
  assign row_start_o = (EmitPartial != 0) ? (s2_col_q == '0) : (s2_col_q == CoordW'(2*R));

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i && !start_i |=> out_valid_o && $stable({win_o, x_o, y_o}));
`endif

endmodule

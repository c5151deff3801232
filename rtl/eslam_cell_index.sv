// eslam_cell_index: the BRIEF Matcher's Cell Index for the guided mode
// (docs/spec.md 9.1): it learns where each grid cell's entries lie in the
// Descriptor Cache while the map loads, then turns a query's window into the
// ranges of map entries the window's cell rows hold.
//
// Job:        load_i (one cycle, while idle_o) latches the grid (2^cell_shift_i
//             pixel cells, cells_x_i by cells_y_i, checked by the caller) and
//             the entry count; the count_i entries then arrive on ent_* in
//             index order, each (u, v) and level range. The map is refused
//             (bad_o, held until the next load) when an entry lies outside
//             the grid, has level_lo > level_hi or level_hi > 3, or comes
//             after an entry of a later cell; a refused map is still taken
//             to its end. For every cell c the index stores start[c], the
//             first entry whose cell is c or later (the count for the cells
//             after the last entry), so the entries of cells c0..c1 of one
//             row are the range start[c0] .. start[c1 + 1] - 1.
//             A query (level-0 position X, Y and radius R) then gives one
//             segment per cell row its window [X - R, X + R] x [Y - R, Y + R]
//             touches inside the grid, in ascending rows, the last flagged
//             seg_last_o: entries seg_a_o .. seg_b_o - 1 (possibly none). A
//             window wholly outside the grid gives one empty last segment.
//             Every candidate of the query (spec 9.1) lies in its segments,
//             and the segments ascend, so the matcher visits candidates in
//             index order.
// Latency:    an entry is taken 3 cycles after it is offered, plus one
//             cycle for each cell it skips over; after the last entry, one
//             cycle per remaining cell. A query's first segment is offered 4
//             cycles after the query is taken, each further one 2 cycles
//             after the previous is accepted.
// Throughput: one query at a time: q_ready_o is high only when no segment of
//             the previous query is pending.
// Stalls:     ent_ready_o and q_ready_o wait; seg_valid_o holds until
//             seg_ready_i.
module eslam_cell_index #(
  parameter int CacheSize = eslam_pkg::MATCH_CACHE_SIZE,  // entries at most
  parameter int MaxCells  = eslam_pkg::MATCH_MAX_CELLS      // cells_x * cells_y at most
) (
  input  logic                           clk_i,
  input  logic                           rst_ni,

  // Load.
  input  logic                           load_i,
  input  logic [$clog2(CacheSize+1)-1:0] count_i,
  input  logic [2:0]                     cell_shift_i,
  input  logic [7:0]                     cells_x_i,
  input  logic [7:0]                     cells_y_i,
  input  logic                           ent_valid_i,
  output logic                           ent_ready_o,
  input  logic [15:0]                    ent_u_i,
  input  logic [15:0]                    ent_v_i,
  input  logic [7:0]                     ent_lo_i,
  input  logic [7:0]                     ent_hi_i,
  output logic                           bad_o,

  // Queries.
  input  logic                           q_valid_i,
  output logic                           q_ready_o,
  input  logic [16:0]                    q_x_i,
  input  logic [16:0]                    q_y_i,
  input  logic [7:0]                     q_r_i,
  output logic                           seg_valid_o,
  input  logic                           seg_ready_i,
  output logic [$clog2(CacheSize+1)-1:0] seg_a_o,
  output logic [$clog2(CacheSize+1)-1:0] seg_b_o,
  output logic                           seg_last_o,

  output logic                           idle_o       // loaded, no query in progress
);

  localparam int CW = $clog2(CacheSize + 1);   // bits of an entry count
  localparam int AW = $clog2(MaxCells);        // bits of a cell index
  localparam int NW = AW + 1;                  // bits of a cell count (MaxCells included)

  if (MaxCells < 2 || (1 << AW) != MaxCells || MaxCells > 65536) begin : gen_cells_check
    $error("eslam_cell_index: MaxCells must be a power of two in 2..65536");
  end

  // ------------------------------------------------------------ load
  typedef enum logic [2:0] {
    LIdle,   // loaded (or reset: an empty map of no cells)
    LPrep,   // cells = cells_x * cells_y
    LWait,   // the next entry: its cell coordinates and checks
    LCalc,   // its cell index
    LFill,   // start[] of the cells up to its cell
    LTail    // start[] of the cells after the last entry
  } lstate_e;

  lstate_e         lstate_d, lstate_q;
  logic [2:0]      shift_q;
  logic [7:0]      cx_q, cy_q;
  logic [NW-1:0]   cells_q;            // cells_x * cells_y
  logic [CW-1:0]   count_q, n_q;       // entries to load, loaded
  logic [NW-1:0]   next_c_q;           // next cell whose start[] is written
  logic [15:0]     eu_q, ev_q;         // the entry's cell column and row
  logic            eok_q;              // ... inside the grid, levels in order
  logic [NW-1:0]   cell_q;             // its cell index
  logic            bad_q;
  logic            tab_we;
  logic [CW-1:0]   tab_wdata;

  always_comb begin
    lstate_d    = lstate_q;
    ent_ready_o = 1'b0;
    tab_we      = 1'b0;
    tab_wdata   = n_q;
    unique case (lstate_q)
      LIdle:   if (load_i) lstate_d = LPrep;
      LPrep:   lstate_d = LWait;
      LWait: begin
        if (n_q == count_q) begin
          lstate_d = LTail;
        end else if (ent_valid_i) begin
          lstate_d = bad_q ? LFill : LCalc;
        end
      end
      LCalc: lstate_d = LFill;
      LFill: begin
        // A refused map's entries are only taken.
        if (!bad_q && next_c_q <= cell_q) begin
          tab_we = 1'b1;
        end else begin
          ent_ready_o = 1'b1;
          lstate_d    = LWait;
        end
      end
      LTail: begin
        tab_wdata = count_q;
        if (next_c_q < cells_q) begin
          tab_we = 1'b1;
        end else begin
          lstate_d = LIdle;
        end
      end
      default: lstate_d = LIdle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      lstate_q <= LIdle;
      count_q  <= '0;
      n_q      <= '0;
      next_c_q <= '0;
      cells_q  <= '0;
      bad_q    <= 1'b0;
    end else begin
      lstate_q <= lstate_d;
      if (lstate_q == LIdle && load_i) begin
        count_q  <= count_i;
        n_q      <= '0;
        next_c_q <= '0;
        bad_q    <= 1'b0;
      end
      if (lstate_q == LPrep) cells_q <= NW'(16'(cx_q) * 16'(cy_q));
      if (tab_we) next_c_q <= next_c_q + NW'(1);
      if (ent_ready_o) n_q <= n_q + CW'(1);
      // An entry outside the grid or with bad levels; one of a cell before the
      // last one filled (the previous entry's).
      if (lstate_q == LCalc && !eok_q) bad_q <= 1'b1;
      if (lstate_q == LFill && cell_q + NW'(1) < next_c_q) bad_q <= 1'b1;
    end
  end

  always_ff @(posedge clk_i) begin
    if (lstate_q == LIdle && load_i) begin
      shift_q <= cell_shift_i;
      cx_q    <= cells_x_i;
      cy_q    <= cells_y_i;
    end
    if (lstate_q == LWait) begin
      eu_q  <= ent_u_i >> shift_q;
      ev_q  <= ent_v_i >> shift_q;
      eok_q <= ((ent_u_i >> shift_q) < 16'(cx_q)) && ((ent_v_i >> shift_q) < 16'(cy_q)) &&
               (ent_lo_i <= ent_hi_i) && (ent_hi_i <= 8'd3);
    end
    if (lstate_q == LCalc) cell_q <= NW'(16'(ev_q[7:0]) * 16'(cx_q) + 16'(eu_q[7:0]));
  end

  assign bad_o = bad_q;

  // ------------------------------------------------------------ queries
  typedef enum logic [2:0] {
    WIdle,
    WRange,  // the window's cells
    WBase,   // the first row's first cell index
    WRow,    // read start[] of the row's first and one-past-last cell
    WSeg,    // offer the row's segment
    WEmpty   // offer the empty last segment
  } wstate_e;

  wstate_e         wstate_d, wstate_q;
  logic [16:0]     qx_q, qy_q;
  logic [7:0]      qr_q;
  logic [7:0]      cx0_q, cx1_q, cy0_q, cy1_q, row_q;
  logic            empty_q;
  logic [NW-1:0]   base_q;             // row_q * cells_x
  logic [NW-1:0]   cb_q;               // the row's one-past-last cell
  logic [CW-1:0]   rd_a, rd_b;
  logic            tab_re;

  // The window's cell range on one axis: [lo, hi] = [p - r, p + r] clipped to
  // 0 .. n - 1; none when lo is past the grid.
  logic signed [18:0] xlo, ylo;
  logic [17:0]        xhi, yhi;
  logic [17:0]        cxlo, cxhi, cylo, cyhi;
  assign xlo  = 19'(signed'({2'b0, qx_q})) - 19'(qr_q);
  assign ylo  = 19'(signed'({2'b0, qy_q})) - 19'(qr_q);
  assign xhi  = 18'(qx_q) + 18'(qr_q);
  assign yhi  = 18'(qy_q) + 18'(qr_q);
  assign cxlo = xlo[18] ? '0 : 18'(xlo[17:0] >> shift_q);
  assign cylo = ylo[18] ? '0 : 18'(ylo[17:0] >> shift_q);
  assign cxhi = xhi >> shift_q;
  assign cyhi = yhi >> shift_q;

  assign q_ready_o   = (wstate_q == WIdle) && (lstate_q == LIdle) && !load_i;
  assign seg_valid_o = (wstate_q == WSeg) || (wstate_q == WEmpty);
  assign seg_last_o  = (wstate_q == WEmpty) || (row_q == cy1_q);
  assign seg_a_o     = (wstate_q == WEmpty) ? '0 : rd_a;
  assign seg_b_o     = (wstate_q == WEmpty) ? '0 : ((cb_q >= cells_q) ? count_q : rd_b);
  assign tab_re      = (wstate_q == WRow);
  assign idle_o      = (lstate_q == LIdle) && (wstate_q == WIdle);

  always_comb begin
    wstate_d = wstate_q;
    unique case (wstate_q)
      WIdle:  if (q_valid_i && q_ready_o) wstate_d = WRange;
      WRange: wstate_d = WBase;
      WBase:  wstate_d = empty_q ? WEmpty : WRow;
      WRow:   wstate_d = WSeg;
      WSeg:   if (seg_ready_i) wstate_d = (row_q == cy1_q) ? WIdle : WRow;
      WEmpty: if (seg_ready_i) wstate_d = WIdle;
      default: wstate_d = WIdle;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wstate_q <= WIdle;
    end else begin
      wstate_q <= wstate_d;
    end
  end

  always_ff @(posedge clk_i) begin
    if (wstate_q == WIdle) begin
      qx_q <= q_x_i;
      qy_q <= q_y_i;
      qr_q <= q_r_i;
    end
    if (wstate_q == WRange) begin
      empty_q <= (cxlo >= 18'(cx_q)) || (cylo >= 18'(cy_q));
      cx0_q   <= 8'(cxlo);
      cy0_q   <= 8'(cylo);
      cx1_q   <= (cxhi >= 18'(cx_q)) ? cx_q - 8'd1 : 8'(cxhi);
      cy1_q   <= (cyhi >= 18'(cy_q)) ? cy_q - 8'd1 : 8'(cyhi);
    end
    if (wstate_q == WBase) begin
      row_q  <= cy0_q;
      base_q <= NW'(16'(cy0_q) * 16'(cx_q));
    end
    if (wstate_q == WRow) begin
      cb_q <= base_q + NW'(cx1_q) + NW'(1);
    end
    if (wstate_q == WSeg && seg_ready_i) begin
      row_q  <= row_q + 8'd1;
      base_q <= base_q + NW'(cx_q);
    end
  end

  // start[]: two copies, one read for a row's first cell, one for its end.
  logic [AW-1:0] ra_addr, rb_addr;
  logic [NW-1:0] rb_full;
  assign ra_addr = AW'(base_q + NW'(cx0_q));
  assign rb_full = base_q + NW'(cx1_q) + NW'(1);
  assign rb_addr = AW'(rb_full);

  eslam_ram_1r1w #(.Width(CW), .Depth(MaxCells)) u_start_a (
    .clk_i, .we_i(tab_we), .waddr_i(AW'(next_c_q)), .wdata_i(tab_wdata),
    .re_i(tab_re), .raddr_i(ra_addr), .rdata_o(rd_a)
  );
  eslam_ram_1r1w #(.Width(CW), .Depth(MaxCells)) u_start_b (
    .clk_i, .we_i(tab_we), .waddr_i(AW'(next_c_q)), .wdata_i(tab_wdata),
    .re_i(tab_re), .raddr_i(rb_addr), .rdata_o(rd_b)
  );

  logic unused;
  assign unused = ^{eu_q[15:8], ev_q[15:8], rb_full[AW]};  // rb_full = cells reads the sentinel

`ifndef SYNTHESIS
  a_seg_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      seg_valid_o && !seg_ready_i |=> seg_valid_o && $stable({seg_a_o, seg_b_o, seg_last_o}));
  a_seg_order: assert property (@(posedge clk_i) disable iff (!rst_ni)
      seg_valid_o && !bad_q |-> seg_a_o <= seg_b_o);
  a_load_idle: assert property (@(posedge clk_i) disable iff (!rst_ni)
      load_i |-> idle_o);
`endif

endmodule

// eslam_heap: the Heap of the ORB Extractor (paper Fig. 4): keeps the best
// n_i feature records of a frame and returns them in rank order.
//
// Job:        start_i (one cycle) clears the heap and latches n_i (records
//             to keep: 0..MaxN, larger values are taken as MaxN). Records
//             (feature_rec_t) arrive on in_* until flush_i (one cycle, with or
//             after the last handshake). The kept set is the first n_i of all
//             records received in the total order of docs/spec.md, section 8:
//             a ranks before b iff (a.strong, a.score signed) >
//             (b.strong, b.score), or they are equal and
//             (a.level, a.y, a.x) < (b.level, b.y, b.x); as a 73-bit unsigned
//             key, a ranks before b iff key(a) > key(b), key =
//             {flags[0], ~score[31], score[30:0], ~level, ~y, ~x}. Since the
//             order is total (positions are unique), the result does not
//             depend on the arrival order (records equal in all five fields
//             would leave their relative order open). After flush_i the kept
//             records go out on out_* best first, out_last_o on the last one;
//             then done_o is high and count_o = the number sent (min(n_i,
//             received)) until the next start_i. With nothing kept, done_o
//             comes without any output record. During the frame count_o is
//             the number kept so far. After reset nothing is taken until
//             start_i; flush_i outside a frame's input phase is ignored.
//             Structure: a binary min-heap (root = worst kept record) at
//             positions 1..size, children of k at 2k and 2k+1. An even
//             position p is word p/2 - 1 of bank 0, an odd one word (p - 1)/2
//             of bank 1, so both children of a node are read in one cycle;
//             each bank is a block RAM with one read (registered) and one
//             write port. A copy of the root sits in a register.
//             Not full: insert at size + 1 and sift up. Full and ranking
//             before the root: replace the root and sift down. Otherwise the
//             record is dropped. Flush: in-place heapsort (move the root to
//             the last position, sift the last record down from the root,
//             shrink), which leaves position 1..count in rank order; they
//             are then read out in order. Only positions written in this
//             frame are ever read.
// Cost:       m = levels a record moves (at most log2(n_i)); "busy" = cycles
//             from the handshake until in_ready_o is high again, counting
//             the handshake cycle:
//             drop (full, ranks after the root): 1 cycle, so back to back;
//             insert while not full: 2 + m; replace the root: 2 + m.
//             Measured, n_i = 1024, 6000 records at full rate: 4.1 cycles a
//             record in random order, 9.5 ascending (every record replaces
//             the root, worst case 12), 2.5 descending.
//             Flush (heap idle at flush_i): the first record is on out_*
//             5 + sum over s = count..2 of (3 + m_s) cycles after the flush_i
//             cycle (heapsort steps), then one record per cycle.
//             Measured, count = 1024: the first record 10,654 cycles after
//             flush_i, done_o after 11,678 (about count * (3 + log2 count)).
//             Memory: 2 banks x ceil(MaxN / 2) words x 384 bits (MaxN 1024:
//             393,216 bits, 2 x 512 x 384), plus 5 x 384-bit registers (root,
//             record in flight, output, 2 read registers).
// Latency:    see Cost; done_o follows the last output handshake by 1 cycle.
// Stalls:     in_ready_o is high only while the heap is idle in a frame (not
//             sifting, not flushing). The output is a 2-stage pipeline (block
//             RAM read register, output register) that holds while
//             out_valid_o && !out_ready_i. start_i must not come while
//             out_valid_o is high and not taken (it aborts the frame).
module eslam_heap #(
  parameter int MaxN = eslam_pkg::MAX_FEATURES
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,

  input  logic                      start_i,   // one cycle: clear, latch n_i
  input  logic [$clog2(MaxN+1)-1:0] n_i,       // records to keep
  input  logic                      flush_i,   // one cycle: no more records

  input  logic                      in_valid_i,
  output logic                      in_ready_o,
  input  eslam_pkg::feature_rec_t   in_rec_i,

  output logic                      out_valid_o,
  input  logic                      out_ready_i,
  output eslam_pkg::feature_rec_t   out_rec_o,
  output logic                      out_last_o,

  output logic                      done_o,    // all kept records sent
  output logic [$clog2(MaxN+1)-1:0] count_o    // records kept (sent, once done_o)
);

  localparam int NW    = $clog2(MaxN + 1);     // bits of a position or count
  localparam int Depth = (MaxN + 1) / 2;       // words per bank
  localparam int AW    = $clog2(Depth);
  localparam int KeyW  = 73;
  localparam int RecW  = 8 * eslam_pkg::FEATURE_RECORD_BYTES;

  if (MaxN < 4) begin : gen_param_check
    $error("eslam_heap: MaxN must be at least 4");
  end

  typedef enum logic [3:0] {
    StIdle,      // after reset: waits for start_i
    StFill,      // frame open, heap idle: accepts a record
    StUp,        // sift up: the parent of pos_q was read
    StDn,        // sift down: the children of pos_q were read
    StPlace,     // write rec_q to pos_q
    StSortRead,  // heapsort step: read the last position
    StSortSwap,  // last position <- root, sift the last record down
    StOut,       // send positions 1..count
    StDone
  } state_e;

  state_e          state_d, state_q;
  logic            sorting_d, sorting_q;     // the flush has begun
  logic            flush_d, flush_q;         // flush_i seen, not yet acted on
  logic [NW-1:0]   n_d, n_q;
  logic [NW-1:0]   count_d, count_q;         // records kept
  logic [NW-1:0]   size_d, size_q;           // heap size (shrinks while sorting)
  logic [NW-1:0]   pos_d, pos_q;             // the hole being sifted
  logic [NW-1:0]   rd_pos_d, rd_pos_q;       // next position to send
  logic            rd_done_d, rd_done_q;     // every position was read
  logic            rd_valid_d, rd_valid_q;   // the read register holds a record to send
  logic            rd_bank_d, rd_bank_q;     // ... in this bank
  logic            rd_last_d, rd_last_q;     // ... and it is the last one
  logic            out_valid_d, out_valid_q;
  logic            out_last_d, out_last_q;

  eslam_pkg::feature_rec_t rd0_q, rd1_q;     // registered read data of banks 0 (even), 1 (odd)
  eslam_pkg::feature_rec_t root_q;           // copy of position 1
  eslam_pkg::feature_rec_t rec_d, rec_q;     // the record being sifted
  eslam_pkg::feature_rec_t out_q;
  logic                    rec_load, out_load;

  // Memory requests of the state machine: one position, or both children of
  // a node (the second only if it exists).
  logic            rd_one_en, rd_pair_en, rd_pair_both;
  logic [NW-1:0]   rd_one_pos, rd_pair_k;
  logic            wr_en;
  logic [NW-1:0]   wr_pos;
  eslam_pkg::feature_rec_t wr_data;
  logic            rd0_en, rd1_en;
  logic [AW-1:0]   rd0_addr, rd1_addr, wr_addr;

  // Rank keys: a ranks before b iff key(a) > key(b).
  logic [KeyW-1:0] key_in, key_root, key_rec, key_rd0, key_rd1;
  assign key_in   = {in_rec_i.flags[0], ~in_rec_i.score[31], in_rec_i.score[30:0],
                     ~in_rec_i.level, ~in_rec_i.y, ~in_rec_i.x};
  assign key_root = {root_q.flags[0], ~root_q.score[31], root_q.score[30:0],
                     ~root_q.level, ~root_q.y, ~root_q.x};
  assign key_rec  = {rec_q.flags[0], ~rec_q.score[31], rec_q.score[30:0],
                     ~rec_q.level, ~rec_q.y, ~rec_q.x};
  assign key_rd0  = {rd0_q.flags[0], ~rd0_q.score[31], rd0_q.score[30:0],
                     ~rd0_q.level, ~rd0_q.y, ~rd0_q.x};
  assign key_rd1  = {rd1_q.flags[0], ~rd1_q.score[31], rd1_q.score[30:0],
                     ~rd1_q.level, ~rd1_q.y, ~rd1_q.x};

  logic collecting;  // a frame's records may still come
  assign collecting = !sorting_q && (state_q == StFill || state_q == StUp ||
                                     state_q == StDn || state_q == StPlace);

  assign in_ready_o = state_q == StFill && !flush_q;

  always_comb begin
    state_e                  done_state;   // where a finished sift returns
    logic [NW-1:0]           parent, child;
    logic                    up_go, dn_go;  // the hole moves to up_pos / dn_pos
    logic [NW-1:0]           up_pos, dn_pos, dn_size;
    logic                    pick1, c3_ok;
    eslam_pkg::feature_rec_t worse;
    logic [KeyW-1:0]         key_worse, key_par;

    state_d     = state_q;
    sorting_d   = sorting_q;
    flush_d     = flush_q;
    n_d         = n_q;
    count_d     = count_q;
    size_d      = size_q;
    pos_d       = pos_q;
    rd_pos_d    = rd_pos_q;
    rd_done_d   = rd_done_q;
    rd_valid_d  = rd_valid_q;
    rd_bank_d   = rd_bank_q;
    rd_last_d   = rd_last_q;
    out_valid_d = out_valid_q;
    out_last_d  = out_last_q;
    rec_load    = 1'b0;
    rec_d       = in_rec_i;
    out_load    = 1'b0;
    rd_one_en   = 1'b0;
    rd_one_pos  = pos_q;
    rd_pair_en  = 1'b0;
    rd_pair_k   = pos_q;
    rd_pair_both = 1'b0;
    wr_en       = 1'b0;
    wr_pos      = pos_q;
    wr_data     = rec_q;
    up_go       = 1'b0;
    up_pos      = pos_q;
    dn_go       = 1'b0;
    dn_pos      = pos_q;
    dn_size     = size_q;

    done_state = sorting_q ? StSortRead : StFill;
    parent     = pos_q >> 1;
    key_par    = parent[0] ? key_rd1 : key_rd0;
    c3_ok      = {pos_q, 1'b1} <= {1'b0, size_q};
    pick1      = c3_ok && (key_rd0 > key_rd1);   // child 2k+1 is the worse one
    worse      = pick1 ? rd1_q : rd0_q;
    key_worse  = pick1 ? key_rd1 : key_rd0;
    child      = {pos_q[NW-2:0], pick1};

    if (collecting && flush_i) begin
      flush_d = 1'b1;
    end

    unique case (state_q)
      StIdle: begin
      end

      StFill: begin
        if (flush_q) begin
          flush_d   = 1'b0;
          sorting_d = 1'b1;
          state_d   = StSortRead;
        end else if (in_valid_i) begin
          rec_load = 1'b1;
          if (count_q < n_q) begin
            // Insert at size + 1, then sift up.
            count_d = count_q + NW'(1);
            size_d  = size_q + NW'(1);
            up_go   = 1'b1;
            up_pos  = size_q + NW'(1);
          end else if (size_q != '0 && key_in > key_root) begin
            // Replace the root, then sift down.
            dn_go  = 1'b1;
            dn_pos = NW'(1);
          end
          // Otherwise it ranks after every kept record: dropped.
        end
      end

      StUp: begin
        wr_en = 1'b1;
        if (key_par > key_rec) begin
          // The parent ranks before the new record: it moves down.
          wr_data = parent[0] ? rd1_q : rd0_q;
          up_go   = 1'b1;
          up_pos  = parent;
        end else begin
          state_d = done_state;
        end
      end

      StDn: begin
        wr_en = 1'b1;
        if (key_rec > key_worse) begin
          // The worse child ranks after the record: it moves up.
          wr_data = worse;
          dn_go   = 1'b1;
          dn_pos  = child;
        end else begin
          state_d = done_state;
        end
      end

      StPlace: begin
        wr_en   = 1'b1;
        state_d = done_state;
      end

      StSortRead: begin
        if (size_q <= NW'(1)) begin
          // Positions 1..count are in rank order.
          rd_pos_d   = NW'(1);
          rd_done_d  = 1'b0;
          rd_valid_d = 1'b0;
          state_d    = count_q == '0 ? StDone : StOut;
        end else begin
          rd_one_en  = 1'b1;
          rd_one_pos = size_q;
          state_d    = StSortSwap;
        end
      end

      StSortSwap: begin
        // The root (worst) goes to the last position, which leaves the heap;
        // the last record is sifted down from the root.
        rec_load = 1'b1;
        rec_d    = size_q[0] ? rd1_q : rd0_q;
        wr_en    = 1'b1;
        wr_pos   = size_q;
        wr_data  = root_q;
        size_d   = size_q - NW'(1);
        dn_go    = 1'b1;
        dn_pos   = NW'(1);
        dn_size  = size_q - NW'(1);
      end

      StOut: begin
        if (!out_valid_q || out_ready_i) begin
          out_valid_d = rd_valid_q;
          out_last_d  = rd_last_q;
          out_load    = rd_valid_q;
          rd_valid_d  = !rd_done_q;
          if (!rd_done_q) begin
            rd_one_en  = 1'b1;
            rd_one_pos = rd_pos_q;
            rd_bank_d  = rd_pos_q[0];
            rd_last_d  = rd_pos_q == count_q;
            rd_done_d  = rd_pos_q == count_q;
            rd_pos_d   = rd_pos_q + NW'(1);
          end
        end
        if (out_valid_q && out_ready_i && out_last_q) begin
          state_d = StDone;
        end
      end

      StDone: begin
      end

      default: begin
        state_d = StIdle;
      end
    endcase

    // One step of a sift: the hole moves to up_pos (read its parent, or place
    // at the root) or to dn_pos (read its children in a heap of dn_size, or
    // place at a leaf).
    if (up_go) begin
      pos_d = up_pos;
      if (up_pos == NW'(1)) begin
        state_d = StPlace;
      end else begin
        rd_one_en  = 1'b1;
        rd_one_pos = up_pos >> 1;
        state_d    = StUp;
      end
    end
    if (dn_go) begin
      pos_d = dn_pos;
      if ({dn_pos, 1'b0} <= {1'b0, dn_size}) begin
        rd_pair_en   = 1'b1;
        rd_pair_k    = dn_pos;
        rd_pair_both = {dn_pos, 1'b1} <= {1'b0, dn_size};
        state_d      = StDn;
      end else begin
        state_d = StPlace;
      end
    end

    if (start_i) begin
      state_d     = StFill;
      sorting_d   = 1'b0;
      flush_d     = 1'b0;
      n_d         = n_i > NW'(MaxN) ? NW'(MaxN) : n_i;
      count_d     = '0;
      size_d      = '0;
      rd_valid_d  = 1'b0;
      out_valid_d = 1'b0;
      out_last_d  = 1'b0;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q     <= StIdle;
      sorting_q   <= 1'b0;
      flush_q     <= 1'b0;
      n_q         <= '0;
      count_q     <= '0;
      size_q      <= '0;
      pos_q       <= '0;
      rd_pos_q    <= '0;
      rd_done_q   <= 1'b0;
      rd_valid_q  <= 1'b0;
      rd_bank_q   <= 1'b0;
      rd_last_q   <= 1'b0;
      out_valid_q <= 1'b0;
      out_last_q  <= 1'b0;
    end else begin
      state_q     <= state_d;
      sorting_q   <= sorting_d;
      flush_q     <= flush_d;
      n_q         <= n_d;
      count_q     <= count_d;
      size_q      <= size_d;
      pos_q       <= pos_d;
      rd_pos_q    <= rd_pos_d;
      rd_done_q   <= rd_done_d;
      rd_valid_q  <= rd_valid_d;
      rd_bank_q   <= rd_bank_d;
      rd_last_q   <= rd_last_d;
      out_valid_q <= out_valid_d;
      out_last_q  <= out_last_d;
    end
  end

  // Bank addresses: position p is word p/2 - 1 of bank 0 (p even) or word
  // (p - 1) / 2 of bank 1 (p odd); the children of k are word k - 1 of bank 0
  // and word k of bank 1.
  always_comb begin
    logic [NW-1:0] half;
    half     = rd_one_pos >> 1;
    rd0_en   = rd_pair_en || (rd_one_en && !rd_one_pos[0]);
    rd1_en   = (rd_pair_en && rd_pair_both) || (rd_one_en && rd_one_pos[0]);
    rd0_addr = rd_pair_en ? AW'(rd_pair_k - NW'(1)) : AW'(half - NW'(1));
    rd1_addr = rd_pair_en ? AW'(rd_pair_k) : AW'(half);
    wr_addr  = wr_pos[0] ? AW'(wr_pos >> 1) : AW'((wr_pos >> 1) - NW'(1));
  end

  // Block RAMs: one registered read and one write port each. Datapath only:
  // everything read was written in this frame. Plain vectors inside: Yosys
  // 0.23 turns an array of packed structs into one register.
  eslam_ram_1r1w #(.Width(RecW), .Depth(Depth)) u_bank0 (
    .clk_i, .we_i(wr_en && !wr_pos[0]), .waddr_i(wr_addr), .wdata_i(wr_data),
    .re_i(rd0_en), .raddr_i(rd0_addr), .rdata_o(rd0_q)
  );
  eslam_ram_1r1w #(.Width(RecW), .Depth(Depth)) u_bank1 (
    .clk_i, .we_i(wr_en && wr_pos[0]), .waddr_i(wr_addr), .wdata_i(wr_data),
    .re_i(rd1_en), .raddr_i(rd1_addr), .rdata_o(rd1_q)
  );

  // Datapath registers: qualified by the state (root_q by size_q != 0).
  always_ff @(posedge clk_i) begin
    if (wr_en && wr_pos == NW'(1)) begin
      root_q <= wr_data;
    end
    if (rec_load) begin
      rec_q <= rec_d;
    end
    if (out_load) begin
      out_q <= rd_bank_q ? rd1_q : rd0_q;
    end
  end

  assign out_valid_o = out_valid_q;
  assign out_rec_o   = out_q;
  assign out_last_o  = out_last_q;
  assign done_o      = state_q == StDone;
  assign count_o     = count_q;

`ifndef SYNTHESIS
  a_out_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      out_valid_o && !out_ready_i && !start_i |=> out_valid_o && $stable({out_rec_o, out_last_o}));
  a_kept_bound: assert property (@(posedge clk_i) disable iff (!rst_ni)
      count_q <= n_q && size_q <= count_q && n_q <= NW'(MaxN));
  a_no_read_of_written_word: assert property (@(posedge clk_i) disable iff (!rst_ni)
      !(wr_en && (wr_pos[0] ? rd1_en && rd1_addr == wr_addr : rd0_en && rd0_addr == wr_addr)));
  a_write_in_heap: assert property (@(posedge clk_i) disable iff (!rst_ni)
      wr_en |-> wr_pos != '0 && wr_pos <= NW'(MaxN));
  a_read_in_heap: assert property (@(posedge clk_i) disable iff (!rst_ni)
      rd_one_en |-> rd_one_pos != '0 && rd_one_pos <= count_q);
  a_children_in_heap: assert property (@(posedge clk_i) disable iff (!rst_ni)
      rd_pair_en |-> {rd_pair_k, 1'b0} <= {1'b0, size_d} &&
                     (!rd_pair_both || {rd_pair_k, 1'b1} <= {1'b0, size_d}));
`endif

endmodule

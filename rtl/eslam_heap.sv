// eslam_heap: the Heap of the ORB Extractor (paper Fig. 4): keeps the best
// n_i feature records of a frame, each in a slot of the result buffer.
//
// Job:        start_i (one cycle) clears the heap and latches n_i (records
//             to keep: 0..MaxN, larger values are taken as MaxN). Records
//             (feature_rec_t) arrive on in_* until flush_i (one cycle, with or
//             after the last handshake). The kept set is the first n_i of all
//             records received in the total order of docs/spec.md, section 8:
//             a ranks before b iff (a.strong, a.score signed) >
//             (b.strong, b.score), or they are equal and
//             (a.level, a.y, a.x) < (b.level, b.y, b.x); as a 57-bit unsigned
//             key, a ranks before b iff key(a) > key(b), key =
//             {flags[0], ~score[31], score[30:0], ~level, ~y, ~x}. Since the
//             order is total (positions are unique), the kept set does not
//             depend on the arrival order.
//             Every record the heap keeps, when it keeps it, goes out on
//             kept_* with its slot (0..n_i - 1): while the heap fills, the
//             next free slot (the k-th record kept takes slot k - 1); once it
//             is full, a record that ranks before the worst kept one takes
//             that one's slot (the worst is dropped). So after the frame,
//             the last record sent for each slot 0..count_o - 1 is the kept
//             set, one record a slot (the extractor writes each to its slot
//             of the result buffer as it comes: no output phase at the end,
//             issue 17). done_o is high from the end of the frame (flush_i
//             taken, the last kept record sent) until the next start_i;
//             count_o is the number kept (min(n_i, received)). After reset
//             nothing is taken until start_i; flush_i outside a frame's input
//             phase is ignored.
//             Structure: a binary min-heap of {key, slot} entries (root = the
//             worst kept record) at positions 1..count, children of k at 2k
//             and 2k+1. An even position p is word p/2 - 1 of bank 0, an odd
//             one word (p - 1)/2 of bank 1, so both children of a node are
//             read in one cycle; each bank is a block RAM with one read
//             (registered) and one write port. A copy of the root sits in a
//             register. Not full: insert at count + 1 and sift up. Full and
//             ranking before the root: replace the root and sift down.
//             Otherwise the record is dropped. The records themselves are
//             not stored: only the 67-bit entries move.
// Cost:       m = levels a record moves (at most log2(n_i)); "busy" = cycles
//             from the handshake until in_ready_o is high again, counting
//             the handshake cycle. Each level of a sift takes 2 cycles: the
//             block RAM read, then the comparison of its registered copy (the
//             RAM's clock-to-out and a 57-bit compare do not fit one 10 ns
//             cycle with room for routing: issue 16); a sift from the root
//             compares the copies of positions 2 and 3 without a read.
//             drop (full, ranks after the root): 2 cycles (the comparison
//             with the root is registered); insert while not full: 2 + 2m;
//             replace the root: 3 + 2m - 1; more while kept_ready_i is low.
//             Measured, n_i = 1024, 6000 records at full rate: 7.6 cycles a
//             record in random order, 17.1 ascending (every record replaces
//             the root, worst case 22), 4.7 descending.
//             Memory: 2 banks x ceil(MaxN / 2) words x 67 bits (MaxN 1024:
//             2 x 512 x 67, one RAMB36 each), plus 7 x 67-bit registers and
//             the kept record (318 bits).
// Latency:    a kept record is on kept_* from the cycle after its handshake
//             (not full) or the one after that (full: the registered compare
//             with the root); done_o rises 1 cycle after flush_i is acted on.
// Stalls:     in_ready_o is high only while the heap is idle in a frame (not
//             sifting, no kept record waiting on kept_*). kept_valid_o holds,
//             with its record and slot, until kept_ready_i. start_i aborts
//             the frame (a kept record not taken is dropped).
`include "eslam_registers.svh"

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

  output logic                      kept_valid_o,  // a record kept, to its slot
  input  logic                      kept_ready_i,
  output eslam_pkg::feature_rec_t   kept_rec_o,
  output logic [$clog2(MaxN)-1:0]   kept_slot_o,

  output logic                      done_o,    // the frame is over, every kept record sent
  output logic [$clog2(MaxN+1)-1:0] count_o    // records kept (slots 0..count_o - 1)
);

  localparam int NW    = $clog2(MaxN + 1);     // bits of a position or count
  localparam int SW    = $clog2(MaxN);         // bits of a slot
  localparam int Depth = (MaxN + 1) / 2;       // words per bank
  localparam int AW    = $clog2(Depth);
  // An entry: {score (32), strong, level (2), y (11), x (11), slot}; the
  // kept record keeps only the bits its fields use, {descriptor,
  // orientation (5)} beside them, and the zero bits are put back on the way
  // out (a_record_fits).
  localparam int KeyW  = 1 + 32 + 2 + 11 + 11;             // 57
  localparam int RecW  = KeyW + SW;                        // 67 (MaxN 1024)

  if (MaxN < 4) begin : gen_param_check
    $error("eslam_heap: MaxN must be at least 4");
  end

  typedef enum logic [2:0] {
    StIdle,      // after reset: waits for start_i
    StFill,      // frame open, heap idle: accepts a record
    StUpWait,    // sift up: the parent of pos_q is being read
    StUp,        // ... and is in rd0_r / rd1_r
    StDnWait,    // sift down: the children of pos_q are being read (or, for a
                 // record that came to a full heap, it is being compared
                 // with the root)
    StDn,        // ... and are in rd0_r / rd1_r
    StPlace,     // write rec_q to pos_q
    StDone
  } state_e;

  state_e          state_d, state_q;
  logic            flush_d, flush_q;         // flush_i seen, not yet acted on
  logic [NW-1:0]   n_d, n_q;
  logic [NW-1:0]   count_d, count_q;         // records kept
  logic [NW-1:0]   pos_d, pos_q;             // the hole being sifted
  logic            tentative_d, tentative_q; // StDnWait: the record may still be dropped
  logic            replace_d, replace_q;     // ... it ranks before the root
  logic            kids_d, kids_q;           // StDnWait: the hole has children
  logic            kept_d, kept_q;           // kept_* holds a record not yet taken

  logic [RecW-1:0]         rd0_q, rd1_q;     // registered read data of banks 0 (even), 1 (odd)
  logic [RecW-1:0]         rd0_r, rd1_r;     // ... one cycle later: what the sift compares
  logic [RecW-1:0]         root_q;           // copy of position 1
  logic [RecW-1:0]         kid2_q, kid3_q;   // copies of positions 2 and 3: a sift
                                             // from the root needs no read
  logic [RecW-1:0]         in_entry;
  logic [RecW-1:0]         rec_q;            // the entry being sifted
  logic [255:0]            desc_q;           // the record taken: its descriptor
  logic [4:0]              orient_q;         // ... and orientation
  logic                    rec_load;

  // Memory requests of the state machine: {bank 0 enable, bank 1 enable,
  // bank 0 word, bank 1 word} for one position (one_req) or both children of
  // a node (pair_req, the second only if it exists).
  localparam int ReqW = 2 + 2 * AW;
  logic [ReqW-1:0] rd_req;
  // A sift step's next read, made in the cycle before the step from the
  // registers it depends on (the wait state), so that the step's compare
  // drives only a select into the block RAM address (the address arithmetic
  // once sat on that path: 5.0 ns).
  logic [ReqW-1:0] dn_req0_q, dn_req1_q;     // StDn: the children of child 0 / 1
  logic            dn_kids0_q, dn_kids1_q;   // StDn: child 0 / 1 has children
  logic            dn_c3_q;                  // StDn: the node has a second child (a
                                             // register: that compare led into the read select)
  logic [ReqW-1:0] up_req_q;                 // StUp: the grandparent
  logic            up_odd_q, up_root_q;      // StUp: the parent is odd / the root
  logic            wr_en;
  logic [RecW-1:0] wr_data;
  logic            rd0_en, rd1_en;
  logic [AW-1:0]   rd0_addr, rd1_addr, wr_addr;

  // Rank keys: a ranks before b iff key(a) > key(b).
  logic [KeyW-1:0] key_in, key_root, key_rec, key_rd0, key_rd1;

  // The entry of the record on in_*: its slot is the next free one while
  // the heap fills, else the root's (which it replaces if it is kept).
  logic [SW-1:0] in_slot;
  assign in_slot  = (count_q < n_q) ? SW'(count_q) : root_q[SW-1:0];
  assign in_entry = {in_rec_i.score, in_rec_i.flags[0], in_rec_i.level[1:0], in_rec_i.y[10:0],
                     in_rec_i.x[10:0], in_slot};

  // {strong, score offset to unsigned, ~level, ~y, ~x}.
  function automatic logic [KeyW-1:0] key(input logic [RecW-1:0] p);
    key = {p[SW+24], ~p[RecW-1], p[RecW-2:SW+25], ~p[SW+23:SW]};
  endfunction

  assign key_in    = key(in_entry);
  assign key_root  = key(root_q);
  assign key_rec   = key(rec_q);
  assign key_rd0   = key(rd0_r);
  assign key_rd1   = key(rd1_r);

  // Position p is word p/2 - 1 of bank 0 (p even) or word (p - 1) / 2 of
  // bank 1 (p odd); the children of k are word k - 1 of bank 0 and word k of
  // bank 1.
  function automatic logic [ReqW-1:0] one_req(input logic [NW-1:0] p);
    logic [NW-1:0] half;
    half    = p >> 1;
    one_req = p[0] ? {1'b0, 1'b1, AW'(0), AW'(half)} : {1'b1, 1'b0, AW'(half - NW'(1)), AW'(0)};
  endfunction

  function automatic logic [ReqW-1:0] pair_req(input logic [NW-1:0] k, input logic both);
    pair_req = {1'b1, both, AW'(k - NW'(1)), AW'(k)};
  endfunction

  logic collecting;  // a frame's records may still come
  assign collecting = state_q == StFill || state_q == StUpWait || state_q == StUp ||
                      state_q == StDnWait || state_q == StDn || state_q == StPlace;

  // A kept record waits on kept_* while the next one would need its register.
  assign in_ready_o = state_q == StFill && !flush_q && !kept_q;

  // A sift step compares registered copies of the read data (rd0_r, rd1_r:
  // the block RAM's output is slow) and picks its next read among requests
  // computed from registers only, so the compare result drives only
  // selects: a step takes 2 cycles (read, compare).
  always_comb begin
    logic [NW-1:0]           parent, child0, child1;
    logic                    up_go;         // the hole moves to up_pos
    logic [NW-1:0]           up_pos;
    logic                    pick1, c3_ok, gt01, rec_gt0, rec_gt1, par_gt0, par_gt1;

    state_d     = state_q;
    flush_d     = flush_q;
    n_d         = n_q;
    count_d     = count_q;
    pos_d       = pos_q;
    tentative_d = 1'b0;
    replace_d   = replace_q;
    kids_d      = 1'b1;
    kept_d      = kept_q && !kept_ready_i;
    rec_load    = 1'b0;
    rd_req      = '0;
    wr_en       = 1'b0;
    wr_data     = rec_q;
    up_go       = 1'b0;
    up_pos      = pos_q;

    parent     = pos_q >> 1;
    // Sift down: the three comparisons side by side.
    c3_ok      = dn_c3_q;
    gt01       = key_rd0 > key_rd1;
    rec_gt0    = key_rec > key_rd0;
    rec_gt1    = key_rec > key_rd1;
    pick1      = c3_ok && gt01;                    // child 2k+1 is the worse one
    child0     = {pos_q[NW-2:0], 1'b0};
    child1     = {pos_q[NW-2:0], 1'b1};
    // Sift up: the parent against the record, for either bank.
    par_gt0    = key_rd0 > key_rec;
    par_gt1    = key_rd1 > key_rec;

    if (collecting && flush_i) begin
      flush_d = 1'b1;
    end

    unique case (state_q)
      StIdle: begin
      end

      StFill: begin
        if (flush_q) begin
          // The frame ends once the last kept record is taken.
          if (!kept_q) begin
            flush_d = 1'b0;
            state_d = StDone;
          end
        end else if (in_valid_i && !kept_q) begin
          rec_load = 1'b1;
          if (count_q < n_q) begin
            // Kept: insert at count + 1, then sift up.
            kept_d  = 1'b1;
            count_d = count_q + NW'(1);
            up_go   = 1'b1;
            up_pos  = count_q + NW'(1);
            if (count_q != '0) begin
              rd_req = one_req((count_q + NW'(1)) >> 1);
            end
          end else begin
            // Full: the root's children are read whether or not the record
            // ranks before the root (a read of a dropped record is
            // harmless), so the comparison drives no address.
            // The comparison with the root is registered too: StDnWait
            // drops the record or sifts it down from the root (whose
            // children are in kid2_q, kid3_q).
            replace_d   = count_q != '0 && key_in > key_root;
            tentative_d = 1'b1;
            kids_d      = count_q >= NW'(2);
            pos_d       = NW'(1);
            state_d     = StDnWait;
          end
        end
      end

      StUpWait: begin
        state_d = StUp;
      end

      StUp: begin
        wr_en = 1'b1;
        if (up_odd_q ? par_gt1 : par_gt0) begin
          // The parent ranks before the new record: it moves down, the hole
          // moves up (to the root: place; else read the next parent).
          wr_data = up_odd_q ? rd1_r : rd0_r;
          pos_d   = parent;
          if (up_root_q) begin
            state_d = StPlace;
          end else begin
            rd_req  = up_req_q;
            state_d = StUpWait;
          end
        end else begin
          state_d = StFill;
        end
      end

      StDnWait: begin
        if (tentative_q && !replace_q) begin
          state_d = StFill;         // ranks after every kept record: dropped
        end else begin
          // Kept (into the root's slot) when it came to a full heap.
          if (tentative_q) begin
            kept_d = 1'b1;
          end
          state_d = kids_q ? StDn : StPlace;
        end
      end

      StDn: begin
        wr_en = 1'b1;
        if (pick1 ? rec_gt1 : rec_gt0) begin
          // The worse child ranks after the record: it moves up, the hole
          // moves down (to a leaf: place; else read its children).
          wr_data = pick1 ? rd1_r : rd0_r;
          pos_d   = pick1 ? child1 : child0;
          if (pick1 ? dn_kids1_q : dn_kids0_q) begin
            rd_req  = pick1 ? dn_req1_q : dn_req0_q;
            state_d = StDnWait;
          end else begin
            state_d = StPlace;
          end
        end else begin
          state_d = StFill;
        end
      end

      StPlace: begin
        wr_en   = 1'b1;
        state_d = StFill;
      end

      StDone: begin
      end

      default: begin
        state_d = StIdle;
      end
    endcase

    // The first step of a sift up (from StFill, which issues its read): the
    // hole at up_pos (wait for its parent, or place at the root).
    if (up_go) begin
      pos_d   = up_pos;
      state_d = (up_pos == NW'(1)) ? StPlace : StUpWait;
    end

    if (start_i) begin
      state_d = StFill;
      flush_d = 1'b0;
      n_d     = n_i > NW'(MaxN) ? NW'(MaxN) : n_i;
      count_d = '0;
      kept_d  = 1'b0;
    end
  end

  // The phase, the count and the hole, the kept record's valid and the
  // sift's decisions.
  `ESLAM_FF(state_q, state_d, StIdle)
  `ESLAM_FF({flush_q, kept_q}, {flush_d, kept_d}, 2'b00)
  `ESLAM_FF({n_q, count_q, pos_q}, {n_d, count_d, pos_d}, '0)
  `ESLAM_FF({tentative_q, replace_q, kids_q}, {tentative_d, replace_d, kids_d}, 3'b000)

  // The next step's reads (see dn_req0_q): StUpWait always precedes StUp,
  // StDnWait StDn.
  always_ff @(posedge clk_i) begin
    if (state_q == StUpWait) begin
      up_req_q  <= one_req(pos_q >> 2);
      up_odd_q  <= pos_q[1];
      up_root_q <= (pos_q >> 1) == NW'(1);
    end
    if (state_q == StDnWait) begin
      dn_req0_q  <= pair_req({pos_q[NW-2:0], 1'b0}, {pos_q[NW-2:0], 2'b01} <= {1'b0, count_q});
      dn_req1_q  <= pair_req({pos_q[NW-2:0], 1'b1}, {pos_q[NW-2:0], 2'b11} <= {1'b0, count_q});
      dn_kids0_q <= {pos_q[NW-2:0], 2'b00} <= {1'b0, count_q};
      dn_kids1_q <= {pos_q[NW-2:0], 2'b10} <= {1'b0, count_q};
      dn_c3_q    <= {pos_q, 1'b1} <= {1'b0, count_q};
    end
  end

  // Bank requests and the write address.
  always_comb begin
    {rd0_en, rd1_en, rd0_addr, rd1_addr} = rd_req;
    wr_addr = pos_q[0] ? AW'(pos_q >> 1) : AW'((pos_q >> 1) - NW'(1));
  end

  // Block RAMs: one registered read and one write port each. Datapath only:
  // everything read was written in this frame. Plain vectors inside: Yosys
  // 0.23 turns an array of packed structs into one register.
  eslam_ram_1r1w #(.Width(RecW), .Depth(Depth)) u_bank0 (
    .clk_i, .we_i(wr_en && !pos_q[0]), .waddr_i(wr_addr), .wdata_i(wr_data),
    .re_i(rd0_en), .raddr_i(rd0_addr), .rdata_o(rd0_q)
  );
  eslam_ram_1r1w #(.Width(RecW), .Depth(Depth)) u_bank1 (
    .clk_i, .we_i(wr_en && pos_q[0]), .waddr_i(wr_addr), .wdata_i(wr_data),
    .re_i(rd1_en), .raddr_i(rd1_addr), .rdata_o(rd1_q)
  );

  // Datapath registers: qualified by the state (root_q by count_q != 0).
  always_ff @(posedge clk_i) begin
    if (wr_en && pos_q == NW'(1)) begin
      root_q <= wr_data;
    end
    if (rec_load) begin
      rec_q    <= in_entry;
      desc_q   <= in_rec_i.descriptor;
      orient_q <= in_rec_i.orientation[4:0];
    end
    if (wr_en && pos_q == NW'(2)) begin
      kid2_q <= wr_data;
    end
    if (wr_en && pos_q == NW'(3)) begin
      kid3_q <= wr_data;
    end
    // What the next StDn compares: the root's children from their copies.
    if (state_q == StDnWait && pos_q == NW'(1)) begin
      rd0_r <= kid2_q;
      rd1_r <= kid3_q;
    end else begin
      rd0_r <= rd0_q;
      rd1_r <= rd1_q;
    end
  end

  // The kept record: the one taken last (rec_q holds it with its slot until
  // the next handshake, which waits for kept_q to fall).
  always_comb begin
    kept_rec_o             = '0;
    kept_rec_o.descriptor  = desc_q;
    kept_rec_o.score       = rec_q[RecW-1 -: 32];
    kept_rec_o.flags       = {7'd0, rec_q[SW+24]};
    kept_rec_o.orientation = {3'd0, orient_q};
    kept_rec_o.level       = {6'd0, rec_q[SW+23:SW+22]};
    kept_rec_o.y           = {5'd0, rec_q[SW+21:SW+11]};
    kept_rec_o.x           = {5'd0, rec_q[SW+10:SW]};
  end
  assign kept_valid_o = kept_q;
  assign kept_slot_o  = rec_q[SW-1:0];
  assign done_o       = state_q == StDone;
  assign count_o      = count_q;

`ifndef SYNTHESIS
  a_kept_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      kept_valid_o && !kept_ready_i && !start_i |=>
      kept_valid_o && $stable({kept_rec_o, kept_slot_o}));
  // Every record fits the bits the heap keeps (docs/spec.md, the record).
  a_record_fits: assert property (@(posedge clk_i) disable iff (!rst_ni)
      in_valid_i && in_ready_o |-> in_rec_i.x[15:11] == '0 && in_rec_i.y[15:11] == '0 &&
      in_rec_i.level[7:2] == '0 && in_rec_i.orientation[7:5] == '0 &&
      in_rec_i.flags[7:1] == '0 && in_rec_i.reserved0 == '0 && in_rec_i.reserved1 == '0);
  a_kept_bound: assert property (@(posedge clk_i) disable iff (!rst_ni)
      count_q <= n_q && n_q <= NW'(MaxN));
  a_slot_bound: assert property (@(posedge clk_i) disable iff (!rst_ni)
      kept_valid_o |-> NW'(kept_slot_o) < count_q);
  a_no_read_of_written_word: assert property (@(posedge clk_i) disable iff (!rst_ni)
      !(wr_en && (pos_q[0] ? rd1_en && rd1_addr == wr_addr : rd0_en && rd0_addr == wr_addr)));
  a_write_in_heap: assert property (@(posedge clk_i) disable iff (!rst_ni)
      wr_en |-> pos_q != '0 && pos_q <= NW'(MaxN));
  // Every position read is one of this frame's.
  a_read_in_heap: assert property (@(posedge clk_i) disable iff (!rst_ni)
      (!rd0_en || (NW+1)'({rd0_addr, 1'b0}) + (NW+1)'(2) <= (NW+1)'(count_q)) &&
      (!rd1_en || (NW+1)'({rd1_addr, 1'b1}) <= (NW+1)'(count_q)));
  // A sift compares the data of the read two cycles before.
  a_sift_read: assert property (@(posedge clk_i) disable iff (!rst_ni)
      (state_q == StUpWait || state_q == StDnWait) |-> !rd0_en && !rd1_en);
`endif

endmodule

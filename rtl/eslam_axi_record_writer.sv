// eslam_axi_record_writer: the AXI Interface's record side (paper Fig. 3 and
// 4, "the computation results stored in the Heap are written back to
// SDRAM"): writes each feature record the heap keeps to its slot of the
// result buffer, while the frame is still being extracted (issue 17).
//
// Job:        start_i (while idle) latches base_i and size_i (the extractor
//             checked them: multiples of 8, below 2^32) and clears the
//             status. A record (48 bytes, 6 little-endian 64-bit words,
//             feature_rec_t) with slot s goes to base_i + 48 s, if it fits
//             (48 s + 48 <= size_i); else it is dropped and overflow_o set.
//             A record is one INCR burst of 6 beats, or two where it crosses
//             a 4 KiB boundary; records go out in the order they came, so a
//             slot written twice holds the later record. slots_o = the
//             highest slot written + 1 (the heap fills slots in order, so it
//             is min(kept, room)). A BRESP other than OKAY sets error_o; from
//             then on, and after abort_i, records are taken and dropped (a
//             record whose first AW is out still sends all its beats, and
//             every B is awaited). busy_o is high while a record or a B
//             response is outstanding.
// Structure:  a FIFO of FifoDepth records (LUT RAM), then two stages: A
//             computes the record's address and issues its AW(s), B sends the
//             6 W beats of the record before, whose AWs were all accepted; so
//             the AWs of one record go out while the beats of the one before
//             do, and the W channel is busy 6 of every 6 cycles while records
//             wait.
// Latency:    a record pushed into an empty writer: AW 4 cycles later (FIFO
//             3, address 1), its first W beat 2 cycles after AW is accepted.
// Throughput: one record per 6 cycles (W-bound), up to MaxBursts bursts
//             awaiting B.
// Stalls:     in_ready_o = the FIFO has room; AW and W come from registers
//             and hold until accepted (valid never waits for ready); BREADY
//             is always high.
// Ports:      an AXI4 master as eslam_pkg::axi_req_t / axi_rsp_t that only
//             writes (AR and R idle); ID 0.
`include "eslam_registers.svh"

module eslam_axi_record_writer #(
  parameter int SlotW     = 10,  // bits of a slot (MAX_FEATURES 1024)
  parameter int FifoDepth = 16,  // records waiting, at least 2
  parameter int MaxBursts = 16   // bursts awaiting B: a power of two, >= 2
) (
  input  logic                    clk_i,
  input  logic                    rst_ni,

  input  logic                    start_i,
  input  logic [31:0]             base_i,    // multiple of 8
  input  logic [31:0]             size_i,    // bytes, multiple of 8
  input  logic                    abort_i,   // drop the records still waiting
  output logic                    busy_o,
  output logic                    error_o,   // a BRESP other than OKAY (until start_i)
  output logic                    overflow_o,// a record past the buffer was dropped
  output logic [SlotW:0]          slots_o,   // highest slot written + 1

  input  logic                    in_valid_i,
  output logic                    in_ready_o,
  input  eslam_pkg::feature_rec_t in_rec_i,
  input  logic [SlotW-1:0]        in_slot_i,

  output eslam_pkg::axi_req_t     axi_req_o,
  input  eslam_pkg::axi_rsp_t     axi_rsp_i
);

  localparam int QW = $clog2(MaxBursts);
  // The FIFO keeps the bits a record uses (eslam_heap's, a_record_fits):
  // {descriptor, score, strong, orientation (5), level (2), y (11), x (11)}.
  localparam int RecW = 256 + 32 + 1 + 5 + 2 + 11 + 11;   // 318
  localparam int EntW = RecW + SlotW;

  if (MaxBursts < 2 || (MaxBursts & (MaxBursts - 1)) != 0) begin : gen_bursts_check
    $error("eslam_axi_record_writer: MaxBursts must be a power of two, at least 2");
  end

  // ------------------------------------------------------------- the FIFO
  logic [EntW-1:0] push_ent, head_ent;
  logic            head_valid, head_pop, fifo_behind;
  logic [$clog2(FifoDepth+1):0] unused_count;

  assign push_ent = {in_rec_i.descriptor, in_rec_i.score, in_rec_i.flags[0],
                     in_rec_i.orientation[4:0], in_rec_i.level[1:0], in_rec_i.y[10:0],
                     in_rec_i.x[10:0], in_slot_i};

  eslam_sync_fifo #(.Width(EntW), .Depth(FifoDepth), .InLut(1)) u_records (
    .clk_i, .rst_ni, .clear_i(start_i),
    .push_valid_i(in_valid_i), .push_ready_o(in_ready_o), .push_data_i(push_ent),
    .pop_valid_o(head_valid), .pop_ready_i(head_pop), .pop_data_o(head_ent),
    .count_o(unused_count), .behind_o(fifo_behind)
  );

  // ------------------------------------------------ status and the buffer
  logic [31:0]    base_q;
  logic [32:0]    size_q;
  logic           error_d, error_q, overflow_d, overflow_q, abort_d, abort_q;
  logic [SlotW:0] slots_d, slots_q;
  logic           drop;   // records are taken and dropped
  assign drop = error_q || abort_q;

  // ------------------------------------------------- stage A: the address
  // A holds a record from the FIFO. The cycle it arrives (a_new_q) its
  // address and whether it fits are in registers and the first burst's
  // length is computed; then its AW(s) are loaded (a_issued_q: all of
  // them), and once the last was accepted it moves to B, when B is free.
  logic             a_valid_q, a_new_q, a_fits_q, a_split_q, a_second_q, a_issued_q;
  logic             a_valid_d, a_second_d, a_issued_d;
  logic [31:0]      a_addr_q;
  logic [2:0]       a_first_q;     // beats of the first burst, 1..6
  logic [RecW-1:0]  a_rec_q;
  logic [SlotW-1:0] a_slot_q;
  logic [SlotW-1:0] h_slot;
  logic [32:0]      h_off;         // 48 slot
  logic [4:0]       to_4k;
  logic             aw_free, aw_valid, aw_load, a_done, a_to_b, a_free, a_take;
  logic [31:0]      aw_addr;
  logic [3:0]       aw_len;
  logic [QW:0]      outstanding_d, outstanding_q;
  eslam_pkg::axi_ar_chan_t aw_chan;

  logic             b_valid_q, b_end;  // stage B (below) holds a record / sends its last beat

  assign h_slot = head_ent[SlotW-1:0];
  assign h_off  = 33'({h_slot, 5'd0}) + 33'({h_slot, 4'd0});

  // The first AW at the record's address, the second (split) after the
  // first's beats; none while MaxBursts wait for B.
  assign to_4k    = eslam_pkg::beats_to_4k(a_addr_q[11:3]);
  assign aw_load  = a_valid_q && !a_new_q && a_fits_q && !a_issued_q && aw_free &&
                    (outstanding_q != (QW+1)'(MaxBursts));
  assign aw_addr  = a_second_q ? a_addr_q + {26'd0, a_first_q, 3'd0} : a_addr_q;
  assign aw_len   = a_second_q ? 4'(3'd5 - a_first_q) : 4'(a_first_q - 3'd1);
  assign a_done   = a_valid_q && !a_new_q && (!a_fits_q || (a_issued_q && !aw_valid));
  assign a_to_b   = a_done && a_fits_q && (!b_valid_q || b_end);
  assign a_free   = a_done && (!a_fits_q || a_to_b);
  // A takes the next record from the FIFO when it is empty or frees; after
  // an error or an abort the FIFO's records are dropped.
  assign a_take   = head_valid && !drop && (!a_valid_q || a_free);
  assign head_pop = a_take || drop;

  always_comb begin
    a_valid_d  = a_take || (a_valid_q && !a_free);
    a_second_d = a_second_q;
    a_issued_d = a_issued_q;
    if (a_take) begin
      a_second_d = 1'b0;
      a_issued_d = 1'b0;
    end else if (aw_load) begin
      a_second_d = 1'b1;
      a_issued_d = a_second_q || !a_split_q;
    end
  end

  `ESLAM_FF({a_valid_q, a_new_q, a_second_q, a_issued_q},
            {a_valid_d, a_take, a_second_d, a_issued_d}, 4'b0000)

  always_ff @(posedge clk_i) begin
    if (a_take) begin
      a_rec_q  <= head_ent[EntW-1:SlotW];
      a_slot_q <= h_slot;
      a_addr_q <= base_q + h_off[31:0];
      a_fits_q <= h_off + 33'd48 <= size_q;
    end
    if (a_new_q) begin
      // The first burst: up to the 4 KiB boundary, at most 6 beats.
      a_first_q <= (to_4k < 5'd6) ? to_4k[2:0] : 3'd6;
      a_split_q <= to_4k < 5'd6;
    end
  end

  eslam_axi_addr_chan u_aw (
    .clk_i, .rst_ni,
    .load_i(aw_load), .addr_i(aw_addr), .len_i(aw_len), .free_o(aw_free),
    .valid_o(aw_valid), .ready_i(axi_rsp_i.aw_ready), .chan_o(aw_chan)
  );

  // ---------------------------------------------------- stage B: the beats
  // B: the record whose AWs were accepted, a beat a cycle; w_last on the
  // last beat of each burst.
  logic            b_split_q;
  logic [RecW-1:0] b_rec_q;
  logic [2:0]      b_first_q;
  logic [2:0]      beat_d, beat_q;  // the next beat of b_rec_q
  logic            w_valid_d, w_valid_q, w_last_q, w_load;
  logic [63:0]     w_data_q, beat_word;
  logic [383:0]    b_bits;

  assign b_bits = {b_rec_q[RecW-1 -: 256],                        // descriptor (words 2..5)
                   32'd0, b_rec_q[61:30],                        // reserved1, score
                   8'd0, 7'd0, b_rec_q[29], 3'd0, b_rec_q[28:24],// reserved0, flags, orientation
                   6'd0, b_rec_q[23:22], 5'd0, b_rec_q[21:11],   // level, y
                   5'd0, b_rec_q[10:0]};                         // x
  always_comb begin
    beat_word = '0;
    for (int k = 0; k < 6; k++) begin
      if (beat_q == 3'(k)) beat_word = b_bits[64*k +: 64];
    end
  end
  assign w_load = b_valid_q && (!w_valid_q || axi_rsp_i.w_ready);
  assign b_end  = w_load && beat_q == 3'd5;
  assign beat_d = a_to_b ? 3'd0 : (w_load ? beat_q + 3'd1 : beat_q);
  assign w_valid_d = w_load || (w_valid_q && !axi_rsp_i.w_ready);

  `ESLAM_FF(b_valid_q, a_to_b || (b_valid_q && !b_end), 1'b0)
  `ESLAM_FF({beat_q, w_valid_q}, {beat_d, w_valid_d}, '0)

  always_ff @(posedge clk_i) begin
    if (a_to_b) begin
      b_rec_q   <= a_rec_q;
      b_first_q <= a_first_q;
      b_split_q <= a_split_q;
    end
    if (w_load) begin
      w_data_q <= beat_word;
      w_last_q <= beat_q == 3'd5 || (b_split_q && beat_q == b_first_q - 3'd1);
    end
  end

  // ------------------------------------------------ B responses, status
  logic b_fire;
  assign b_fire = axi_rsp_i.b_valid && (outstanding_q != '0);

  always_comb begin
    outstanding_d = outstanding_q + (QW+1)'(aw_load) - (QW+1)'(b_fire);
    error_d       = error_q || (b_fire && axi_rsp_i.b.resp != 2'b00);
    overflow_d    = overflow_q || (a_done && !a_fits_q);
    abort_d       = abort_q || abort_i;
    slots_d       = slots_q;
    if (a_to_b && (SlotW + 1)'(a_slot_q) >= slots_q) begin
      slots_d = (SlotW + 1)'(a_slot_q) + (SlotW + 1)'(1);
    end
    if (start_i) begin
      error_d    = 1'b0;
      overflow_d = 1'b0;
      abort_d    = 1'b0;
      slots_d    = '0;
    end
  end

  `ESLAM_FF(outstanding_q, outstanding_d, '0)
  `ESLAM_FF({error_q, overflow_q, abort_q}, {error_d, overflow_d, abort_d}, 3'b000)
  `ESLAM_FF(slots_q, slots_d, '0)

  always_ff @(posedge clk_i) begin
    if (start_i) begin
      base_q <= base_i;
      size_q <= 33'(size_i);
    end
  end

  assign busy_o     = head_valid || fifo_behind || a_valid_q || b_valid_q || w_valid_q ||
                      outstanding_q != '0;
  assign error_o    = error_q;
  assign overflow_o = overflow_q;
  assign slots_o    = slots_q;

  always_comb begin
    axi_req_o          = '0;         // AR and R idle
    axi_req_o.aw       = aw_chan;
    axi_req_o.aw_valid = aw_valid;
    axi_req_o.w.data   = w_data_q;
    axi_req_o.w.strb   = 8'hff;
    axi_req_o.w.last   = w_last_q;
    axi_req_o.w_valid  = w_valid_q;
    axi_req_o.b_ready  = 1'b1;
  end

  logic unused_rsp;
  assign unused_rsp = ^{axi_rsp_i.ar_ready, axi_rsp_i.r_valid, axi_rsp_i.r, axi_rsp_i.b.id,
                        in_rec_i.reserved0, in_rec_i.reserved1, in_rec_i.flags[7:1],
                        in_rec_i.orientation[7:5], in_rec_i.level[7:2], in_rec_i.y[15:11],
                        in_rec_i.x[15:11], unused_count};

`ifndef SYNTHESIS
  a_w_stable: assert property (@(posedge clk_i) disable iff (!rst_ni)
      axi_req_o.w_valid && !axi_rsp_i.w_ready |=> axi_req_o.w_valid && $stable(axi_req_o.w));
  a_aw_in_buffer: assert property (@(posedge clk_i) disable iff (!rst_ni)
      aw_load |-> 33'(aw_addr) + {25'd0, aw_len + 4'd1, 3'd0} <= 33'(base_q) + size_q);
  a_no_b_underflow: assert property (@(posedge clk_i) disable iff (!rst_ni)
      outstanding_q <= (QW+1)'(MaxBursts));
  // start_i comes only when the last run's records are all out.
  a_start_idle: assert property (@(posedge clk_i) disable iff (!rst_ni)
      start_i |-> !a_valid_q && !b_valid_q && !w_valid_q);
`endif

endmodule

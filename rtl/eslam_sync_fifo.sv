// eslam_sync_fifo: a first-word-fall-through FIFO in block RAM, its head in
// a flip-flop register (not the RAM's slow clock-to-out: issue 16).
//
// Job:        stores up to Depth + 2 words: Depth in the memory, one in the
//             memory's registered read port (stage A), one in the head
//             register (stage B, pop_data_o). A moves to B when B is empty
//             or popped; the memory is read into A when A is empty or moves.
// Latency:    a word pushed at cycle t can be popped at t + 3.
// Throughput: one push and one pop per cycle.
// Stalls:     push_ready_o = the memory is not full (a register compare);
//             pop_valid_o holds, with its data, until pop_ready_i. count_o
//             counts the words behind the head (memory and stage A), so
//             pop_valid_o || count_o != 0 is "not empty"; behind_o is
//             count_o != 0 without count_o's add (issue 16).
`include "eslam_registers.svh"

module eslam_sync_fifo #(
  parameter int Width = 8,
  parameter int Depth = 16,  // at least 2 (a power of two or not: the pointers wrap at Depth)
  parameter bit InLut = 1'b0 // the memory in LUT RAM (eslam_ram_1r1w), else the tool's choice
) (
  input  logic                     clk_i,
  input  logic                     rst_ni,
  input  logic                     clear_i,
  input  logic                     push_valid_i,
  output logic                     push_ready_o,
  input  logic [Width-1:0]         push_data_i,
  output logic                     pop_valid_o,
  input  logic                     pop_ready_i,
  output logic [Width-1:0]         pop_data_o,
  output logic [$clog2(Depth+1):0] count_o,     // words behind the head (memory and stage A)
  output logic                     behind_o      // count_o != 0
);

  localparam int AddrW = $clog2(Depth);

  if (Depth < 2) begin : gen_depth_check
    $error("eslam_sync_fifo: Depth must be at least 2");
  end

  function automatic logic [AddrW-1:0] next(input logic [AddrW-1:0] p);
    next = (32'(p) == Depth - 1) ? '0 : p + AddrW'(1);
  endfunction

  logic [AddrW-1:0] wr_d, wr_q, rd_d, rd_q;
  logic [AddrW:0]   count_d, count_q; // words in the memory
  logic [AddrW:0]   count_inc, count_dec;
  logic             a_valid_d, a_valid_q, b_valid_d, b_valid_q;
  logic [Width-1:0] a_data, b_q;
  logic             push, fetch, a_to_b;

  assign count_inc    = count_q + (AddrW+1)'(1);
  assign count_dec    = count_q - (AddrW+1)'(1);
  assign push_ready_o = count_q != (AddrW+1)'(Depth);
  assign push         = push_valid_i && push_ready_o;
  assign a_to_b       = a_valid_q && (!b_valid_q || pop_ready_i);
  assign fetch        = (count_q != '0) && (!a_valid_q || a_to_b);

  always_comb begin
    wr_d      = push ? next(wr_q) : wr_q;
    rd_d      = fetch ? next(rd_q) : rd_q;
    // Both neighbours from the register, picked late by push and fetch.
    unique case ({push, fetch})
      2'b10:   count_d = count_inc;
      2'b01:   count_d = count_dec;
      default: count_d = count_q;
    endcase
    a_valid_d = fetch || (a_valid_q && !a_to_b);
    b_valid_d = a_to_b || (b_valid_q && !pop_ready_i);
    if (clear_i) begin
      wr_d      = '0;
      rd_d      = '0;
      count_d   = '0;
      a_valid_d = 1'b0;
      b_valid_d = 1'b0;
    end
  end

  `ESLAM_FF(wr_q, wr_d, '0)
  `ESLAM_FF(rd_q, rd_d, '0)
  `ESLAM_FF(count_q, count_d, '0)
  `ESLAM_FF(a_valid_q, a_valid_d, 1'b0)
  `ESLAM_FF(b_valid_q, b_valid_d, 1'b0)

  `ESLAM_FFLNR(b_q, a_data, a_to_b)

  eslam_ram_1r1w #(.Width(Width), .Depth(Depth), .InLut(InLut)) u_mem (
    .clk_i, .we_i(push), .waddr_i(wr_q), .wdata_i(push_data_i),
    .re_i(fetch), .raddr_i(rd_q), .rdata_o(a_data)
  );

  assign pop_valid_o = b_valid_q;
  assign pop_data_o  = b_q;
  assign count_o     = ($clog2(Depth+1)+1)'(count_q) + ($clog2(Depth+1)+1)'(a_valid_q);
  assign behind_o    = (count_q != '0) || a_valid_q;

endmodule

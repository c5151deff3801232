// eslam_sync_fifo: a first-word-fall-through FIFO in block RAM.
//
// Job:        stores up to Depth + 1 words (Depth in the memory, one in the
//             output register, which is the memory's registered read port).
// Latency:    a word pushed at cycle t can be popped at t + 2.
// Throughput: one push and one pop per cycle.
// Stalls:     push_ready_o = the memory is not full; pop_valid_o holds, with
//             its data, until pop_ready_i.
module eslam_sync_fifo #(
  parameter int Width = 8,
  parameter int Depth = 16   // a power of two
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
  output logic [$clog2(Depth):0]   count_o      // words in the memory (not the output)
);

  localparam int AddrW = $clog2(Depth);

  if ((1 << AddrW) != Depth) begin : gen_depth_check
    $error("eslam_sync_fifo: Depth must be a power of two");
  end

  logic [AddrW-1:0] wr_q, rd_q;
  logic [AddrW:0]   count_q;
  logic             out_valid_q;
  logic             push, fetch;

  assign push_ready_o = count_q != (AddrW+1)'(Depth);
  assign push         = push_valid_i && push_ready_o;
  assign fetch        = (count_q != '0) && (!out_valid_q || pop_ready_i);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wr_q        <= '0;
      rd_q        <= '0;
      count_q     <= '0;
      out_valid_q <= 1'b0;
    end else if (clear_i) begin
      wr_q        <= '0;
      rd_q        <= '0;
      count_q     <= '0;
      out_valid_q <= 1'b0;
    end else begin
      if (push) begin
        wr_q <= wr_q + AddrW'(1);
      end
      if (fetch) begin
        rd_q <= rd_q + AddrW'(1);
      end
      count_q <= count_q + (AddrW+1)'(push) - (AddrW+1)'(fetch);
      if (fetch) begin
        out_valid_q <= 1'b1;
      end else if (pop_ready_i) begin
        out_valid_q <= 1'b0;
      end
    end
  end

  eslam_ram_1r1w #(.Width(Width), .Depth(Depth)) u_mem (
    .clk_i, .we_i(push), .waddr_i(wr_q), .wdata_i(push_data_i),
    .re_i(fetch), .raddr_i(rd_q), .rdata_o(pop_data_o)
  );

  assign pop_valid_o = out_valid_q;
  assign count_o     = count_q;

endmodule

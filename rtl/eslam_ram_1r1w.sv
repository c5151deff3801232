// eslam_ram_1r1w: a simple dual-port RAM, one write port and one registered
// read port: the block RAM template of the heap banks, the FIFO and the
// Descriptor Cache. InLut 1 asks the tools for LUT RAM (ram_style
// "distributed", which Yosys and Vivado both take; otherwise "auto", their
// own choice): the same behaviour, LUTs instead of block RAM.
//
// Job:        we_i writes wdata_i to word waddr_i. re_i reads word raddr_i
//             into rdata_o, which holds until the next re_i. A read of the
//             word written in the same cycle returns the old word. Datapath
//             only: no reset, and a word never written reads undefined.
// Latency:    1 cycle from re_i to rdata_o.
// Throughput: one write and one read per cycle.
// Stalls:     none; the caller holds rdata_o by keeping re_i low.
module eslam_ram_1r1w #(
  parameter int Width = 8,
  parameter int Depth = 16,    // words, at least 2
  parameter bit InLut = 1'b0   // LUT RAM rather than block RAM
) (
  input  logic                     clk_i,

  input  logic                     we_i,
  input  logic [$clog2(Depth)-1:0] waddr_i,
  input  logic [Width-1:0]         wdata_i,

  input  logic                     re_i,
  input  logic [$clog2(Depth)-1:0] raddr_i,
  output logic [Width-1:0]         rdata_o
);

  if (Depth < 2) begin : gen_depth_check
    $error("eslam_ram_1r1w: Depth must be at least 2");
  end

  // "auto" leaves the choice to the tool, as without the attribute.
  localparam RamStyle = InLut ? "distributed" : "auto";

  (* ram_style = RamStyle *) logic [Width-1:0] mem_q [Depth];
  logic [Width-1:0] rdata_q;

  always_ff @(posedge clk_i) begin
    if (we_i) begin
      mem_q[waddr_i] <= wdata_i;
    end
    if (re_i) begin
      rdata_q <= mem_q[raddr_i];
    end
  end

  assign rdata_o = rdata_q;

endmodule

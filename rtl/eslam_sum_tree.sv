// eslam_sum_tree: the sum of N signed terms as a pipelined adder tree, so
// that a wide sum meets the clock (issue 16: no long add chain in a cycle).
//
// Job:        sum_o = the sum of the N InW-bit signed terms of terms_i (term k
//             at [InW*k +: InW]), exact when it fits OutW bits. Each stage
//             adds groups of up to Group terms (Group - 1 chained adds of
//             words that grow by $clog2(Group) bits a stage, capped at OutW)
//             and registers the partial sums; no multiplier, so nothing maps
//             to a DSP. Stages beyond the tree's own (MinStages) only
//             register, to keep trees of different N in step.
// Latency:    Stages = max(ceil(log_Group N), MinStages, 1) cycles.
// Throughput: one sum per enabled cycle.
// Stalls:     every stage holds while en_i is low (the caller's pipeline
//             advance); the stages carry no valid bits of their own.
module eslam_sum_tree #(
  parameter int N         = 8,
  parameter int InW       = 8,
  parameter int OutW      = 16,
  parameter int Group     = 4,
  parameter int MinStages = 1
) (
  input  logic                   clk_i,
  input  logic                   en_i,
  input  logic [N*InW-1:0]       terms_i,
  output logic signed [OutW-1:0] sum_o
);

  // Terms entering stage s (stage 0 takes terms_i).
  function automatic int terms_at(input int s);
    int t;
    t = N;
    for (int k = 0; k < s; k++) t = (t + Group - 1) / Group;
    terms_at = t;
  endfunction

  // The width of a term entering stage s.
  function automatic int width_at(input int s);
    int w;
    w = InW + s * $clog2(Group);
    width_at = (w > OutW) ? OutW : w;
  endfunction

  // Where stage s's input terms start in the chain below.
  function automatic int offset_at(input int s);
    int o;
    o = 0;
    for (int k = 0; k < s; k++) o = o + terms_at(k) * width_at(k);
    offset_at = o;
  endfunction

  function automatic int stages_of(input int n);
    int s, t;
    s = 0;
    t = n;
    for (int k = 0; k < 32; k++) begin
      if (t > 1) begin
        t = (t + Group - 1) / Group;
        s = s + 1;
      end
    end
    if (s < MinStages) s = MinStages;
    stages_of = (s < 1) ? 1 : s;
  endfunction

  localparam int Stages = stages_of(N);
  localparam int ChainW = offset_at(Stages + 1);

  if (N < 1 || InW < 1 || OutW < InW || Group < 2) begin : gen_param_check
    $error("eslam_sum_tree: needs N >= 1, InW >= 1, OutW >= InW and Group >= 2");
  end

  // Stage s's input terms at [offset_at(s) +: terms_at(s) * width_at(s)]:
  // terms_i for s = 0, the registered sums of stage s - 1 after it.
  logic [ChainW-1:0] chain;

  assign chain[N*InW-1:0] = terms_i;

  for (genvar s = 0; s < Stages; s++) begin : gen_stage
    localparam int TIn    = terms_at(s);
    localparam int TOut   = terms_at(s + 1);
    localparam int WIn    = width_at(s);
    localparam int WOut   = width_at(s + 1);
    localparam int OffIn  = offset_at(s);
    localparam int OffOut = offset_at(s + 1);

    logic [TOut*WOut-1:0] sum_d, sum_q;

    always_comb begin
      for (int g = 0; g < TOut; g++) begin
        logic signed [WOut-1:0] acc;
        acc = '0;
        for (int j = 0; j < Group; j++) begin
          if (g * Group + j < TIn) begin
            acc = acc + WOut'($signed(chain[OffIn + (g * Group + j) * WIn +: WIn]));
          end
        end
        sum_d[g*WOut +: WOut] = acc;
      end
    end

    always_ff @(posedge clk_i) begin
      if (en_i) begin
        sum_q <= sum_d;
      end
    end

    assign chain[OffOut +: TOut*WOut] = sum_q;
  end

  assign sum_o = OutW'($signed(chain[offset_at(Stages) +: width_at(Stages)]));

endmodule

// eslam_pipe_delay: a Stages-deep pipeline register chain for side data, so
// that it moves in lockstep beside a compute block of the same latency (both
// hold their whole pipeline under the same stall).
//
// Job:        out = in delayed by Stages accepted cycles.
// Latency:    Stages cycles. Throughput: one item per cycle.
// Stalls:     the chain holds while out_valid_o && !out_ready_i;
//             in_ready_o = !out_valid_o || out_ready_i (bubbles are kept).
module eslam_pipe_delay #(
  parameter int Width  = 8,
  parameter int Stages = 2
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             in_valid_i,
  output logic             in_ready_o,
  input  logic [Width-1:0] in_data_i,
  output logic             out_valid_o,
  input  logic             out_ready_i,
  output logic [Width-1:0] out_data_o
);

  if (Stages < 1) begin : gen_stages_check
    $error("eslam_pipe_delay: Stages must be at least 1");
  end

  logic                    advance;
  logic [Stages-1:0]       valid_q;
  logic [Width*Stages-1:0] data_q;    // stage k at [Width*k +: Width]

  assign advance    = !valid_q[Stages-1] || out_ready_i;
  assign in_ready_o = advance;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else if (advance) begin
      valid_q[0] <= in_valid_i;
      for (int k = 1; k < Stages; k++) begin
        valid_q[k] <= valid_q[k-1];
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (advance) begin
      data_q[0 +: Width] <= in_data_i;
      for (int k = 1; k < Stages; k++) begin
        data_q[Width*k +: Width] <= data_q[Width*(k-1) +: Width];
      end
    end
  end

  assign out_valid_o = valid_q[Stages-1];
  assign out_data_o  = data_q[Width*(Stages-1) +: Width];

endmodule

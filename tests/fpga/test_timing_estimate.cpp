// fpga/yosys/timing.sh (make timing-estimate) on two small blocks of our own,
// written here: a register-to-register path through a 32-bit adder (eight
// CARRY4 in a row) and the same adder with a register in the middle. Checks
// that the report names the path's start and end nets and its cells, that
// the figure is the one sta computed (CARRY4 arcs included), that the bar
// decides the exit status (3 over the bar, 0 within), that the pipelined
// adder is faster, and that bad input stops with a message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>

#include "support/shell.h"
#include "support/temp_dir.h"

namespace {

using ::testing::HasSubstr;

using eslam::test::run_shell;
using eslam::test::ScriptRun;
using eslam::test::TempDir;

const std::string kRoot = ESLAM_SOURCE_DIR;

// sum_q <= a_q + b_q with registered inputs (asynchronous reset: FDCE, whose
// clear arc is no data path); Stages 2 splits the add in two 16-bit halves
// with the carry registered between them.
const char* kAdder = R"(
module adder_t #(parameter int Stages = 1) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic [31:0] a_i, b_i,
  output logic [31:0] sum_o
);
  logic [31:0] a_q, b_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      a_q <= '0;
      b_q <= '0;
    end else begin
      a_q <= a_i;
      b_q <= b_i;
    end
  end
  if (Stages == 1) begin : g_one
    always_ff @(posedge clk_i) sum_o <= a_q + b_q;
  end else begin : g_two
    logic [16:0] low_q;
    logic [15:0] a_hi_q, b_hi_q;
    always_ff @(posedge clk_i) begin
      low_q  <= {1'b0, a_q[15:0]} + {1'b0, b_q[15:0]};
      a_hi_q <= a_q[31:16];
      b_hi_q <= b_q[31:16];
      sum_o  <= {a_hi_q + b_hi_q + 16'(low_q[16]), low_q[15:0]};
    end
  end
endmodule
module adder_one (input logic clk_i, rst_ni, input logic [31:0] a_i, b_i, output logic [31:0] sum_o);
  adder_t #(.Stages(1)) u_add (.*);
endmodule
module adder_two (input logic clk_i, rst_ni, input logic [31:0] a_i, b_i, output logic [31:0] sum_o);
  adder_t #(.Stages(2)) u_add (.*);
endmodule
)";

struct Estimate {
  ScriptRun run;
  double ns = -1;  // the worst path, as the table prints it
};

class TimingEstimate : public ::testing::Test {
 protected:
  void SetUp() override {
    if (run_shell("command -v yosys >/dev/null").status != 0)
      GTEST_SKIP() << "yosys not installed (make setup)";
    std::ofstream(dir_.file("adder.sv")) << kAdder;
    // A source list outside the repository: absolute paths are not allowed
    // (paths are relative to the root), so the list names the file from there.
    std::ofstream(dir_.file("adder.f")) << "# test list\n"
                                        << std::filesystem::relative(dir_.file("adder.sv"), kRoot)
                                               .string()
                                        << "\n";
  }

  Estimate estimate(const std::string& top, const std::string& bar = "",
                    const std::string& params = "") {
    Estimate e;
    e.run = run_shell("cd " + kRoot + " && " + (bar.empty() ? "" : "TIMING_BAR_NS=" + bar + " ") +
                      (params.empty() ? "" : "ESLAM_SYNTH_PARAMS='" + params + "' ") +
                      "ESLAM_SYNTH_DIR=" + dir_.file("out") + " fpga/yosys/timing.sh " + top +
                      " " + dir_.file("adder.f"));
    std::smatch m;
    if (std::regex_search(e.run.out, m, std::regex(R"(yosys sta, cell delay +\| +([0-9.]+) ns)")))
      e.ns = std::stod(m[1]);
    return e;
  }

  TempDir dir_{"timing"};
};

TEST_F(TimingEstimate, ReportsTheAddersPathAndItsCells) {
  const Estimate e = estimate("adder_one");
  ASSERT_EQ(e.run.status, 0) << e.run.out;
  // Clock-to-Q, a LUT, eight CARRY4 (2.2 ns by the library's delays): well
  // within the bar, but more than a LUT and a flip-flop alone.
  EXPECT_GT(e.ns, 1.5) << e.run.out;
  EXPECT_LT(e.ns, 3.5) << e.run.out;
  EXPECT_TRUE(std::regex_search(e.run.out, std::regex(R"(\nstart: u_add\.[ab]_q \[[0-9]+\])")))
      << "the start point is an input register, launched by the clock (not the reset)\n"
      << e.run.out;
  EXPECT_THAT(e.run.out, HasSubstr("(FDCE.C->Q)"));
  EXPECT_EQ(e.run.out.find("module input"), std::string::npos) << e.run.out;
  EXPECT_TRUE(std::regex_search(e.run.out, std::regex(R"(\nend: +\S+ \[[0-9]+\] \(FDRE\.D\))")))
      << "the end point is a flip-flop's D\n"
      << e.run.out;
  EXPECT_THAT(e.run.out, HasSubstr("8 CARRY4")) << "CARRY4 arcs counted\n";
  EXPECT_THAT(e.run.out, HasSubstr("adder_one: every path within 5.0 ns of cell delay"));
  EXPECT_THAT(e.run.out, HasSubstr("Arrival histogram"));
}

// A report as sta writes it (TIMING_STA_REPORT: no synthesis) with the shape
// of eslam_orientation_moments' path: DSPs chained through their C data
// input (C->P arcs) after a DSP launched by the clock. The start point is the
// clocked DSP, not a C input; cells are counted by type.
TEST_F(TimingEstimate, ReadsAReportAndStartsAtTheClock) {
  const std::string report = dir_.file("moments.sta");
  std::ofstream(report) << R"(Latest arrival time in 'top_t' is 4120:
    4120 $mul$rtl/m.sv:113$9 (DSP48E1.C)
           $auto$alumacc.cc:485:replace_alu$7.Y [20]
    2876 $auto$alumacc.cc:485:replace_alu$7.genblk1.slice[0].genblk1.carry4 (CARRY4.S->CO)
           $abc$1$auto$blifparse.cc:525:parse_blif$2.Y [0]
    2348 $abc$1$auto$blifparse.cc:525:parse_blif$3 (LUT2.I1->O)
           $mul$rtl/m.sv:113$8.P [3]
    2221 $mul$rtl/m.sv:113$8 (DSP48E1.C->P)
           \u_m.sum_q [5]
     896 $mul$rtl/m.sv:113$5 (DSP48E1.CLK->P)
           $iopadmap$clk_i
      96 $auto$clkbufmap.cc:261:execute$11 (BUFG.I->O)
           $auto$clkbufmap.cc:262:execute$12
       0 $iopadmap$top_t.clk_i (IBUF.I->O)
       0   \clk_i (<primary input>)

Arrival histogram:
 legend: * represents 1 endpoint(s)
(  4120,   0] |*
)";
  const ScriptRun r = run_shell("cd " + kRoot + " && TIMING_STA_REPORT=" + report +
                                " ESLAM_SYNTH_DIR=" + dir_.file("out") +
                                " fpga/yosys/timing.sh top_t");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("|     4.120 ns |"));
  EXPECT_THAT(r.out, HasSubstr("start: u_m.sum_q [5] (DSP48E1.CLK->P)\n"
                               "       launched by rtl/m.sv:113 ($mul)"));
  EXPECT_THAT(r.out, HasSubstr("end:   $auto$alumacc.cc:485:replace_alu$7.Y [20] (DSP48E1.C)"));
  EXPECT_THAT(r.out, HasSubstr("cells on the path: "));
  for (const char* cells : {"2 DSP48E1", "1 LUT2", "1 CARRY4"})
    EXPECT_THAT(r.out, HasSubstr(cells)) << cells;
  EXPECT_EQ(r.out.find("BUFG"), std::string::npos) << "the clock buffers are not on the path\n"
                                                   << r.out;
}

TEST_F(TimingEstimate, TheBarDecidesTheStatus) {
  const Estimate e = estimate("adder_one", "1.0");
  EXPECT_EQ(e.run.status, 3) << e.run.out;
  EXPECT_THAT(e.run.out, HasSubstr("is over the bar of 1.0 ns"));
  const Estimate pipelined = estimate("adder_two", "1.0");
  ASSERT_GT(pipelined.ns, 0) << pipelined.run.out;
  EXPECT_LT(pipelined.ns, e.ns) << "a register in the middle shortens the path";
}

// ESLAM_SYNTH_PARAMS (make SYNTH_PARAMS=...) sets the top's parameters: the
// adder itself as top with Stages=2 is the pipelined one, and its report is
// named after the parameters.
TEST_F(TimingEstimate, ParametersSetTheTopsParameters) {
  const Estimate one = estimate("adder_t");
  const Estimate two = estimate("adder_t", "", "Stages=2");
  ASSERT_GT(one.ns, 0) << one.run.out;
  ASSERT_GT(two.ns, 0) << two.run.out;
  EXPECT_LT(two.ns, one.ns) << two.run.out;
  EXPECT_THAT(two.run.out, HasSubstr("adder_t-Stages2: every path within 5.0 ns"));
  EXPECT_TRUE(std::filesystem::exists(dir_.file("out/adder_t-Stages2.sta")));
  const Estimate bad = estimate("adder_t", "", "Stages=two");
  EXPECT_EQ(bad.run.status, 1);
  EXPECT_THAT(bad.run.out, HasSubstr("SYNTH_PARAMS: 'Stages=two' is not Name=integer"));
}

TEST_F(TimingEstimate, BadInputStops) {
  ScriptRun r = run_shell("cd " + kRoot + " && TIMING_BAR_NS=fast fpga/yosys/timing.sh adder_one " +
                          dir_.file("adder.f"));
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("TIMING_BAR_NS must be a number of ns, not 'fast'"));
  r = run_shell("cd " + kRoot + " && fpga/yosys/timing.sh adder_one " + dir_.file("none.f"));
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("none.f not found"));
  r = run_shell("cd " + kRoot + " && ESLAM_SYNTH_DIR=" + dir_.file("out") +
                " fpga/yosys/timing.sh no_such_top " + dir_.file("adder.f"));
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("yosys failed on no_such_top"));
  EXPECT_THAT(r.out, HasSubstr("Module `no_such_top' not found"));
  r = run_shell("cd " + kRoot + " && fpga/yosys/timing.sh");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("usage: fpga/yosys/timing.sh TOP [LIST]"));
}

}  // namespace

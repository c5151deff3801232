# block_design.tcl: the Zynq-7000 system around the eSLAM IP (paper Fig. 3).
#
#   processing_system7  FCLK_CLK0 = 100 MHz drives everything in the PL
#     M_AXI_GP0 -> axi_interconnect (AXI3 -> AXI4-Lite) -> eslam s_axi
#                  registers at reg_base (0x43C00000), 2**REG_ADDR_BITS bytes
#     S_AXI_HP0 <- axi_interconnect (AXI4 -> AXI3)      <- eslam m_axi
#                  64-bit, the accelerator sees the DDR at its physical address
#     IRQ_F2P[0] <- eslam irq_o   (IRQ 61 = GIC SPI 29, level high)
#   proc_sys_reset  FCLK_RESET0_N -> the synchronous active-low resets
#
# The PS's DDR and MIO come from the board preset when a board part is set;
# without one they are the PS7 defaults and must be fixed by hand.
# Needs common.tcl.

proc eslam::create_block_design {bd_dir bd_name ip_vlnv board reg_base lanes} {
  set addr_bits [eslam::reg_addr_bits]
  # The window as IP integrator writes ranges (4K for 12 bits); Zynq GP
  # segments are at least 4K.
  set window_kib [expr {max(4, (1 << $addr_bits) / 1024)}]

  create_bd_design -dir $bd_dir $bd_name
  current_bd_design $bd_name

  # Processing system, with the board's DDR/MIO preset when there is a board.
  set ps [create_bd_cell -type ip -vlnv [eslam::xilinx_ip processing_system7] ps7]
  set preset [expr {$board ne "" ? 1 : 0}]
  apply_bd_automation -rule xilinx.com:bd_rule:processing_system7 \
    -config [list make_external "FIXED_IO, DDR" apply_board_preset $preset Master Disable Slave Disable] $ps
  set_property -dict [list \
    CONFIG.PCW_FPGA0_PERIPHERAL_FREQMHZ 100 \
    CONFIG.PCW_EN_CLK0_PORT 1 \
    CONFIG.PCW_EN_RST0_PORT 1 \
    CONFIG.PCW_USE_M_AXI_GP0 1 \
    CONFIG.PCW_USE_S_AXI_HP0 1 \
    CONFIG.PCW_S_AXI_HP0_DATA_WIDTH 64 \
    CONFIG.PCW_USE_FABRIC_INTERRUPT 1 \
    CONFIG.PCW_IRQ_F2P_INTR 1 \
  ] $ps

  set rst [create_bd_cell -type ip -vlnv [eslam::xilinx_ip proc_sys_reset] rst_fclk0]
  set eslam [create_bd_cell -type ip -vlnv $ip_vlnv eslam]
  # eslam_top's EXTRACT_LANES (the packager makes each HDL parameter a user
  # parameter of the IP).
  set_property CONFIG.EXTRACT_LANES $lanes $eslam
  set gp [create_bd_cell -type ip -vlnv [eslam::xilinx_ip axi_interconnect] gp0_interconnect]
  set_property -dict [list CONFIG.NUM_SI 1 CONFIG.NUM_MI 1] $gp
  set hp [create_bd_cell -type ip -vlnv [eslam::xilinx_ip axi_interconnect] hp0_interconnect]
  set_property -dict [list CONFIG.NUM_SI 1 CONFIG.NUM_MI 1] $hp

  # The IP's AXI interfaces by mode, whatever the packager named them.
  set s_axi [get_bd_intf_pins -of_objects $eslam -filter {MODE == Slave && VLNV =~ "*aximm*"}]
  set m_axi [get_bd_intf_pins -of_objects $eslam -filter {MODE == Master && VLNV =~ "*aximm*"}]
  if {[llength $s_axi] != 1 || [llength $m_axi] != 1} {
    eslam::fail "the eSLAM IP must have one AXI slave and one AXI master interface"
  }

  # Registers: GP0 -> interconnect -> s_axi.
  connect_bd_intf_net [get_bd_intf_pins ps7/M_AXI_GP0] [get_bd_intf_pins gp0_interconnect/S00_AXI]
  connect_bd_intf_net [get_bd_intf_pins gp0_interconnect/M00_AXI] $s_axi
  # Data: m_axi -> interconnect -> HP0.
  connect_bd_intf_net $m_axi [get_bd_intf_pins hp0_interconnect/S00_AXI]
  connect_bd_intf_net [get_bd_intf_pins hp0_interconnect/M00_AXI] [get_bd_intf_pins ps7/S_AXI_HP0]

  # One clock, FCLK_CLK0, for the PL and both PS ports.
  connect_bd_net [get_bd_pins ps7/FCLK_CLK0] \
    [get_bd_pins ps7/M_AXI_GP0_ACLK] [get_bd_pins ps7/S_AXI_HP0_ACLK] \
    [get_bd_pins rst_fclk0/slowest_sync_clk] [get_bd_pins eslam/clk_i] \
    [get_bd_pins gp0_interconnect/ACLK] [get_bd_pins gp0_interconnect/S00_ACLK] \
    [get_bd_pins gp0_interconnect/M00_ACLK] \
    [get_bd_pins hp0_interconnect/ACLK] [get_bd_pins hp0_interconnect/S00_ACLK] \
    [get_bd_pins hp0_interconnect/M00_ACLK]
  # Resets: the PS's FCLK_RESET0_N, synchronised by proc_sys_reset.
  connect_bd_net [get_bd_pins ps7/FCLK_RESET0_N] [get_bd_pins rst_fclk0/ext_reset_in]
  connect_bd_net [get_bd_pins rst_fclk0/interconnect_aresetn] \
    [get_bd_pins gp0_interconnect/ARESETN] [get_bd_pins hp0_interconnect/ARESETN]
  connect_bd_net [get_bd_pins rst_fclk0/peripheral_aresetn] [get_bd_pins eslam/rst_ni] \
    [get_bd_pins gp0_interconnect/S00_ARESETN] [get_bd_pins gp0_interconnect/M00_ARESETN] \
    [get_bd_pins hp0_interconnect/S00_ARESETN] [get_bd_pins hp0_interconnect/M00_ARESETN]
  # Interrupt: irq_o is IRQ_F2P[0].
  connect_bd_net [get_bd_pins eslam/irq_o] [get_bd_pins ps7/IRQ_F2P]

  # Addresses: everything first, then the register window where docs/fpga.md
  # and the device tree expect it.
  assign_bd_address
  set segs [get_bd_addr_segs -of_objects [get_bd_addr_spaces ps7/Data]]
  if {[llength $segs] != 1} {
    eslam::fail "expected one segment (the eSLAM registers) in ps7/Data, found [llength $segs]: $segs"
  }
  set_property range ${window_kib}K $segs
  set_property offset $reg_base $segs
  puts "INFO: \[eslam\] registers at [get_property offset $segs], [get_property range $segs]"

  validate_bd_design
  save_bd_design
  return [get_files ${bd_name}.bd]
}

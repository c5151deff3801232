# eslam.xdc: constraints of the eSLAM block design (fpga/vivado/build.tcl).
#
# Clock. The whole PL runs on the PS's FCLK_CLK0 at 100 MHz (the paper's
# clock). The processing_system7 IP's own XDC creates that clock on its
# FCLK_CLK0 pin (create_clock -period 10.000), so no create_clock here: a
# second one on the same net would override it.
#
# Clock domains. One: the accelerator, both interconnects, M_AXI_GP0_ACLK and
# S_AXI_HP0_ACLK all run on FCLK_CLK0, so there is no clock crossing in the PL
# and no false path or max-delay exception. The crossings into the PS (the
# AXI ports' FIFOs, IRQ_F2P) are inside the PS7 hard block.
#
# Resets. rst_ni comes from proc_sys_reset, synchronous to FCLK_CLK0; the
# RTL's asynchronous reset input is timed as a normal path (recovery/removal).
#
# I/O. None: the design has no PL pins (DDR and MIO are the PS's fixed I/O).
#
# A faster clock: set CONFIG.PCW_FPGA0_PERIPHERAL_FREQMHZ in block_design.tcl;
# the PS7 XDC follows, and build.tcl stops before the bitstream when setup or
# hold fails.

# Bitstream: compress (a smaller .bit/.bin loads faster through the FPGA
# manager); no PL pins, so no IOSTANDARD/LOC checks apply.
set_property BITSTREAM.GENERAL.COMPRESS TRUE [current_design]

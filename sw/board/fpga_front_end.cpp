#include "board/fpga_front_end.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace eslam::board {

FpgaFrontEnd::FpgaFrontEnd(const ExtractorConfig& config, const BoardOptions& options)
    : AcceleratorFrontEnd(config) {
  if (config.descriptor != DescriptorKind::kRsBrief)
    throw std::runtime_error("the accelerator computes RS-BRIEF only; use --descriptor rsbrief");
  bus_ = std::make_unique<driver::UioBus>(options.bus);
  // The whole u-dma-buf: the map takes everything behind the fixed parts.
  BoardDma dma = open_board_dma(options.dma_device, options.dma);
  dma_ = std::move(dma.buffer);
  layout_ = dma.layout;
  device_ = std::make_unique<driver::Accelerator>(*bus_);
  device_->check_device();
  memory_ = std::make_unique<DmaMemory>(*dma_);

  const uint32_t base = dma_->bus_addr();
  driver::BufferMap buffers;
  buffers.image = base + layout_.image;
  buffers.scratch = base + layout_.scratch;
  buffers.result = base + layout_.result;
  buffers.map = base + layout_.map;
  buffers.query = base + layout_.query;
  buffers.match = base + layout_.match;
  buffers.check_map = [layout = layout_, device = options.dma_device](size_t n) {
    layout.check_map(n, device);
  };
  driver::RunBudgets budgets;
  budgets.extraction.time = options.timeout;
  budgets.match = [timeout = options.timeout](size_t, size_t) {
    driver::WaitBudget b;
    b.time = timeout;
    return b;
  };
  session_ = std::make_unique<driver::FrameSession>(*device_, *memory_, std::move(buffers),
                                                    std::move(budgets));
}

FpgaFrontEnd::~FpgaFrontEnd() = default;

}  // namespace eslam::board

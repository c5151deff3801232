// FpgaFrontEnd: the accelerator on the board as the SLAM's front end (the
// `fpga` back end of `eslam run`). The same register-level driver as the
// simulation (driver/accelerator.h), over UioBus (registers and interrupt
// through UIO) with every buffer in one u-dma-buf region (DmaBuffer, mapped
// whole), laid out by dma_layout.h:
//
//   [image 1280 x 1024][scratch][feature records][query descriptors]
//   [match records][map descriptors: the rest of the buffer]
//
// so map_capacity() grows with the u-dma-buf's size. FE is one extraction, FM
// one matching-only run (queries in parts of kMaxFeatures), both through
// driver/frame_session.h, the record path of the simulated front end too. Throws
// std::runtime_error when the device or the buffer is absent (the message says
// what to load, docs/fpga.md), when the buffer is smaller than
// DmaLayout::min_bytes() or a map does not fit it (naming the bytes needed),
// or with the driver's message on a device error.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "board/dma_layout.h"
#include "board/dma_memory.h"
#include "driver/accelerator.h"
#include "driver/dma_buffer.h"
#include "driver/frame_session.h"
#include "driver/uio_bus.h"
#include "feature/extractor.h"
#include "slam/accelerator_front_end.h"

namespace eslam::board {

struct BoardOptions {
  driver::UioBusOptions bus;
  std::string dma_device = "udmabuf0";  // /dev/<name>, fpga/devicetree/eslam-overlay.dtsi
  driver::DmaBufferOptions dma;
  std::chrono::milliseconds timeout{1000};  // per device run
};

class FpgaFrontEnd : public slam::AcceleratorFrontEnd {
 public:
  FpgaFrontEnd(const ExtractorConfig& config, const BoardOptions& options);
  ~FpgaFrontEnd() override;

  std::string name() const override { return "fpga"; }

  // Map descriptors the buffer holds: all of it behind the fixed parts.
  size_t map_capacity() const { return layout_.map_capacity; }

 protected:
  driver::FrameSession& session() override { return *session_; }

 private:
  std::unique_ptr<driver::UioBus> bus_;
  std::unique_ptr<driver::DmaBuffer> dma_;
  std::unique_ptr<driver::Accelerator> device_;
  std::unique_ptr<DmaMemory> memory_;
  std::unique_ptr<driver::FrameSession> session_;
  DmaLayout layout_;
};

}  // namespace eslam::board

target_sources(eslam_driver PRIVATE accelerator.cpp buffers.cpp frame_session.cpp)
# The board backend (Linux user space): registers through UIO or /dev/mem,
# DMA buffers from u-dma-buf. POSIX/Linux headers only, so it builds here.
target_sources(eslam_driver PRIVATE uio_bus.cpp dma_buffer.cpp)

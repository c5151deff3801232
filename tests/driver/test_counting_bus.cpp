// CountingBus (driver/counting_bus.h): every read and write is passed on and
// counted, wait_until's polls through read32 too; Accelerator counts through
// one (register_accesses).
#include <gtest/gtest.h>

#include <cstdint>
#include <map>

#include "common/tables.h"
#include "driver/accelerator.h"
#include "driver/counting_bus.h"

namespace {

using eslam::driver::Bus;
using eslam::driver::CountingBus;
using eslam::driver::WaitBudget;

// Registers as a map; wait_until calls done() up to 3 times.
class MapBus final : public Bus {
 public:
  uint32_t read32(uint32_t offset) override { return regs[offset]; }
  void write32(uint32_t offset, uint32_t value) override { regs[offset] = value; }
  bool wait_until(const std::function<bool()>& done, const WaitBudget&) override {
    for (int i = 0; i < 3; ++i)
      if (done()) return true;
    return false;
  }
  std::map<uint32_t, uint32_t> regs;
};

TEST(CountingBus, PassesOnAndCounts) {
  MapBus inner;
  CountingBus bus(inner);
  bus.write32(0x20, 7);
  EXPECT_EQ(inner.regs[0x20], 7u);
  EXPECT_EQ(bus.read32(0x20), 7u);
  EXPECT_EQ(bus.read32(0x24), 0u);
  EXPECT_EQ(bus.reads(), 2u);
  EXPECT_EQ(bus.writes(), 1u);
  // Three polls, each a read through the counting bus: counted as polls.
  EXPECT_FALSE(bus.wait_until([&] { return bus.read32(0x28) != 0; }, WaitBudget{}));
  EXPECT_EQ(bus.reads(), 2u);
  EXPECT_EQ(bus.polls(), 3u);
  (void)bus.read32(0x28);
  EXPECT_EQ(bus.reads(), 3u) << "a read after the wait is no poll";
}

TEST(CountingBus, AcceleratorCountsItsAccesses) {
  MapBus inner;
  eslam::driver::Accelerator acc(inner);
  EXPECT_EQ(acc.register_accesses(), 0u);
  // configure_match writes every matcher register and reads each back.
  eslam::driver::MatchConfig m;
  acc.configure_match(m);
  EXPECT_EQ(acc.register_accesses() % 2, 0u);
  EXPECT_GE(acc.register_accesses(), 2u * 11);
  const uint64_t before = acc.register_accesses();
  (void)acc.explain_match_errors(0);
  EXPECT_EQ(acc.register_accesses(), before) << "no flags: no reads";
}

}  // namespace

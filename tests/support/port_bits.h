// Reading a verilated port bit-field by bit-field, and filling a wide one byte
// by byte: a port of up to 64 bits is an integer, a wider one an array of
// 32-bit words (VlWide).
#pragma once

#include <cstdint>
#include <type_traits>

namespace eslam::test {

// Bits lsb .. lsb + n - 1 (n <= 32) of `port`.
template <typename T>
uint32_t port_bits(const T& port, int lsb, int n) {
  uint64_t v;
  if constexpr (std::is_integral_v<T>) {
    v = static_cast<uint64_t>(port) >> lsb;
  } else {
    v = port[lsb / 32] >> (lsb % 32);
    if (lsb % 32 + n > 32) v |= static_cast<uint64_t>(port[lsb / 32 + 1]) << (32 - lsb % 32);
  }
  return static_cast<uint32_t>(v & ((uint64_t{1} << n) - 1));
}

// Bytes 0 .. n - 1 of the wide port `port` set to byte(i) (byte i at bits
// [8i +: 8]), the rest of their words cleared.
template <typename Port, typename ByteOf>
void set_port_bytes(Port& port, int n, ByteOf byte) {
  for (int w = 0; w < (n + 3) / 4; ++w) port[w] = 0;
  for (int i = 0; i < n; ++i) port[i / 4] |= uint32_t{static_cast<uint8_t>(byte(i))} << (8 * (i % 4));
}

}  // namespace eslam::test

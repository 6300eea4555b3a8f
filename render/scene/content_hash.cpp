#include "scene/content_hash.h"

#include <cstring>

namespace hatchlight::scene {
namespace {

constexpr std::uint64_t kHashPrime1 = 0x9E3779B185EBCA87ull;
constexpr std::uint64_t kHashPrime2 = 0xC2B2AE3D27D4EB4Full;

std::uint64_t rotate_left(std::uint64_t x, int bits) { return (x << bits) | (x >> (64 - bits)); }

// One 8-byte lane, as xxHash64's round: eight bytes a step, so a 100 MB scan takes tens of ms.
std::uint64_t hash_round(std::uint64_t accumulator, std::uint64_t lane) {
  accumulator += lane * kHashPrime2;
  return rotate_left(accumulator, 31) * kHashPrime1;
}

std::uint64_t avalanche(std::uint64_t h) {
  h ^= h >> 33;
  h *= kHashPrime2;
  h ^= h >> 29;
  h *= kHashPrime1;
  return h ^ (h >> 32);
}

}  // namespace

std::uint64_t content_hash(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t h = seed + kHashPrime1 + bytes.size();
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t lane;
    std::memcpy(&lane, bytes.data() + i, 8);
    h = hash_round(h, lane);
  }
  std::uint64_t tail = 0;
  if (i < bytes.size()) std::memcpy(&tail, bytes.data() + i, bytes.size() - i);
  return avalanche(hash_round(h, tail));
}

std::string_view hash_hex(std::uint64_t hash, char (&buffer)[17]) {
  constexpr char kDigits[] = "0123456789abcdef";
  for (int i = 15; i >= 0; --i, hash >>= 4) buffer[i] = kDigits[hash & 15];
  buffer[16] = '\0';
  return {buffer, 16};
}

}  // namespace hatchlight::scene

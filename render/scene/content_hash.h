#pragma once
// A 64-bit hash of bytes, for recognising a file's content again (the model cache) and for a
// cache file's checksum. Not cryptographic: it finds changes and corruption, not forgeries.
#include <cstdint>
#include <string_view>

namespace hatchlight::scene {

std::uint64_t content_hash(std::string_view bytes, std::uint64_t seed = 0);

// "00c0ffee12345678": for file names.
std::string_view hash_hex(std::uint64_t hash, char (&buffer)[17]);

}  // namespace hatchlight::scene

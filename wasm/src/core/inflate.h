// DEFLATE (RFC 1951) and gzip (RFC 1952) decompression, written from the RFCs.
// Input is checked here, where compressed bytes enter: a corrupt, truncated or
// oversized stream yields false and a message naming the byte and the reason.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace easel {

// The most a gzip stream may inflate to. A model file is text at worst (the full
// Stanford dragon is 34 MB), and what inflates must fit in the 2 GiB heap together
// with the compressed input and the mesh built from it; 512 MiB leaves room for
// both and stops a zip bomb (DEFLATE can reach 1032:1) long before memory runs out.
constexpr size_t kMaxInflatedBytes = size_t(512) << 20;

inline bool is_gzip(const uint8_t* data, size_t size) { return size >= 2 && data[0] == 0x1f && data[1] == 0x8b; }

// Appends the decompressed bytes of one raw DEFLATE stream to `out`, at most
// `max_output` of them, and sets `consumed` to the compressed bytes read (the
// stream ends on a byte boundary). Back-references reach only into what this
// call wrote. On failure `out` holds partial data and `error` says why.
bool inflate(const uint8_t* data, size_t size, size_t max_output, std::vector<uint8_t>& out, size_t& consumed,
             std::string& error);

// Decompresses a gzip file: one member, or several concatenated (as `cat a.gz b.gz`
// makes), each checked against its CRC-32 and length. `out` is replaced.
bool gunzip(const uint8_t* data, size_t size, size_t max_output, std::vector<uint8_t>& out, std::string& error);

// CRC-32 as gzip uses it (polynomial 0xEDB88320, reflected), continued from `crc`.
uint32_t crc32(uint32_t crc, const uint8_t* data, size_t size);

}  // namespace easel

#pragma once
// The identity of a campaign's problem: the SHA-256 digest (FIPS 180-4) of its config text, the same
// on every build and platform (std::hash is not: the standard lets it change between library
// versions). checkpoint.pb stores the digest and its first 8 bytes, checked on --resume; the wire
// carries the 8 bytes (Problem.config_hash, and the problem_hash of every Assignment and Result).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace srlv::wire {

using Sha256 = std::array<std::uint8_t, 32>;
Sha256 sha256(std::string_view data);  // OpenSSL's libcrypto

// The first 8 bytes of sha256(config_text), big-endian: the digest's first byte is the most significant.
std::uint64_t config_identity(std::string_view config_text);

// sha256(config_text) as a string of its 32 bytes (a Protobuf `bytes` field).
std::string config_sha256(std::string_view config_text);

// Whether an identity stored with a campaign (config_identity, and config_sha256 unless empty) is
// that of `config_text`.
bool same_config(std::uint64_t identity, std::string_view sha256_bytes, std::string_view config_text);

}  // namespace srlv::wire

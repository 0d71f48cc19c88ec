#include "config_identity.hpp"

#include <openssl/evp.h>

#include <stdexcept>

namespace srlv::wire {

Sha256 sha256(std::string_view data) {
  Sha256 digest{};
  unsigned int size = 0;
  if (EVP_Digest(data.data(), data.size(), digest.data(), &size, EVP_sha256(), nullptr) != 1 || size != digest.size())
    throw std::runtime_error("SHA-256 (OpenSSL EVP_Digest) failed");
  return digest;
}

std::uint64_t config_identity(std::string_view config_text) {
  const auto digest = sha256(config_text);
  std::uint64_t id = 0;
  for (std::size_t k = 0; k < 8; ++k) id = (id << 8) | digest[k];
  return id;
}

std::string config_sha256(std::string_view config_text) {
  const auto digest = sha256(config_text);
  return {digest.begin(), digest.end()};
}

bool same_config(std::uint64_t identity, std::string_view sha256_bytes, std::string_view config_text) {
  if (identity != config_identity(config_text)) return false;
  return sha256_bytes.empty() || sha256_bytes == config_sha256(config_text);  // none stored: the 8 bytes decide
}

}  // namespace srlv::wire

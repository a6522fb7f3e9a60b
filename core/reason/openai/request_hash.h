// SHA-256, for keying the response cache by the full request: a cryptographic digest, so two
// different requests (which differ in a few bytes of a large base64 image) never share a reply.
#pragma once

#include <string>
#include <string_view>

namespace cogddn::core {

// The SHA-256 digest of `data` as 64 lowercase hex digits (FIPS 180-4).
std::string sha256_hex(std::string_view data);

}  // namespace cogddn::core

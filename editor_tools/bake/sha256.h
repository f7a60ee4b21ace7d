#pragma once
// SHA-256 of files and bytes (OpenSSL's libcrypto), as lower-case hex.

#include <string>
#include <string_view>

#include "sgrl/result.h"

namespace sgrl::tools {

std::string sha256Hex(std::string_view bytes);
/// Reads path whole; errors name the file.
Result<std::string> sha256OfFile(const std::string& path);

}  // namespace sgrl::tools

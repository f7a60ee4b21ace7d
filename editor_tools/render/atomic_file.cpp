#include "render/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace sgrl::tools {
namespace {

Error writeError(const std::string& path, const std::string& reason) {
  return Error{"cannot write '" + path + "': " + reason + " (check that the folder exists and is writable)"};
}

}  // namespace

Status writeFileAtomically(const std::string& path, std::string_view bytes) {
  namespace fs = std::filesystem;
  if (path.empty()) return Error{"no output file given (pass a file name, e.g. -o out.png)"};
  std::error_code ec;
  if (fs::is_directory(path, ec))
    return Error{"cannot write '" + path + "': it is a folder (give a file name inside it)"};
  // Same folder as the target so that rename() stays on one file system.
  const std::string temp = path + ".tmp-" + std::to_string(::getpid());
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) return writeError(path, std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const int writeErrno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    fs::remove(temp, ec);
    return writeError(path, std::strerror(written ? errno : writeErrno));
  }
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    return writeError(path, ec.message());
  }
  return Status::success();
}

}  // namespace sgrl::tools

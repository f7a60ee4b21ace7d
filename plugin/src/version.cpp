// The calls that cannot fail: versions and status descriptions.
#include "sgrl/sgrl.h"

extern "C" {

const char* sgrl_version(void) { return SGRL_VERSION_STRING; }

int sgrl_abi_version(void) { return SGRL_ABI_VERSION; }

const char* sgrl_status_string(sgrl_status status) {
  switch (status) {
    case SGRL_OK: return "ok";
    case SGRL_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case SGRL_ERROR_IO: return "file could not be read or written";
    case SGRL_ERROR_BAD_ASSET: return "navigation asset is malformed";
    case SGRL_ERROR_STALE_HANDLE: return "handle is stale or was removed";
    case SGRL_ERROR_INTERNAL: return "internal error";
    case SGRL_ERROR_OUT_OF_MEMORY: return "out of memory";
    case SGRL_ERROR_BUFFER_TOO_SMALL: return "buffer too small";
  }
  return "unknown status";
}

}  // extern "C"

/* sgrl C ABI: plain C, usable from C, C#, Python (ctypes) and engine plugins.
 * Every call returns an sgrl_status; 0 is success. Strings returned by the
 * library are owned by it and stay valid until the next call on the same thread. */
#ifndef SGRL_SGRL_H
#define SGRL_SGRL_H

#if defined(_WIN32)
#if defined(SGRL_PLUGIN_BUILDING)
#define SGRL_API __declspec(dllexport)
#else
#define SGRL_API __declspec(dllimport)
#endif
#else
#define SGRL_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef enum sgrl_status {
  SGRL_OK = 0,
  SGRL_ERROR_INVALID_ARGUMENT = 1,
  SGRL_ERROR_IO = 2,
  SGRL_ERROR_BAD_ASSET = 3,
  SGRL_ERROR_STALE_HANDLE = 4,
  SGRL_ERROR_INTERNAL = 5
} sgrl_status;

/** Library version, "major.minor.patch". */
SGRL_API const char* sgrl_version(void);
/** A fixed English description of a status code. */
SGRL_API const char* sgrl_status_string(sgrl_status status);
/** The message of the last failed call on this thread, or "" if none. */
SGRL_API const char* sgrl_last_error(void);

#ifdef __cplusplus
}
#endif
#endif

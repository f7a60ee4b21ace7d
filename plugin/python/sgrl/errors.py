"""The statuses of the C ABI and the exceptions they raise: every failed call raises a
subclass of SgrlError whose text is the library's message (naming the call, what was
wrong and the fix) and whose `status` is the C status."""

import enum


class Status(enum.IntEnum):
    OK = 0
    INVALID_ARGUMENT = 1
    IO = 2
    BAD_ASSET = 3
    STALE_HANDLE = 4
    INTERNAL = 5
    OUT_OF_MEMORY = 6
    BUFFER_TOO_SMALL = 7


class SgrlError(Exception):
    """A failed sgrl call. `status` is the C status (a Status), `message` the library's text."""

    def __init__(self, status, message):
        super().__init__(message)
        self.status = status
        self.message = message

    def __str__(self):
        return self.message


class InvalidArgumentError(SgrlError, ValueError):
    """NULL, NaN, a value outside its limits, a place that overlaps something."""


class IoError(SgrlError, OSError):
    """A .nav file could not be read."""


class BadAssetError(SgrlError):
    """The .nav bytes are damaged, truncated or of another version."""


class StaleHandleError(SgrlError):
    """The agent or obstacle was removed, or belongs to another world."""


class InternalError(SgrlError):
    """A bug in sgrl; please report it with the message."""


class OutOfMemoryError(SgrlError, MemoryError):
    """An allocation failed."""


class BufferTooSmallError(SgrlError):
    """A caller buffer was too short (the package sizes its buffers, so it does not see this)."""


_BY_STATUS = {
    Status.INVALID_ARGUMENT: InvalidArgumentError,
    Status.IO: IoError,
    Status.BAD_ASSET: BadAssetError,
    Status.STALE_HANDLE: StaleHandleError,
    Status.INTERNAL: InternalError,
    Status.OUT_OF_MEMORY: OutOfMemoryError,
    Status.BUFFER_TOO_SMALL: BufferTooSmallError,
}


def error_of(status, message):
    """The exception of a non-zero C status."""
    try:
        known = Status(status)
    except ValueError:
        return InternalError(status, f"unknown status {status}: {message}")
    return _BY_STATUS.get(known, InternalError)(known, message)

"""Content keys of in-memory caches: a digest of arrays and plain values, so that a cache hit means
equal content (never object identity, which Python reuses once an object is freed).

For entries that persist on disk, :func:`tpjb.cache.fingerprint` (canonical JSON, stable across
versions) is the key; this one hashes the raw bytes and is meant for one process only.
"""

from __future__ import annotations

import hashlib
from typing import Any

import numpy as np


def content_digest(*values: Any) -> str:
    """BLAKE2b digest (32 hex digits) of ``values``: arrays by dtype, shape and bytes, anything
    else by its ``repr`` (numbers, strings, booleans, None, tuples of them)."""
    h = hashlib.blake2b(digest_size=16)
    for v in values:
        if isinstance(v, np.ndarray):
            a = np.ascontiguousarray(v)
            h.update(f"array{a.dtype.str}{a.shape}".encode())
            h.update(a.tobytes())
        else:
            h.update(f"{type(v).__name__}:{v!r}".encode())
        h.update(b"\x00")
    return h.hexdigest()

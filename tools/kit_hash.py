"""The student kit's slow hash of a whole answer: one module, shipped in the kit's wheel as
``prp3lib/exercises/_kit_hash.py`` and imported by tools/kit.py when it builds the kit, so
that the kit hashes an answer exactly as its build did.

Examples
--------
>>> digest(bytes(16), 10, "geometry-1", (1, -2, 3)) == digest(bytes(16), 10, "geometry-1", [1, -2, 3])
True
>>> digest(bytes(16), 10, "geometry-1", (1, -2, 3)) != digest(bytes(16), 10, "geometry-1", (1, -2, 4))
True
"""
from __future__ import annotations

import hashlib

__all__ = ["digest"]


def digest(salt, iterations, label, ks):
    """The hash of the grid point ``ks`` (one integer per element) of a whole answer to ``label``.

    PBKDF2-HMAC-SHA256 of ``label|k1,k2,...`` with the exercise's ``salt`` and
    ``iterations``, truncated to 64 bits (hex).
    """
    word = label + "|" + ",".join(str(int(k)) for k in ks)
    return hashlib.pbkdf2_hmac("sha256", word.encode(), salt, int(iterations))[:8].hex()

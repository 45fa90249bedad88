"""Sail tensor files: :meth:`SailTensors.save` writes the core's JSON document of the tensors
(the pickle state: tensors, reference point, regions and facets) and :meth:`SailTensors.load`
reads it back through the core's checks."""

from __future__ import annotations

import os
import stat
from typing import Any

from . import _native
from ._errors import InvalidInputError

# the largest file read back (a 10^6-facet mesh writes about 150 MB)
MAX_BYTES = 1 << 30


def _path(path: Any) -> str:
    if not isinstance(path, (str, os.PathLike)):
        raise InvalidInputError(f"invalid `path`: expected a path (str or os.PathLike), got {type(path).__name__}")
    raw = os.fspath(path)
    if isinstance(raw, bytes) or "\0" in raw or raw == "":
        raise InvalidInputError("invalid `path`: expected a file path, got an empty path, bytes or a NUL byte")
    return raw


def save(self: Any, path: Any) -> None:
    """Writes the tensors to ``path`` as JSON: the core's document of their pickle state
    (tensors, reference point, regions and facets); ``SailTensors.load`` reads it back."""
    raw = _path(path)
    text = self.__reduce__()[1][0]
    with open(raw, "w", encoding="utf-8") as f:
        f.write(text)


def load(path: Any) -> Any:
    """The tensors of a file written by ``SailTensors.save``, read back through the core's
    checks (a file that is not such a document names ``path``)."""
    raw = _path(path)
    info = os.stat(raw)  # OSError (FileNotFoundError, ...) as it is
    if not stat.S_ISREG(info.st_mode):
        raise InvalidInputError(f"invalid `path`: expected a file written by SailTensors.save, got {raw!r} (not a regular file)")
    if info.st_size > MAX_BYTES:
        raise InvalidInputError(f"invalid `path`: expected a tensor file of at most {MAX_BYTES} bytes, got {raw!r}")
    with open(raw, "rb") as f:
        data = f.read(MAX_BYTES + 1)
    if len(data) > MAX_BYTES:
        raise InvalidInputError(f"invalid `path`: expected a tensor file of at most {MAX_BYTES} bytes, got {raw!r}")
    try:
        return _native.SailTensors._from_state(data)
    except InvalidInputError as e:
        raise InvalidInputError(f"invalid `path`: expected a file written by SailTensors.save, got {raw!r}: {e}") from None

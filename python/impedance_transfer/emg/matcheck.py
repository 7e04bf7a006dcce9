"""Structural check of a MATLAB v5 .mat file before it is parsed.

scipy.io.loadmat trusts the sizes inside a file: a byte-flipped file can make it read out of
bounds and crash the interpreter (a segmentation fault, not an exception). This walks the
file's data elements (MATLAB "MAT-File Format", R2016b, ch. 1) and checks that every element
fits its parent, that compressed elements decompress, and that every array's data has the size
its dimensions and class imply, so that only a consistent file reaches scipy. It reads nothing
into arrays and is linear in the file size.
"""

from __future__ import annotations

import struct
import zlib

__all__ = ["MatFormatError", "check_mat5"]

# Data types (Table 1-1) and their element sizes.
_SIZES = {1: 1, 2: 1, 3: 2, 4: 2, 5: 4, 6: 4, 7: 4, 9: 8, 12: 8, 13: 8, 16: 1, 17: 2, 18: 4}
_MI_INT8, _MI_INT32, _MI_UINT32, _MI_MATRIX, _MI_COMPRESSED = 1, 5, 6, 14, 15
# Array classes (Table 1-3): numeric classes 6..15, char 4, cell 1, struct 2, object 3,
# sparse 5, logical is a numeric class with a flag.
_NUMERIC = set(range(6, 16))
_MAX_DEPTH = 32  # nesting of cells and structs
_MAX_DECOMPRESSED = 1 << 31  # bytes of one compressed element (2 GiB)


class MatFormatError(ValueError):
    """The file is not a consistent MATLAB v5 file; the message says where and why."""


class _Reader:
    def __init__(self, data: bytes, endian: str) -> None:
        self.data, self.e = data, endian

    def tag(self, pos: int, end: int) -> tuple[int, int, int]:
        """(type, nbytes, data offset) of the element at pos; the data must fit before end."""
        if pos + 8 > end:
            raise MatFormatError(f"truncated element tag at byte {pos}")
        first, second = struct.unpack_from(self.e + "II", self.data, pos)
        if first >> 16:  # small data element: type and size packed in the first word
            typ, nbytes, start = first & 0xFFFF, first >> 16, pos + 4
            if nbytes > 4:
                raise MatFormatError(f"small element of {nbytes} bytes at byte {pos}")
        else:
            typ, nbytes, start = first, second, pos + 8
        if start + nbytes > end:
            raise MatFormatError(
                f"element at byte {pos} claims {nbytes} bytes, only {end - start} remain"
            )
        return typ, nbytes, start

    @staticmethod
    def next_pos(pos: int, start: int, nbytes: int) -> int:
        if start == pos + 4:  # small element: 8 bytes in all
            return pos + 8
        return start + nbytes + (-nbytes % 8)


def _check_matrix(r: _Reader, start: int, end: int, depth: int) -> None:
    """The subelements of one miMATRIX element occupying data[start:end]."""
    if depth > _MAX_DEPTH:
        raise MatFormatError(f"arrays nested deeper than {_MAX_DEPTH} levels")
    if start == end:  # an empty matrix element is allowed (an empty cell entry)
        return
    pos = start
    typ, n, s = r.tag(pos, end)
    if typ != _MI_UINT32 or n != 8:
        raise MatFormatError(f"array flags at byte {pos}: type {typ}, {n} bytes")
    cls = r.data[s + (3 if r.e == ">" else 0)]  # class: the low byte of the first flag word
    flags = r.data[s + (2 if r.e == ">" else 1)]
    pos = r.next_pos(pos, s, n)
    typ, n, s = r.tag(pos, end)
    if typ != _MI_INT32 or n % 4 or n < 8:
        raise MatFormatError(f"dimensions at byte {pos}: type {typ}, {n} bytes")
    dims = struct.unpack_from(r.e + f"{n // 4}i", r.data, s)
    if any(d < 0 for d in dims):
        raise MatFormatError(f"negative dimension {dims} at byte {pos}")
    count = 1
    for d in dims:
        count *= d
    pos = r.next_pos(pos, s, n)
    typ, n, s = r.tag(pos, end)
    if typ != _MI_INT8:
        raise MatFormatError(f"array name at byte {pos}: type {typ}")
    pos = r.next_pos(pos, s, n)
    if cls in _NUMERIC or cls == 4:  # numeric or char: real part (and imaginary if complex)
        parts = 2 if flags & 0x08 else 1
        for _ in range(parts):
            typ, n, s = r.tag(pos, end)
            if typ == _MI_COMPRESSED or typ not in _SIZES:
                raise MatFormatError(f"array data at byte {pos}: type {typ}")
            size = _SIZES[typ]
            if typ == 16 and cls == 4:  # UTF-8 text: 1 to 4 bytes a character
                ok = count <= n <= 4 * count
            else:
                ok = n == count * size
            if not ok:
                raise MatFormatError(
                    f"array data at byte {pos}: {n} bytes for {count} elements of {size}"
                )
            pos = r.next_pos(pos, s, n)
    elif cls == 1:  # cell: count matrices
        for _ in range(count):
            typ, n, s = r.tag(pos, end)
            if typ != _MI_MATRIX:
                raise MatFormatError(f"cell element at byte {pos}: type {typ}")
            _check_matrix(r, s, s + n, depth + 1)
            pos = r.next_pos(pos, s, n)
    elif cls in (2, 3):  # struct (object: a class name first)
        if cls == 3:
            typ, n, s = r.tag(pos, end)
            if typ != _MI_INT8:
                raise MatFormatError(f"object class name at byte {pos}: type {typ}")
            pos = r.next_pos(pos, s, n)
        typ, n, s = r.tag(pos, end)
        if typ != _MI_INT32 or n != 4:
            raise MatFormatError(f"field name length at byte {pos}: type {typ}, {n} bytes")
        (length,) = struct.unpack_from(r.e + "i", r.data, s)
        pos = r.next_pos(pos, s, n)
        typ, n, s = r.tag(pos, end)
        if typ != _MI_INT8 or length < 1 or length > 64 or n % length:
            raise MatFormatError(
                f"field names at byte {pos}: {n} bytes for names of {length} bytes"
            )
        fields = n // length
        pos = r.next_pos(pos, s, n)
        for _ in range(count * fields):
            typ, n, s = r.tag(pos, end)
            if typ != _MI_MATRIX:
                raise MatFormatError(f"struct field at byte {pos}: type {typ}")
            _check_matrix(r, s, s + n, depth + 1)
            pos = r.next_pos(pos, s, n)
    elif cls == 5:  # sparse: row indices, column indices, values (sizes not implied)
        for _ in range(3 if not flags & 0x08 else 4):
            typ, n, s = r.tag(pos, end)
            pos = r.next_pos(pos, s, n)
    else:
        raise MatFormatError(f"unknown array class {cls} at byte {start}")


def _check_elements(data: bytes, endian: str, start: int, depth: int) -> None:
    r = _Reader(data, endian)
    pos, end = start, len(data)
    while pos < end:
        if end - pos < 8 and not any(data[pos:end]):  # trailing padding
            return
        typ, n, s = r.tag(pos, end)
        if typ == _MI_COMPRESSED:
            if depth > 0:
                raise MatFormatError(f"nested compressed element at byte {pos}")
            try:
                inner = zlib.decompressobj().decompress(data[s : s + n], _MAX_DECOMPRESSED)
            except zlib.error as e:
                raise MatFormatError(f"compressed element at byte {pos}: {e}") from None
            _check_elements(inner, endian, 0, depth + 1)
        elif typ == _MI_MATRIX:
            _check_matrix(r, s, s + n, 0)
        else:
            raise MatFormatError(f"top-level element at byte {pos} of type {typ}")
        pos = r.next_pos(pos, s, n)


def check_mat5(data: bytes) -> None:
    """Check the structure of a MATLAB v5 file's bytes.

    Parameters
    ----------
    data : bytes
        The whole file.

    Raises
    ------
    MatFormatError
        If the header is not a v5 header or an element is inconsistent (the message gives its
        byte offset).
    """
    if len(data) < 128:
        raise MatFormatError(f"{len(data)} bytes: shorter than the 128-byte header")
    mark = data[126:128]
    if mark not in (b"IM", b"MI"):
        raise MatFormatError(f"no endian indicator in the header (got {mark!r})")
    _check_elements(data, "<" if mark == b"IM" else ">", 128, 0)

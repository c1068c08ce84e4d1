#!/usr/bin/env python3
"""Derives the hostile binaries of tests/data/binary from small-named.bpl

Run from the repository root after regenerating small-named.bpl with
  biimaps compile tests/data/binary/small.xml -o tests/data/binary/small-named.bpl
Each output breaks exactly one rule of docs/binary-format.md; where the
checksum would catch the change first, it is recomputed so that the
reader's deeper check has to.
"""
import struct
import zlib

DIR = "tests/data/binary/"


def fix_crc(data):
    return data[:-4] + struct.pack("<I", zlib.crc32(data[:-4]) & 0xFFFFFFFF)


def section(data, tag):
    """(offset, size) of the body of section `tag`."""
    count = data[24]
    pos, entries = 25, []
    for _ in range(count):
        t = data[pos]
        pos += 1
        size, shift = 0, 0
        while True:
            b = data[pos]
            pos += 1
            size |= (b & 0x7F) << shift
            shift += 7
            if b < 0x80:
                break
        entries.append((t, size))
    offset = pos
    for t, size in entries:
        if t == tag:
            return offset, size
        offset += size
    raise KeyError(tag)


def main():
    small = bytearray(open(DIR + "small-named.bpl", "rb").read())
    out = {}
    b = bytearray(small); b[0] = 0x88; out["bad-magic"] = b
    b = bytearray(small); b[8] = 4; out["bad-version"] = b
    sym, _ = section(small, 3)
    b = bytearray(small); b[sym + 2] ^= 0x20; out["bad-checksum"] = b
    out["truncated"] = bytearray(small[:100])
    b = bytearray(small); b[12] ^= 0x01; out["fingerprint-mismatch"] = fix_crc(b)
    # The symbol count claims 127 symbols: the strings run out.
    b = bytearray(small); b[sym] = 0x7F; out["symbol-count"] = fix_crc(b)
    # "camera" and "hover" swapped: the same plan, but not in the writer's
    # (sorted) order, so not canonical.
    body = bytes(small[sym + 1:sym + 14])
    assert body == b"\x06camera\x05hover", body
    b = bytearray(small); b[sym + 1:sym + 14] = b"\x05hover\x06camera"
    out["not-canonical"] = fix_crc(b)
    for name, data in out.items():
        open(DIR + name + ".bpl", "wb").write(bytes(data))


if __name__ == "__main__":
    main()

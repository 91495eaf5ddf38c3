#!/usr/bin/env python3
"""PSNR in dB between two PNG images over their 8-bit RGB channels.

Usage: png_psnr.py A.png B.png   ->  prints e.g. "34.17", or "inf" for identical pixels.
Exit 1 with a message on stderr when a file is not a PNG this reader handles or the sizes differ.

Standard library only (zlib), so tools/povray_examples.sh runs on a bare Debian with python3.
Handles non-interlaced PNGs of every colour type at bit depth 8 or 16 (16 is reduced to its
high byte, palette images are expanded); alpha is ignored, as POV-Ray writes RGB without +UA.
"""
import math
import struct
import sys
import zlib

CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}  # colour type -> samples per pixel


class PngError(Exception):
    pass


def read_chunks(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise PngError("not a PNG file")
    pos = 8
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        yield kind, data[pos + 8:pos + 8 + length]
        pos += 12 + length


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def unfilter(raw, height, stride, bpp):
    """Undo PNG's per-row filters; returns the rows as one bytearray."""
    out = bytearray(height * stride)
    prev = bytearray(stride)
    pos = 0
    for y in range(height):
        kind = raw[pos]
        row = bytearray(raw[pos + 1:pos + 1 + stride])
        pos += 1 + stride
        if kind == 1:
            for i in range(bpp, stride):
                row[i] = (row[i] + row[i - bpp]) & 255
        elif kind == 2:
            for i in range(stride):
                row[i] = (row[i] + prev[i]) & 255
        elif kind == 3:
            for i in range(stride):
                left = row[i - bpp] if i >= bpp else 0
                row[i] = (row[i] + ((left + prev[i]) >> 1)) & 255
        elif kind == 4:
            for i in range(stride):
                left = row[i - bpp] if i >= bpp else 0
                up_left = prev[i - bpp] if i >= bpp else 0
                row[i] = (row[i] + paeth(left, prev[i], up_left)) & 255
        elif kind != 0:
            raise PngError("bad filter type %d" % kind)
        out[y * stride:(y + 1) * stride] = row
        prev = row
    return out


def decode_rgb(path):
    """Returns (width, height, bytes of R,G,B per pixel)."""
    with open(path, "rb") as f:
        data = f.read()
    header, palette, idat = None, None, []
    for kind, body in read_chunks(data):
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = body
        elif kind == b"IDAT":
            idat.append(body)
    if header is None:
        raise PngError("no IHDR chunk")
    width, height, depth, ctype, _, _, interlace = header
    if interlace or depth not in (8, 16) or ctype not in CHANNELS:
        raise PngError("unsupported PNG (depth %d, colour type %d, interlace %d)"
                       % (depth, ctype, interlace))
    step = depth // 8
    bpp = CHANNELS[ctype] * step
    pixels = unfilter(zlib.decompress(b"".join(idat)), height, width * bpp, bpp)
    samples = pixels[::step]  # 16-bit: keep the high byte
    n = CHANNELS[ctype]
    rgb = bytearray(width * height * 3)
    if ctype == 2 or ctype == 6:
        for c in range(3):
            rgb[c::3] = samples[c::n]
    elif ctype == 3:
        if palette is None:
            raise PngError("palette image without PLTE")
        for c in range(3):
            rgb[c::3] = bytes(palette[3 * i + c] for i in samples)
    else:  # grey, grey + alpha
        for c in range(3):
            rgb[c::3] = samples[0::n]
    return width, height, rgb


def psnr(a, b):
    squared = sum((x - y) * (x - y) for x, y in zip(a, b))
    if squared == 0:
        return math.inf
    return 10.0 * math.log10(255.0 * 255.0 * len(a) / squared)


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: png_psnr.py A.png B.png\n")
        return 2
    try:
        wa, ha, a = decode_rgb(argv[1])
        wb, hb, b = decode_rgb(argv[2])
    except (OSError, PngError, zlib.error, struct.error, IndexError) as err:
        sys.stderr.write("png_psnr: %s\n" % err)
        return 1
    if (wa, ha) != (wb, hb):
        sys.stderr.write("png_psnr: sizes differ (%dx%d vs %dx%d)\n" % (wa, ha, wb, hb))
        return 1
    value = psnr(a, b)
    print("inf" if math.isinf(value) else "%.2f" % value)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

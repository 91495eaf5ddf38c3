#!/usr/bin/env python3
"""Writes the small images the image_map / bump_map / image_pattern reference scenes use
(tests/reference/scenes/6*_*.pov), with Python's standard library only. The PNGs are
committed; run this again only to change them: python3 tests/reference/scenes/maps/make_maps.py"""
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def write_png(name, width, height, color_type, rows, palette=None, trns=None, srgb=False):
    """rows: a list of `height` byte strings (one filter byte is added per row)."""
    raw = b"".join(b"\0" + bytes(r) for r in rows)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, color_type, 0, 0, 0))
    if srgb:
        out += chunk(b"sRGB", b"\0")
    if palette:
        out += chunk(b"PLTE", bytes(c for rgb in palette for c in rgb))
    if trns:
        out += chunk(b"tRNS", bytes(trns))
    out += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(out)


def colors8():
    # 8x8 RGB: every pixel its own colour, so a lookup's pixel can be told from its colour.
    rows = []
    for y in range(8):
        rows.append([c for x in range(8) for c in (x * 32 + 16, y * 32 + 16, 208 if (x + y) % 2 else 48)])
    write_png("colors8.png", 8, 8, 2, rows)


def height16():
    # 16x16 grey height field: a dome in the middle and a ridge along one diagonal.
    rows = []
    for y in range(16):
        row = []
        for x in range(16):
            dx, dy = (x - 7.5) / 7.5, (y - 7.5) / 7.5
            dome = max(0.0, 1 - dx * dx - dy * dy)
            ridge = 1.0 if abs(x - y) <= 1 else 0.0
            row.append(int(round(255 * min(1.0, 0.8 * dome + 0.5 * ridge))))
        rows.append(row)
    write_png("height16.png", 16, 16, 0, rows)


def palette4():
    # 4x4 paletted: index (x + y) % 4 of four colours; index 3 half transparent by tRNS.
    pal = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0)]
    rows = [[(x + y) % 4 for x in range(4)] for y in range(4)]
    write_png("palette4.png", 4, 4, 3, rows, palette=pal, trns=[255, 255, 255, 128])


def alpha8():
    # 8x8 RGBA: white, alpha rising from left (0) to right (255); a grey ramp down the rows.
    rows = []
    for y in range(8):
        rows.append([c for x in range(8) for c in (255, 255 - y * 32, 255, (x * 255) // 7)])
    write_png("alpha8.png", 8, 8, 6, rows)


def gray_levels():
    # 4x1 grey: levels 0, 64, 128, 255 (gamma measurements).
    write_png("gray_levels.png", 4, 1, 0, [[0, 64, 128, 255]])


def write_gif(name, width, height, palette, indices):
    """A GIF87a with a 4-entry global colour table; LZW codes of 3 bits, a clear code before
    every two pixels so that the code width never grows."""
    bits, nbits, out = 0, 0, bytearray()

    def put(code):
        nonlocal bits, nbits
        bits |= code << nbits
        nbits += 3
        while nbits >= 8:
            out.append(bits & 255)
            bits >>= 8
            nbits -= 8

    for i, index in enumerate(indices):
        if i % 2 == 0:
            put(4)  # clear
        put(index)
    put(5)  # end of information
    if nbits:
        out.append(bits & 255)
    data = b"".join(bytes([len(out[i:i + 255])]) + bytes(out[i:i + 255]) for i in range(0, len(out), 255))
    gif = b"GIF87a" + struct.pack("<HHBBB", width, height, 0x81, 0, 0) + bytes(c for rgb in palette for c in rgb)
    gif += b"," + struct.pack("<HHHHB", 0, 0, width, height, 0) + b"\x02" + data + b"\x00;"
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(gif)


def quad_gif():
    # 2x2 paletted GIF: indices 3, 2 / 1, 0 of red, green, blue, white.
    write_gif("quad.gif", 2, 2, [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255)], [3, 2, 1, 0])


if __name__ == "__main__":
    colors8()
    height16()
    palette4()
    alpha8()
    gray_levels()
    quad_gif()

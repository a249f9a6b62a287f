#!/usr/bin/env python3
"""Writes the image files of the bad-input table (images/). Run once; the outputs are committed.

Valid images come from oiiotool; the bad ones are cut or overwritten copies of them, and the PNGs with a
lying header are built by hand (signature, IHDR with its CRC, one IDAT, IEND) so the declared size is
whatever the case needs."""
import struct, subprocess, zlib, os

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "images")

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)

def png(path, w, h, rows):
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)  # 8-bit RGB
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))

def out(name):
    return os.path.join(here, name)

png(out("one_pixel.png"), 1, 1, b"\x00\x80\x40\x20")
png(out("zero_width.png"), 0, 4, b"")
png(out("huge_declared.png"), 100000, 100000, b"\x00" * 16)   # 10^10 texels, a few bytes of data
for ext in ("png", "jpg", "exr"):
    subprocess.run(["oiiotool", "--pattern", "checker:width=8:height=8", "64x64", "3", "-d",
                    "half" if ext == "exr" else "uint8", "-o", out("good." + ext)], check=True)
    data = open(out("good." + ext), "rb").read()
    open(out("truncated." + ext), "wb").write(data[: len(data) // 2])
    corrupt = bytearray(data)
    for i in range(len(corrupt) // 4, len(corrupt)):
        corrupt[i] = (i * 131) & 0xff
    open(out("corrupt." + ext), "wb").write(bytes(corrupt))
    open(out("empty." + ext), "wb").close()
subprocess.run(["oiiotool", "--pattern", "constant:color=0.5,0.5,0.5", "1024x1024", "3", "-d", "uint8",
                "-o", out("big.png")], check=True)
for ext in ("png", "jpg", "exr"):
    os.remove(out("good." + ext))

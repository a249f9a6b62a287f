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

def exr_header(path, w, h, channels, pixel_type, tile=None):
    """An uncompressed OpenEXR file by hand: magic, version (bit 9 = tiled), the required attributes,
    then an offset table of four entries and a few zero bytes: just enough for the header to be read."""
    def attr(name, kind, data):
        return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(data)) + data
    chlist = b"".join(c.encode() + b"\0" + struct.pack("<iB3xii", pixel_type, 0, 1, 1) for c in channels) + b"\0"
    box = struct.pack("<4i", 0, 0, w - 1, h - 1)
    head = b"\x76\x2f\x31\x01" + struct.pack("<I", 2 | (0x200 if tile else 0))
    head += attr("channels", "chlist", chlist) + attr("compression", "compression", b"\0")
    head += attr("dataWindow", "box2i", box) + attr("displayWindow", "box2i", box)
    head += attr("lineOrder", "lineOrder", b"\0") + attr("pixelAspectRatio", "float", struct.pack("<f", 1))
    head += attr("screenWindowCenter", "v2f", struct.pack("<2f", 0, 0)) + attr("screenWindowWidth", "float", struct.pack("<f", 1))
    if tile:
        head += attr("tiles", "tiledesc", struct.pack("<IIB", tile, tile, 0))
    head += b"\0"
    head += struct.pack("<4Q", *([len(head) + 32] * 4))
    with open(path, "wb") as f:
        f.write(head + b"\0" * 64)

png(out("one_pixel.png"), 1, 1, b"\x00\x80\x40\x20")
# 8 x 8 texels in tiles of 16384 x 16384: OpenEXR would allocate tile buffers of gigabytes while opening.
exr_header(out("huge_tiles.exr"), 8, 8, ["B", "G", "R"], 1, tile=16384)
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

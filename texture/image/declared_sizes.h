#pragma once
// A check of the sizes an image file declares for its own records, made before the library that reads
// the format sees the file. OpenEXR 3.1 allocates every header attribute's value at the size written in
// front of it (a 32-bit count, up to 2 GiB) before reading the bytes, and libpng does the same for every
// chunk: a 336-byte PNG whose tEXt chunk claims 2 GiB makes libpng allocate about that, and take seconds,
// before it finds the file ends. Both formats are lists of (size, record) pairs, so walking them with the
// file's length in hand finds such a size while holding no more than one record.
//
// OpenImageIO 2.4's JPEG reader takes the IPTC block of an APP13 "Photoshop 3.0" segment, and each IIM
// dataset in it, at the size they declare, reading past the segment (libjpeg's heap copy of it) when the
// size is larger (found by the image fuzzer); so those sizes must fit in the segment.
//
// OpenEXR reads known attribute types by their content (a channel list up to its empty name, a box2i as
// 16 bytes), so an attribute whose content does not match its size is refused as well: past it, OpenEXR
// would be reading a different header than the one walked here.
#include <optional>
#include <string>

namespace tt {

// Nothing for a file that is not OpenEXR, PNG or JPEG (by its magic number), or whose records all fit
// in the file (and, for EXR, agree with their types); otherwise what is wrong, e.g. "OpenEXR header
// attribute 'x' (y) declares 1162412032 bytes, but only 96 remain in the file" or "PNG chunk tEXt
// declares 2130706525 bytes, but only 250 remain in the file". EXR: single- and multi-part headers;
// PNG: every chunk up to IEND; JPEG: the APP13 segments before the scan, e.g. "JPEG APP13 IPTC block
// declares 102 bytes, but only 14 remain in the segment". Pixel data is not decoded.
std::optional<std::string> declared_size_problem(const std::string& path);

}  // namespace tt

"""PNG files in the tests, standard library only: the chunks (CRCs checked), the header, and
the rows of a non-interlaced image with its filters undone, so that a test can look at pixels
without the module, OpenImageIO or numpy."""
import struct
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"
CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}  # by colour type: grey, RGB, grey + alpha, RGBA


def chunks(data):
    """(kind, body) of each chunk in order; asserts the signature and every CRC."""
    assert data[:8] == SIGNATURE, "not a PNG"
    pos = 8
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        (crc,) = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        assert crc == zlib.crc32(kind + body), f"bad CRC in {kind}"
        yield kind, body
        pos += 12 + n


def header(data):
    """(width, height, bit depth, colour type) from the IHDR; None when data is not a PNG."""
    if data[:8] != SIGNATURE or data[12:16] != b"IHDR":
        return None
    return struct.unpack(">IIBB", data[16:26])


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else b if pb <= pc else c


def rows(data):
    """The unfiltered rows (a bytearray each) of a non-interlaced PNG, and its bytes per pixel."""
    w, h, depth, ctype = header(data)
    bpp = max(1, CHANNELS[ctype] * depth // 8)
    raw = zlib.decompress(b"".join(body for kind, body in chunks(data) if kind == b"IDAT"))
    stride = (w * CHANNELS[ctype] * depth + 7) // 8
    out, prev = [], bytearray(stride)
    for y in range(h):
        start = y * (stride + 1)
        f, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            line[i] = (line[i] + (0, a, b, (a + b) // 2, paeth(a, b, c))[f]) & 255
        out.append(line)
        prev = line
    return out, bpp

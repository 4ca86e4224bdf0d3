"""Image checks for the window and animation tests, with decoders the project did not write:
Pillow (Debian's python3-pil) reads fxr's PPM, PNG and GIF files; X's window dumps (xwd, from
x11-apps) are read here from their documented layout (X11/XWDFile.h), which Pillow lacks.

  images.py window-equals SHOT.xwd IMAGE ZOOM     the window shows IMAGE scaled by ZOOM, bit for bit
  images.py window-outlined SHOT.xwd IMAGE ZOOM   the same but for outlines in ff00ff, at least one
  images.py gif-frames ANIMATION.gif N [K=STILL ...]  N frames; frame K equal to the image STILL
  images.py gif-near ANIMATION.gif K=STILL MEAN   frame K differs from STILL, by at most MEAN levels
                                                  a channel on average (a frame reduced to 256 colours)
Exit status 0 when the check holds, 1 with a message when it does not.
"""
import struct
import sys

from PIL import Image

OUTLINE = (0xFF, 0x00, 0xFF)


def read_xwd(path):
    """A ZPixmap window dump of a TrueColor visual (24 or 32 bits a pixel) as an RGB image."""
    data = open(path, "rb").read()
    fields = struct.unpack(">25I", data[:100])  # the header is big-endian, whatever the server's order
    (header_size, _version, pixmap_format, _depth, width, height, _xoffset, byte_order, _unit, _bit_order,
     _pad, bits_per_pixel, bytes_per_line, _visual, red_mask, green_mask, blue_mask, _bits_rgb, _entries,
     ncolors) = fields[:20]
    if pixmap_format != 2 or bits_per_pixel not in (24, 32):
        raise SystemExit(f"{path}: not a 24/32-bit ZPixmap dump (format {pixmap_format}, {bits_per_pixel} bpp)")
    offset = header_size + 12 * ncolors  # the window's name is in the header; then the colour map
    order = "little" if byte_order == 0 else "big"
    step = bits_per_pixel // 8

    def channel(pixel, mask):
        shift = (mask & -mask).bit_length() - 1
        return (pixel & mask) >> shift

    rgb = bytearray()
    for y in range(height):
        row = data[offset + y * bytes_per_line: offset + y * bytes_per_line + width * step]
        for x in range(width):
            p = int.from_bytes(row[x * step: x * step + step], order)
            rgb += bytes((channel(p, red_mask), channel(p, green_mask), channel(p, blue_mask)))
    return Image.frombytes("RGB", (width, height), bytes(rgb))


def differences(shot, expected):
    if shot.size != expected.size:
        raise SystemExit(f"the window is {shot.size[0]}x{shot.size[1]}, the image scaled {expected.size[0]}x{expected.size[1]}")
    a, b = shot.tobytes(), expected.tobytes()
    width = shot.size[0]
    return [(i // 3 % width, i // 3 // width, tuple(a[i:i + 3]), tuple(b[i:i + 3]))
            for i in range(0, len(a), 3) if a[i:i + 3] != b[i:i + 3]]


def scaled(path, zoom):
    image = Image.open(path).convert("RGB")
    return image.resize((image.size[0] * zoom, image.size[1] * zoom), Image.NEAREST)


def window_check(shot_path, image_path, zoom, outlines):
    diff = differences(read_xwd(shot_path), scaled(image_path, int(zoom)))
    if outlines:
        wrong = [d for d in diff if d[2] != OUTLINE]
        if not diff:
            raise SystemExit("no outline drawn")
        diff = wrong
    if diff:
        x, y, got, want = diff[0]
        raise SystemExit(f"{len(diff)} window pixels differ from {image_path} x{zoom}; first at ({x},{y}): "
                         f"{got} where {want}")
    print(f"{shot_path}: equals {image_path} x{zoom}" + (" but for outlines" if outlines else ""))


def gif_frames(path, count, stills):
    animation = Image.open(path)
    if animation.format != "GIF" or animation.n_frames != count:
        raise SystemExit(f"{path}: {animation.format} of {animation.n_frames} frames, not a GIF of {count}")
    for item in stills:
        k, still = item.split("=", 1)
        animation.seek(int(k))
        diff = differences(animation.convert("RGB"), Image.open(still).convert("RGB"))
        if diff:
            x, y, got, want = diff[0]
            raise SystemExit(f"frame {k}: {len(diff)} pixels differ from {still}; first at ({x},{y}): {got} where {want}")
    print(f"{path}: {count} frames" + (f", {len(stills)} of them equal to their stills" if stills else ""))


def gif_near(path, item, mean):
    k, still = item.split("=", 1)
    animation = Image.open(path)
    animation.seek(int(k))
    a, b = animation.convert("RGB").tobytes(), Image.open(still).convert("RGB").tobytes()
    if len(a) != len(b):
        raise SystemExit(f"frame {k} and {still} differ in size")
    difference = sum(abs(x - y) for x, y in zip(a, b)) / len(a)
    if difference == 0 or difference > mean:
        raise SystemExit(f"frame {k}: {difference:.3f} levels a channel from {still} on average, not in (0, {mean}]")
    print(f"{path}: frame {k} is {difference:.3f} levels a channel from {still} on average")


def main(argv):
    if len(argv) == 5 and argv[1] in ("window-equals", "window-outlined"):
        window_check(argv[2], argv[3], argv[4], argv[1] == "window-outlined")
    elif len(argv) == 5 and argv[1] == "gif-near":
        gif_near(argv[2], argv[3], float(argv[4]))
    elif len(argv) >= 4 and argv[1] == "gif-frames":
        gif_frames(argv[2], int(argv[3]), argv[4:])
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main(sys.argv)

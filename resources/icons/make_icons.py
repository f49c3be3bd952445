#!/usr/bin/env python3
"""Renders somod's icon, drawn by hand in SVG, to the PNGs the program and the icon theme use.

    resources/icons/make_icons.py            writes somod-SIZE.png for every size
    resources/icons/make_icons.py --check    says whether the PNGs are those the SVGs give (CTest)

Exits 1 when --check finds a PNG that differs, 77 (a skipped test) where librsvg or cairo is
not there to render.

somod.svg is the icon (256 units square, scalable/apps, and 32 px up); somod-small.svg is the
same door and glove redrawn on the 16 px grid without the details that would blur into mud
(the panels, the shadow, the glove's fingers), as icon themes do for their smallest size.

Why librsvg: the SVG stays the one drawing and the PNGs are what every SVG viewer shows.
Qt cannot read SVG here (its SVG plugin is not installed, and somod's run-time packages do
not grow for it), so the PNGs are committed and only regenerating them needs librsvg and
cairo (librsvg2-2, libcairo2; called through ctypes, nothing to build). The PNG bytes are
written here, not by libpng: no time stamp, no gamma or text chunk, the same bytes for the
same pixels, so running this again changes nothing unless the drawing or librsvg changed.
"""
import ctypes
import ctypes.util
import pathlib
import struct
import sys
import zlib

HERE = pathlib.Path(__file__).resolve().parent
SIZES = (16, 32, 48, 64, 128, 256)
SMALL_UP_TO = 16  # sizes drawn from somod-small.svg


class RsvgRectangle(ctypes.Structure):
    _fields_ = [("x", ctypes.c_double), ("y", ctypes.c_double),
                ("width", ctypes.c_double), ("height", ctypes.c_double)]


def library(name, soname):
    path = ctypes.util.find_library(name) or soname
    try:
        return ctypes.CDLL(path)
    except OSError:
        print(f"make_icons.py: {soname} is needed to render the SVGs (Debian: librsvg2-2, libcairo2)", file=sys.stderr)
        sys.exit(77)


rsvg = library("rsvg-2", "librsvg-2.so.2")
cairo = library("cairo", "libcairo.so.2")
gobject = library("gobject-2.0", "libgobject-2.0.so.0")
rsvg.rsvg_handle_new_from_file.restype = ctypes.c_void_p
rsvg.rsvg_handle_new_from_file.argtypes = [ctypes.c_char_p, ctypes.c_void_p]
rsvg.rsvg_handle_render_document.argtypes = [ctypes.c_void_p, ctypes.c_void_p,
                                             ctypes.POINTER(RsvgRectangle), ctypes.c_void_p]
cairo.cairo_image_surface_create.restype = ctypes.c_void_p
cairo.cairo_create.restype = ctypes.c_void_p
cairo.cairo_create.argtypes = [ctypes.c_void_p]
cairo.cairo_image_surface_get_data.restype = ctypes.POINTER(ctypes.c_ubyte)
cairo.cairo_image_surface_get_data.argtypes = [ctypes.c_void_p]
cairo.cairo_image_surface_get_stride.argtypes = [ctypes.c_void_p]
for function in (cairo.cairo_surface_flush, cairo.cairo_surface_destroy, cairo.cairo_destroy,
                 gobject.g_object_unref):
    function.argtypes = [ctypes.c_void_p]


def render(svg, size):
    """The SVG drawn in a size x size square: rows of straight (not premultiplied) RGBA."""
    handle = rsvg.rsvg_handle_new_from_file(str(svg).encode(), None)
    if not handle:
        sys.exit(f"make_icons.py: librsvg cannot read {svg}")
    surface = cairo.cairo_image_surface_create(0, size, size)  # CAIRO_FORMAT_ARGB32
    context = cairo.cairo_create(surface)
    if not rsvg.rsvg_handle_render_document(handle, context, ctypes.byref(RsvgRectangle(0, 0, size, size)), None):
        sys.exit(f"make_icons.py: librsvg cannot render {svg}")
    cairo.cairo_surface_flush(surface)
    stride = cairo.cairo_image_surface_get_stride(surface)
    data = ctypes.string_at(cairo.cairo_image_surface_get_data(surface), stride * size)
    cairo.cairo_destroy(context)
    cairo.cairo_surface_destroy(surface)
    gobject.g_object_unref(handle)
    rows = []
    for y in range(size):
        row = bytearray()
        for x in range(size):
            b, g, r, a = data[y * stride + 4 * x:y * stride + 4 * x + 4]  # native-endian ARGB32
            if a:
                r, g, b = ((c * 255 + a // 2) // a for c in (r, g, b))
            row += bytes((r, g, b, a))
        rows.append(bytes(row))
    return rows


def png(rows):
    """A PNG file of 8-bit RGBA rows, with only the chunks it needs."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    header = struct.pack(">IIBBBBB", len(rows[0]) // 4, len(rows), 8, 6, 0, 0, 0)
    pixels = zlib.compress(b"".join(b"\0" + row for row in rows), 9)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", pixels) + chunk(b"IEND", b"")


def main():
    check = sys.argv[1:] == ["--check"]
    stale = []
    for size in SIZES:
        svg = HERE / ("somod-small.svg" if size <= SMALL_UP_TO else "somod.svg")
        target = HERE / f"somod-{size}.png"
        data = png(render(svg, size))
        if check:
            if not target.exists() or target.read_bytes() != data:
                stale.append(target.name)
        else:
            target.write_bytes(data)
    if stale:
        sys.exit("make_icons.py: not what the SVGs give (run resources/icons/make_icons.py): " + " ".join(stale))


if __name__ == "__main__":
    main()

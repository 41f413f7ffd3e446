"""Checks of the figure files the plot commands write: a PNG starts with the PNG signature and
has an IHDR chunk of non-zero size; an SVG has an <svg element and at least one path or
polyline."""
import os
import struct

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def check_png(path):
    """Returns a list of what is wrong with the PNG at path (empty: valid)."""
    if not os.path.isfile(path):
        return ["%s: missing" % path]
    data = open(path, "rb").read()
    if not data:
        return ["%s: empty" % path]
    if not data.startswith(PNG_SIGNATURE):
        return ["%s: no PNG signature" % path]
    if data[12:16] != b"IHDR":
        return ["%s: no IHDR chunk first" % path]
    width, height = struct.unpack(">II", data[16:24])
    if width == 0 or height == 0:
        return ["%s: image of %d x %d pixels" % (path, width, height)]
    return []


def check_svg(path):
    """Returns a list of what is wrong with the SVG at path (empty: valid)."""
    if not os.path.isfile(path):
        return ["%s: missing" % path]
    text = open(path, encoding="utf-8", errors="replace").read()
    if not text:
        return ["%s: empty" % path]
    problems = []
    if "<svg" not in text:
        problems.append("%s: no <svg element" % path)
    if "<path" not in text and "<polyline" not in text:
        problems.append("%s: no path or polyline" % path)
    return problems


def check_figure(stem):
    """The PNG and SVG of a figure stem."""
    return check_png(stem + ".png") + check_svg(stem + ".svg")

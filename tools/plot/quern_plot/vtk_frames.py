"""The contacts/ frames of a run (VTK XML PolyData indexed by contacts.pvd): their times, and the
surfaces' nodes in them with their point data. Raw appended data, plain or compressed with zlib
or LZMA (what Quern writes), is read here; anything else through VTK's own reader when python3-vtk9 is there."""

import os
import lzma
import re
import zlib

import numpy as np

from .tables import as_float

TYPES = {"Float64": "<f8", "Float32": "<f4", "Int32": "<i4", "Int64": "<i8", "UInt32": "<u4",
         "UInt64": "<u8", "Int8": "<i1", "UInt8": "<u1", "Int16": "<i2", "UInt16": "<u2"}
DECOMPRESSORS = {"vtkZLibDataCompressor": zlib.decompress,
                 "vtkLZMADataCompressor": lambda b: lzma.decompress(b, format=lzma.FORMAT_XZ)}


def attributes(tag):
    return dict(re.findall(r'(\w+)="([^"]*)"', tag))


def frames(contacts_dir):
    """[(time_s, path)] of contacts.pvd's frames in time order (else frame_*.vtp by name, with
    unknown times), or []."""
    pvd = os.path.join(contacts_dir, "contacts.pvd")
    out = []
    if os.path.isfile(pvd):
        try:
            with open(pvd, encoding="utf-8") as f:
                text = f.read()
        except (OSError, UnicodeDecodeError):
            text = ""
        for tag in re.findall(r"<DataSet\b[^>]*>", text):
            a = attributes(tag)
            t = as_float(a.get("timestep"))
            if t is not None and a.get("file"):
                out.append((t, os.path.join(contacts_dir, a["file"])))
    if not out and os.path.isdir(contacts_dir):
        names = sorted(n for n in os.listdir(contacts_dir) if re.fullmatch(r"frame_\d+\.vtp", n))
        out = [(float("nan"), os.path.join(contacts_dir, n)) for n in names]
    return sorted(out, key=lambda f: (np.isnan(f[0]), f[0]))


class Appended:
    """The raw appended data block of a VTK XML file: arrays by their offset, plain or compressed
    (VTK's block layout, each block a zlib stream or a whole .xz stream)."""

    def __init__(self, raw, head):
        root = re.search(r"<VTKFile\b[^>]*>", head)
        a = attributes(root.group(0) if root else "")
        if a.get("byte_order", "LittleEndian") != "LittleEndian":
            raise ValueError("big-endian data")
        self.decompress = DECOMPRESSORS.get(a.get("compressor"))
        if "compressor" in a and self.decompress is None:
            raise ValueError(f"compressor {a['compressor']}")
        self.header = np.dtype({"UInt64": "<u8", "UInt32": "<u4"}[a.get("header_type", "UInt32")])
        at = raw.find(b"<AppendedData")
        tag = raw[at:raw.index(b">", at) + 1].decode("latin-1")
        if 'encoding="raw"' not in tag:
            raise ValueError("appended data not raw")
        self.raw = raw
        self.start = raw.index(b"_", at + len(tag)) + 1

    def bytes_at(self, offset):
        h, pos = self.header.itemsize, self.start + offset
        if self.decompress is None:
            n = int(np.frombuffer(self.raw, self.header, 1, pos)[0])
            return self.raw[pos + h:pos + h + n]
        blocks = int(np.frombuffer(self.raw, self.header, 1, pos)[0])
        sizes = np.frombuffer(self.raw, self.header, 3 + blocks, pos)[3:].astype(int)
        data, at = [], pos + (3 + blocks) * h
        for n in sizes:
            data.append(self.decompress(self.raw[at:at + n]))
            at += n
        return b"".join(data)

    def array(self, tag_text):
        a = attributes(tag_text)
        values = np.frombuffer(self.bytes_at(int(a["offset"])), np.dtype(TYPES[a["type"]]))
        return values.reshape(-1, int(a.get("NumberOfComponents", "1")))


def read_pieces_raw(path, names):
    """[{"points": (n, 3), name: (n,) or (n, k)}] of each piece, its point data `names`."""
    with open(path, "rb") as f:
        raw = f.read()
    at = raw.find(b"<AppendedData")
    if at < 0:
        raise ValueError("no appended data block")
    head = raw[:at].decode("latin-1")
    data = Appended(raw, head)
    pieces = []
    for piece in re.findall(r"<Piece\b.*?</Piece>", head, re.S):
        point_data = re.search(r"<PointData\b.*?</PointData>", piece, re.S)
        points = re.search(r"<Points>.*?</Points>", piece, re.S)
        if not points:
            raise ValueError("a piece without Points")
        out = {"points": data.array(re.search(r"<DataArray\b[^>]*>", points.group(0)).group(0))[:, :3]}
        tags = re.findall(r"<DataArray\b[^>]*>", point_data.group(0) if point_data else "")
        for name in names:
            tag = next((t for t in tags if f'Name="{name}"' in t), None)
            if tag is None:
                raise ValueError(f"a piece without point data {name}")
            values = data.array(tag)
            if len(values) != len(out["points"]):
                raise ValueError(f"{name} and Points differ in length")
            out[name] = values[:, 0] if values.shape[1] == 1 else values
        pieces.append(out)
    return pieces


def read_pieces_vtk(path, names):
    """The same through VTK's reader (python3-vtk9), for the encodings read_pieces_raw lacks:
    one piece holding every piece's nodes."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    poly = reader.GetOutput()
    if reader.GetErrorCode() != 0 or poly is None or poly.GetPoints() is None:
        raise ValueError("VTK cannot read it")
    out = {"points": vtk_to_numpy(poly.GetPoints().GetData())[:, :3]}
    for name in names:
        a = poly.GetPointData().GetArray(name)
        if a is None:
            raise ValueError(f"no point data {name}")
        out[name] = vtk_to_numpy(a)
    return [out]


def read_pieces(path, names=("region_id",)):
    """The frame's pieces (read_pieces_raw; else VTK's reader); ValueError if neither can."""
    try:
        return read_pieces_raw(path, names)
    except (ValueError, KeyError, IndexError, TypeError, zlib.error, lzma.LZMAError) as raw_error:
        try:
            return read_pieces_vtk(path, names)
        except ImportError:
            raise ValueError(str(raw_error)) from None
        except (AttributeError, TypeError) as e:
            raise ValueError(f"{raw_error}; VTK: {e}") from None

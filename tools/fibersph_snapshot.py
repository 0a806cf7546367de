"""Reads FiberSPH snapshots (src_common/io/snapshot.h, format version 1) into numpy arrays.

    from fibersph_snapshot import read_snapshot, list_snapshots
    s = read_snapshot("out/part_0010.fsph"); s.time, s.fields["pos"]  # (np, 3) array
"""
import glob
import os
import re
import struct

import numpy as np

# The "kind" field's codes (ParticleKindCode, src_common/particles/particle_view.h).
KIND_FIXED, KIND_MOVING, KIND_FLUID = 0, 1, 2

_TYPES = {"f32": np.float32, "f64": np.float64, "u8": np.uint8, "u16": np.uint16, "u32": np.uint32}


class Snapshot:
    def __init__(self, time, step, np_, attributes, fields):
        self.time, self.step, self.np, self.attributes, self.fields = time, step, np_, attributes, fields


def read_snapshot(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"FSPHSNAP":
        raise ValueError(f"snapshot '{path}': not a FiberSPH snapshot")
    version, hlen = struct.unpack_from("<II", data, 8)
    if version != 1:
        raise ValueError(f"snapshot '{path}': format version {version} is not supported")
    if data[-8:] != b"FSPHEND\n":
        raise ValueError(f"snapshot '{path}': truncated (no end marker)")
    header = data[16:16 + hlen].decode()
    time = step = count = None
    attrs, specs = {}, []
    for line in header.splitlines():
        parts = line.split(" ", 2)
        if parts[0] == "time":
            time = float(parts[1])
        elif parts[0] == "step":
            step = int(parts[1])
        elif parts[0] == "np":
            count = int(parts[1])
        elif parts[0] == "attr":
            attrs[parts[1]] = parts[2] if len(parts) > 2 else ""
        elif parts[0] == "field":
            name, typ, ncomp = line.split()[1:4]
            specs.append((name, _TYPES[typ], int(ncomp)))
    off = 16 + hlen
    fields = {}
    for name, typ, ncomp in specs:
        nbytes = count * ncomp * np.dtype(typ).itemsize
        arr = np.frombuffer(data, dtype=typ, count=count * ncomp, offset=off)
        fields[name] = arr.reshape(count, ncomp) if ncomp > 1 else arr
        off += nbytes
    return Snapshot(time, step, count, attrs, fields)


def list_snapshots(outdir):
    files = [f for f in glob.glob(os.path.join(outdir, "part_*.fsph")) if re.search(r"part_\d{4,}\.fsph$", f)]
    return sorted(files, key=lambda f: int(re.search(r"part_(\d+)\.fsph$", f).group(1)))

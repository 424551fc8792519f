#!/usr/bin/python3
"""Makes a hostile copy of a good propload table: damage_table.py GOOD.h5 OUT.h5 DEFECT.

Each defect is one of the layouts or contents issue 13 found accepted, crashing or costly; the
tests expect propload to refuse the result with exit 2 and a message (hostile_tables.sh). The
copy gets a fresh digest in its user block (as a hostile writer would give it), so that the
check that refuses it is the one the defect is about, not the digest."""
import hashlib
import os
import shutil
import sys

import h5py
import numpy as np

good, out, defect = sys.argv[1:4]
if defect == "short_axis_storage":
    # Found by fuzz_hdf5_table (tests/data/fuzz_short_axis_storage.h5): the contiguous storage
    # of /axes/alpha is shorter than its shape, and HDF5 1.10 read past its buffer.
    good = os.path.join(os.path.dirname(__file__), "..", "data", "fuzz_short_axis_storage.h5")
shutil.copyfile(good, out)


def replace(f, path, data=None, **create):
    """Deletes the dataset at path and writes another in its place."""
    del f[path]
    return f.create_dataset(path, data=data, **create)


with h5py.File(out, "r+") as f:
    vlen = h5py.string_dtype("utf-8")
    if defect == "schema_array":  # a string attribute with 2 elements (variable length)
        f.attrs.create("schema", ["propload-table", "propload-table"], dtype=vlen)
    elif defect == "schema_fixed_array":  # the same with fixed-length strings
        f.attrs.create("schema", np.array([b"propload-table"] * 3, dtype="S16"))
    elif defect == "version_array":  # an integer attribute with 4 elements
        f.attrs.create("schema_version", np.array([1, 1, 1, 1], dtype=np.int32))
    elif defect == "status_larger":  # a status dataset larger than its axes
        shape = f["/steady/status"].shape
        replace(f, "/steady/status", np.ones((shape[0] + 7,) + shape[1:], dtype=np.uint8))
    elif defect == "inf_value":  # a value that is not finite, status converged
        d = f["/steady/coefficients"]
        d[0, 0, 0, 0, 0] = np.inf
    elif defect == "nan_derivative":
        d = f["/unsteady/d_alpha"]  # h5py reads the compound {r, i} as complex
        d[0, 0, 0, 0, 0] = complex(np.nan, d[0, 0, 0, 0, 0].imag)
    elif defect == "huge_axis":  # 2^26 breakpoints that cost 1 GB to read, 8 MB on disk
        replace(f, "/axes/J", shape=(1 << 26,), dtype=np.float64, chunks=(1 << 20,))
    elif defect == "subnormal_axis":  # cells of subnormal width
        n = f["/axes/alpha"].shape[0]
        replace(f, "/axes/alpha", np.arange(n) * 5e-324)
    elif defect == "float32_coefficients":
        data = f["/steady/coefficients"][...]
        replace(f, "/steady/coefficients", data.astype(np.float32), chunks=True)
    elif defect == "integer_status":
        data = f["/steady/status"][...]
        replace(f, "/steady/status", data.astype(np.int64), chunks=True)
    elif defect == "integer_axis":
        data = f["/axes/pitch"][...]
        replace(f, "/axes/pitch", (data * 100).astype(np.int32))
    elif defect == "compound_names":  # fields a and b instead of r and i
        data = f["/unsteady/d_beta"][...]
        other = np.dtype([("a", np.float64), ("b", np.float64)])
        replace(f, "/unsteady/d_beta", np.rec.fromarrays([data.real, data.imag], dtype=other),
                chunks=True)
    elif defect == "external_storage":  # the values held in another file
        data = f["/steady/coefficients"][...]
        with open(out + ".external", "wb") as e:
            e.write(data.astype("<f8").tobytes())
        replace(f, "/steady/coefficients", shape=data.shape, dtype="<f8",
                external=[(out + ".external", 0, h5py.h5f.UNLIMITED)])
    elif defect == "missing_d_alpha":  # a damaged link name: the dataset can no longer be found
        f.move("/unsteady/d_alpha", "/unsteady/d_alphb")
    elif defect == "missing_unsteady_group":
        f.move("/unsteady", "/unstebdy")
    # Format 2 (a good table of format 2 given):
    elif defect == "v2_without_frame":  # the root attribute that says what frame the values are in
        del f.attrs["frame"]
    elif defect == "v2_frame_foreign":
        f.attrs.create("frame", "cross-flow along +y", dtype=vlen)
    elif defect == "v2_steady_rank":  # a fourth axis in the steady table of format 2
        data = f["/steady/coefficients"][...]
        replace(f, "/steady/coefficients", data[:, :, :, np.newaxis, :], chunks=True)
    elif defect == "v2_missing_axis":  # a damaged link name: an axis that can no longer be found
        f.move("/steady/J_cross", "/steady/J_crosr")
    elif defect == "v2_version_1_layout":  # version 1 claimed for a file of the version 2 layout
        f.attrs.create("schema_version", 1, dtype=np.int32)
    elif defect not in ("heap_zero_object", "heap_object_too_large", "heap_free_space_too_large",
                        "short_axis_storage"):
        sys.exit("unknown defect " + defect)

if defect.startswith("heap_"):  # found by fuzzing: HDF5 1.10 walked forever, or read beyond
    data = bytearray(open(out, "rb").read())
    heap = data.find(b"GCOL\x01")
    assert heap > 0, "no global heap collection"
    first = heap + 16  # the first object's header: index u16, references u16, 4 reserved, size
    assert int.from_bytes(data[first:first + 2], "little") > 0, "the first object is free space"
    if defect == "heap_zero_object":
        data[first:first + 16] = bytes(16)  # index 0 (free space), size 0
    elif defect == "heap_object_too_large":
        data[first + 8:first + 16] = (1 << 31).to_bytes(8, "little")  # 2 GiB in a small heap
    else:  # a free-space object (index 0), found by walking the objects, made 32 TiB; the first
        # collection can be exactly full (its strings hold the checkout's paths), then a later
        # one has the free space
        def free_space_object(collection):
            size, p = int.from_bytes(data[collection + 8:collection + 16], "little"), 16
            while p + 16 <= size:
                if int.from_bytes(data[collection + p:collection + p + 2], "little") == 0:
                    return collection + p
                p += 16 + (int.from_bytes(data[collection + p + 8:collection + p + 16],
                                          "little") + 7) // 8 * 8
            return None
        collection, free = heap, None
        while collection > 0 and free is None:
            free = free_space_object(collection)
            collection = data.find(b"GCOL\x01", collection + 1)
        assert free is not None, "no free space in any global heap collection"
        data[free + 8:free + 16] = (1 << 45).to_bytes(8, "little")
    open(out, "wb").write(bytes(data))

# The digest block (schemas/table-v1.md): "propload-sha256 ", the SHA-256 of every byte after
# the 512-byte user block, a newline.
with open(out, "r+b") as f:
    if f.read(16) == b"propload-sha256 ":
        f.seek(512)
        digest = hashlib.sha256(f.read()).hexdigest()
        f.seek(0)
        f.write(b"propload-sha256 " + digest.encode() + b"\n")

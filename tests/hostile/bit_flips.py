#!/usr/bin/python3
"""Single-bit flips in a good table are refused: bit_flips.py PROPLOAD GOOD.h5 WORK_DIR.

Issue 13: 166 of 192 single-bit flips in /axes/J passed `inspect --check` (0.9 became 0.65); a
flipped byte in a link name dropped /unsteady/d_alpha; a flipped chunk-index byte made a chunk
read as zeros. Every one of these flips must now give exit 2 and a message naming the file."""
import os
import subprocess
import sys

import h5py
import numpy as np

propload, good, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
original = open(good, "rb").read()


def refused(data, what):
    path = os.path.join(work, "flipped.h5")
    with open(path, "wb") as f:
        f.write(data)
    run = subprocess.run([propload, "inspect", path, "--check"], capture_output=True, text=True,
                         timeout=60)
    if run.returncode != 2 or path not in run.stderr + run.stdout:
        sys.exit("FAIL: %s: exit %d: %s%s" % (what, run.returncode, run.stdout, run.stderr))


def flip(offset, bit):
    data = bytearray(original)
    data[offset] ^= 1 << bit
    return bytes(data)


# Every bit of the J breakpoints, found by their bytes in the file.
with h5py.File(good, "r") as f:
    axis = f["/axes/J"][...].astype("<f8").tobytes()
    chunk = f["/unsteady/d_alpha"].id.get_chunk_info(0)
start = original.find(axis)
assert start > 0 and original.find(axis, start + 1) < 0, "the J axis bytes are not unique"
for offset in range(start, start + len(axis)):
    for bit in range(8):
        refused(flip(offset, bit), "bit %d of byte %d of /axes/J" % (bit, offset - start))
# The link name d_alpha (every occurrence), and the bytes around the chunk address in the index.
name = original.find(b"d_alpha")
assert name > 0
while name >= 0:
    refused(flip(name + 2, 0), "link name d_alpha at %d" % name)
    name = original.find(b"d_alpha", name + 1)
address = chunk.byte_offset.to_bytes(8, "little")
index = original.find(address)
assert index > 0, "the chunk address is not in the file"
for offset in range(index, index + 8):
    refused(flip(offset, 3), "chunk index byte %d" % (offset - index))
# The digest block zeroed: the attribute file_digest says there must be one.
refused(bytes(512) + original[512:], "digest block zeroed")
print("PASS: %d flips refused" % (len(axis) * 8))

"""Rewrites one field of a gelview checkpoint and fixes its length and CRC-32, as a hostile
user would. Usage: craft.py IN OUT WHAT; WHAT is nan (the first snapshot value NaN),
row_max (row = LONG_MAX), row_time (a row not at the checkpoint's time), n_snap (one
snapshot value fewer declared than stored), method (a snapshot tagged bdf2 in an esdirk32
run), unknown_method (a tag naming no integrator) or untagged (version 1: no tag)."""
import math
import struct
import sys
import zlib

src, dst, what = sys.argv[1:4]
data = open(src, "rb").read()
end = data.index(b"end-of-header\n") + len(b"end-of-header\n")
head = data[:end].decode().split("\n")
fields = {line.split(" ")[0]: i for i, line in enumerate(head)}
cfg_bytes = int(head[fields["config_bytes"]].split(" ")[1])
body = bytearray(data[end:-15])
if what == "nan":
    struct.pack_into("<d", body, cfg_bytes, math.nan)
elif what == "row_max":
    head[fields["row"]] = "row 9223372036854775807"
elif what == "row_time":
    head[fields["row"]] = "row 7"
elif what == "n_snap":
    n = int(head[fields["snapshot_doubles"]].split(" ")[1])
    head[fields["snapshot_doubles"]] = "snapshot_doubles %d" % (n - 1)
    del body[-8:]
elif what == "method":
    head[fields["snapshot_method"]] = "snapshot_method bdf2"
elif what == "unknown_method":
    head[fields["snapshot_method"]] = "snapshot_method rk45"
elif what == "untagged":
    head[0] = "gelview-checkpoint 1"
    del head[fields["snapshot_method"]]
out = "\n".join(head).encode() + bytes(body)
total = len(out) + 15
lines = out.split(b"\n", 2)
lines[1] = b"length %016d" % total
out = b"\n".join(lines)
out += b"crc32 %08x\n" % (zlib.crc32(out) & 0xFFFFFFFF)
open(dst, "wb").write(out)

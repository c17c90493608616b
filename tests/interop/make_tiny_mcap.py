#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Writes tests/interop/data/tiny.mcap, the golden file of tst_mcap_writer:
# the MCAP spec's layout (mcap.dev/spec) laid out by hand, independently of
# the C++ writer, with zlib's CRC-32. One schema "S" (encoding "E", data "{}"),
# one channel "/t" (json), one message (log time 5, publish time 6, "{}"),
# in one uncompressed chunk with its message index, then DataEnd, the summary
# (schema, channel, statistics, chunk index), summary offsets and the footer.
# Usage: make_tiny_mcap.py OUT.mcap
import struct, zlib
u8=lambda v: struct.pack('<B',v); u16=lambda v: struct.pack('<H',v); u32=lambda v: struct.pack('<I',v); u64=lambda v: struct.pack('<Q',v)
s=lambda t: u32(len(t))+t
rec=lambda op,c: u8(op)+u64(len(c))+c
magic=b'\x89MCAP0\r\n'
header=rec(1, s(b'')+s(b'odomice'))
schema_c=u16(1)+s(b'S')+s(b'E')+s(b'{}')
channel_c=u16(1)+u16(1)+s(b'/t')+s(b'json')+u32(0)
msg=rec(5, u16(1)+u32(0)+u64(5)+u64(6)+b'{}')
chunk_records=msg
chunk_c=u64(5)+u64(5)+u64(len(chunk_records))+u32(zlib.crc32(chunk_records))+s(b'')+u64(len(chunk_records))+chunk_records
data=magic+header+rec(3,schema_c)+rec(4,channel_c)
chunk_off=len(data)
data+=rec(6,chunk_c)
chunk_len=len(data)-chunk_off
mi_off=len(data)
data+=rec(7, u16(1)+u32(16)+u64(5)+u64(0))
mi_len=len(data)-mi_off
data+=rec(15, u32(zlib.crc32(data)))
summary_start=len(data)
groups=[]
def group(op, b):
    global data
    groups.append((op,len(data),len(b))); data+=b
group(3, rec(3,schema_c))
group(4, rec(4,channel_c))
group(11, rec(11, u64(1)+u16(1)+u32(1)+u32(0)+u32(0)+u32(1)+u64(5)+u64(5)+u32(10)+u16(1)+u64(1)))
group(8, rec(8, u64(5)+u64(5)+u64(chunk_off)+u64(chunk_len)+u32(10)+u16(1)+u64(mi_off)+u64(mi_len)+s(b'')+u64(len(chunk_records))+u64(len(chunk_records))))
so_start=len(data)
for op,st,ln in groups: data+=rec(14, u8(op)+u64(st)+u64(ln))
footer_prefix=u8(2)+u64(20)+u64(summary_start)+u64(so_start)
crc=zlib.crc32(data[summary_start:]+footer_prefix)
data+=footer_prefix+u32(crc)+magic
import sys; open(sys.argv[1],'wb').write(data)

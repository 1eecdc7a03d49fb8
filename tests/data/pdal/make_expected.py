#!/usr/bin/env python3
"""The records of PDAL's SBET and smrmsg test files decoded independently of hamilton (Python's
struct, little-endian doubles), written as hexadecimal floats for tests/test_sbet.cpp to compare
bit for bit:

    /usr/bin/python3 tests/data/pdal/make_expected.py   (from the repository root)

2-points_expected.txt: both SBET records, 17 values a line; smrmsg_expected.txt: records 0, 1, 2,
10000 and the last, each "index: 10 values".
"""
import os
import struct

here = os.path.dirname(os.path.abspath(__file__))


def records(name, fields):
    data = open(os.path.join(here, name), 'rb').read()
    size = 8 * fields
    return [struct.unpack('<%dd' % fields, data[i:i + size]) for i in range(0, len(data) - size + 1, size)]


with open(os.path.join(here, '2-points_expected.txt'), 'w') as out:
    for r in records('2-points.sbet', 17):
        out.write(' '.join(v.hex() for v in r) + '\n')

smrmsg = records('smrmsg.smrmsg', 10)
with open(os.path.join(here, 'smrmsg_expected.txt'), 'w') as out:
    for i in (0, 1, 2, 10000, len(smrmsg) - 1):
        out.write('%d: %s\n' % (i, ' '.join(v.hex() for v in smrmsg[i])))

#!/usr/bin/env python3
"""Per-topic message counts and first/last timestamps of a PX4 ULog file, from the public format alone.

An oracle for the tests of arena's C++ reader (tests/format/test_ulog.cpp), written separately from it: the file
is read whole, the formats are resolved by name to byte sizes, and each data message's timestamp is taken at the
offset of the top-level `uint64_t timestamp` field. Appended data (incompatible flag bit 0) is read as the format
says: the part before each appended offset ends at the last message that fits before the offset.

Usage: ulog_counts.py FILE.ulg [--field TOPIC:MULTI_ID:FIELD ...]
Prints JSON: {"start": us, "last": us, "dropouts": n, "syncs": n, "strings": n,
              "topics": [{"name", "multi_id", "count", "first", "last"}], "fields": {"T:I:F": [first values]}}
"""
import json
import struct
import sys

SIZES = {"int8_t": 1, "uint8_t": 1, "int16_t": 2, "uint16_t": 2, "int32_t": 4, "uint32_t": 4,
         "int64_t": 8, "uint64_t": 8, "float": 4, "double": 8, "bool": 1, "char": 1}
CODES = {"int8_t": "b", "uint8_t": "B", "int16_t": "h", "uint16_t": "H", "int32_t": "i", "uint32_t": "I",
         "int64_t": "q", "uint64_t": "Q", "float": "f", "double": "d", "bool": "b", "char": "b"}


def parse_type(text):
    if "[" in text:
        name, count = text[:-1].split("[")
        return name, int(count)
    return text, 0


def main(argv):
    path = argv[1]
    wanted = []
    for i, a in enumerate(argv):
        if a == "--field":
            topic, multi, field = argv[i + 1].split(":")
            wanted.append((topic, int(multi), field))
    data = open(path, "rb").read()
    assert data[:7] == b"ULog\x01\x12\x35", "not a ULog file"
    start, = struct.unpack_from("<Q", data, 8)
    formats = {}      # name -> [(type, count, field name)]
    appended = []
    pos = 16
    # Definitions: up to the first subscription or logged string.
    while pos + 3 <= len(data):
        size, kind = struct.unpack_from("<HB", data, pos)
        body = data[pos + 3:pos + 3 + size]
        if kind in b"ALCDRSO":
            break
        if kind == ord("B"):
            incompat = body[8]
            offsets = struct.unpack_from("<3Q", body, 16)
            if incompat & 1:
                appended = sorted(o for o in offsets if o != 0)
        elif kind == ord("F"):
            text = body.split(b"\0")[0].decode()
            name, fields = text.split(":", 1)
            formats[name] = []
            for item in fields.split(";"):
                if item:
                    t, n = item.split(" ")
                    tname, count = parse_type(t)
                    formats[name].append((tname, count, n))
        pos += 3 + size

    def size_of(name):
        total = 0
        for tname, count, _ in formats[name]:
            one = SIZES[tname] if tname in SIZES else size_of(tname)
            total += one * max(count, 1)
        return total

    def offset_of(name, field):
        offset = 0
        for tname, count, fname in formats[name]:
            one = SIZES[tname] if tname in SIZES else size_of(tname)
            if fname == field:
                return offset, tname
            offset += one * max(count, 1)
        return None, None

    subs = {}     # msg_id -> key (name, multi_id)
    stats = {}    # key -> [count, first, last]
    values = {}
    last = start
    dropouts = syncs = strings = 0
    appended = [o for o in appended if o > pos]
    while True:
        while appended and appended[0] <= pos:
            appended.pop(0)
        if pos + 3 > len(data):
            if appended:
                pos = appended.pop(0)
                continue
            break
        size, kind = struct.unpack_from("<HB", data, pos)
        if appended and pos + 3 + size > appended[0]:
            pos = appended.pop(0)
            continue
        if pos + 3 + size > len(data):
            break
        body = data[pos + 3:pos + 3 + size]
        if kind == ord("A"):
            multi, msg_id = struct.unpack_from("<BH", body, 0)
            name = body[3:].split(b"\0")[0].decode()
            subs[msg_id] = (name, multi)
            stats.setdefault((name, multi), [0, 0, 0])
        elif kind == ord("R"):
            subs.pop(struct.unpack_from("<H", body, 0)[0], None)
        elif kind == ord("D"):
            msg_id, = struct.unpack_from("<H", body, 0)
            key = subs[msg_id]
            off, _ = offset_of(key[0], "timestamp")
            ts, = struct.unpack_from("<Q", body, 2 + off)
            s = stats[key]
            if s[0] == 0:
                s[1] = ts
            s[2] = ts
            s[0] += 1
            last = max(last, ts)
            for topic, multi, field in wanted:
                if (topic, multi) == key:
                    foff, ftype = offset_of(topic, field)
                    v, = struct.unpack_from("<" + CODES[ftype], body, 2 + foff)
                    values.setdefault("%s:%d:%s" % (topic, multi, field), []).append(v)
        elif kind == ord("O"):
            dropouts += 1
        elif kind == ord("S"):
            syncs += 1
        elif kind in (ord("L"), ord("C")):
            strings += 1
        pos += 3 + size

    topics = [{"name": k[0], "multi_id": k[1], "count": v[0], "first": v[1], "last": v[2]}
              for k, v in sorted(stats.items())]
    print(json.dumps({"start": start, "last": last, "dropouts": dropouts, "syncs": syncs, "strings": strings,
                      "topics": topics, "fields": {k: v[:5] for k, v in values.items()}}))


if __name__ == "__main__":
    main(sys.argv)

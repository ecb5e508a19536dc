#!/usr/bin/env python3
"""Writes a metrics.json without the entries that name the run rather than its result.

usage: strip_metrics.py METRICS_JSON OUTPUT_JSON KEY [KEY ...]

Every member named KEY is removed at any depth (e.g. "seconds" of the stages); the rest is
written sorted, one member per line, so that two results can be compared byte for byte.
"""
import json
import sys


def strip(value, keys):
    if isinstance(value, dict):
        return {k: strip(v, keys) for k, v in value.items() if k not in keys}
    if isinstance(value, list):
        return [strip(v, keys) for v in value]
    return value


with open(sys.argv[1]) as source:
    data = strip(json.load(source), set(sys.argv[3:]))
with open(sys.argv[2], "w") as out:
    json.dump(data, out, sort_keys=True, indent=1)

#!/usr/bin/env python3
"""Reads a sarnwalk forward-model file (forward_models.json; format "sarnwalk-forward-models",
version 2) with the Python standard library alone, and checks its checksum.

The checksum is FNV-1a 64 of the UTF-8 bytes of the document without its "checksum" member, dumped
as json.dumps(doc, sort_keys=True, separators=(",", ":")), written "fnv1a64:" + 16 hex digits.
Doubles are JSON numbers that read back to the very doubles sarnwalk saved; null marks a value not
stored (a gait slot not trained yet).

usage: tools/model_file.py FILE [PATH ...]
  prints "<kind> forward models, 6 legs, checksum ok", then the value at each PATH (keys and list
  indexes joined by "/", e.g. legs/R0/sarn/rls/p/3/4) as repr(); exits 1 for a file it refuses.

As a module: load(path) returns the document (a dict) after the same checks.
"""
import json
import sys

FORMAT = "sarnwalk-forward-models"
VERSION = 2
LEGS = ("R0", "R1", "R2", "L0", "L1", "L2")


def checksum(doc):
    """The checksum of a document (its own "checksum" member left out)."""
    content = {k: v for k, v in doc.items() if k != "checksum"}
    h = 0xCBF29CE484222325
    for c in json.dumps(content, sort_keys=True, separators=(",", ":")).encode():
        h = ((h ^ c) * 0x100000001B3) % 2**64
    return "fnv1a64:%016x" % h


def load(path):
    """The document of a model file; ValueError naming the file for one that is not."""
    with open(path, encoding="utf-8") as f:
        try:
            doc = json.load(f)
        except ValueError as e:
            raise ValueError(f"{path}: not a JSON document ({e})") from e
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise ValueError(f"{path}: not a sarnwalk forward-model file")
    if doc.get("version") != VERSION:
        raise ValueError(f"{path}: format version {doc.get('version')} is not {VERSION}")
    if doc.get("checksum") != checksum(doc):
        raise ValueError(f"{path}: checksum mismatch: the file is corrupt")
    missing = [leg for leg in LEGS if leg not in doc.get("legs", {})]
    if missing:
        raise ValueError(f"{path}: leg {missing[0]} missing")
    return doc


def value_at(doc, path):
    v = doc
    for part in path.split("/"):
        v = v[int(part)] if isinstance(v, list) else v[part]
    return v


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        doc = load(argv[1])
    except (OSError, ValueError) as e:
        print(f"model_file.py: {e}", file=sys.stderr)
        return 1
    print(f"{doc['kind']} forward models, {len(doc['legs'])} legs, checksum ok")
    for path in argv[2:]:
        print(repr(value_at(doc, path)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

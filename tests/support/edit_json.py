#!/usr/bin/env python3
"""Writes a changed copy of a JSON file, for tests that need a variant of a
checked-in file (a moved lane, a typo in a key).

  edit_json.py IN OUT EDIT...
    PATH=JSON   set the value at PATH (JSON text: 1.5, "a", [[0,1],[0,2]])
    PATH~       delete the key or item at PATH
    PATH>NAME   rename the key at PATH to NAME, keeping its place
  PATH is dot-separated; integers index arrays: players.1.terms.0.weight
"""
import json
import sys


def walk(doc, parts):
    for p in parts:
        doc = doc[int(p)] if isinstance(doc, list) else doc[p]
    return doc


def key(parent, last):
    return int(last) if isinstance(parent, list) else last


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__)
    doc = json.load(open(argv[1]))
    for edit in argv[3:]:
        if "=" in edit:
            path, value = edit.split("=", 1)
            parts = path.split(".")
            parent = walk(doc, parts[:-1])
            parent[key(parent, parts[-1])] = json.loads(value)
        elif edit.endswith("~"):
            parts = edit[:-1].split(".")
            parent = walk(doc, parts[:-1])
            del parent[key(parent, parts[-1])]
        elif ">" in edit:
            path, name = edit.split(">", 1)
            parts = path.split(".")
            parent = walk(doc, parts[:-1])
            items = [(name if k == parts[-1] else k, v) for k, v in parent.items()]
            parent.clear()
            parent.update(items)
        else:
            sys.exit(f"bad edit {edit!r}\n{__doc__}")
    with open(argv[2], "w") as out:
        json.dump(doc, out, indent=1)


if __name__ == "__main__":
    main(sys.argv)

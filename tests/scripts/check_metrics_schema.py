#!/usr/bin/env python3
"""Checks metrics.json files, and the Python scripts that read them, against the one definition
of metrics.json: docs/metrics.schema.json (a JSON Schema, draft 2020-12).

  check_metrics_schema.py SCHEMA [--script FILE]... [METRICS.json]...

Every METRICS file must validate: each required key present, no other key, each value of its
type, enum, range and pattern, nested objects and lists alike. Every key a --script reads from
a metrics dict (m["key"], m.get("key"), and the key lists given to read_json) must be a
property of the schema. Exit 0 when all pass, 1 with one line per problem otherwise.
Only the keywords the schema uses are implemented; an unknown keyword is itself a failure, so
that a schema change this checker cannot follow does not pass unchecked.
"""
import json
import re
import sys

KNOWN = {"$schema", "$id", "$ref", "$defs", "title", "description", "type", "properties",
         "required", "additionalProperties", "items", "enum", "minimum", "maximum",
         "exclusiveMinimum", "maxItems", "pattern", "x-unit", "x-db"}
TYPES = {
    "object": lambda v: isinstance(v, dict),
    "array": lambda v: isinstance(v, list),
    "string": lambda v: isinstance(v, str),
    "boolean": lambda v: isinstance(v, bool),
    "integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
    "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
    "null": lambda v: v is None,
}


def resolve(root, schema):
    ref = schema.get("$ref")
    if ref is None:
        return schema
    if not ref.startswith("#/$defs/"):
        raise ValueError(f"unsupported $ref {ref}")
    return dict(root["$defs"][ref[len("#/$defs/"):]], **{k: v for k, v in schema.items() if k != "$ref"})


def validate(root, schema, value, where, problems):
    schema = resolve(root, schema)
    unknown = set(schema) - KNOWN
    if unknown:
        problems.append(f"{where}: the schema uses keywords this checker does not know: {sorted(unknown)}")
    types = schema.get("type")
    if types is not None:
        types = [types] if isinstance(types, str) else types
        if not any(TYPES[t](value) for t in types):
            problems.append(f"{where}: {json.dumps(value)[:60]} is not of type {'/'.join(types)}")
            return
    if "enum" in schema and value not in schema["enum"]:
        problems.append(f"{where}: {json.dumps(value)} is not one of {schema['enum']}")
    if TYPES["number"](value):
        if "minimum" in schema and value < schema["minimum"]:
            problems.append(f"{where}: {value} < minimum {schema['minimum']}")
        if "maximum" in schema and value > schema["maximum"]:
            problems.append(f"{where}: {value} > maximum {schema['maximum']}")
        if "exclusiveMinimum" in schema and value <= schema["exclusiveMinimum"]:
            problems.append(f"{where}: {value} <= exclusive minimum {schema['exclusiveMinimum']}")
    if isinstance(value, str) and "pattern" in schema and not re.search(schema["pattern"], value):
        problems.append(f"{where}: '{value}' does not match {schema['pattern']}")
    if isinstance(value, dict):
        props = schema.get("properties", {})
        for key in schema.get("required", []):
            if key not in value:
                problems.append(f"{where}: required key '{key}' is missing")
        for key, v in value.items():
            if key in props:
                validate(root, props[key], v, f"{where}.{key}", problems)
            elif schema.get("additionalProperties", True) is False:
                problems.append(f"{where}: key '{key}' is not in the schema")
    if isinstance(value, list):
        if "maxItems" in schema and len(value) > schema["maxItems"]:
            problems.append(f"{where}: {len(value)} items > maxItems {schema['maxItems']}")
        for i, item in enumerate(value):
            if "items" in schema:
                validate(root, schema["items"], item, f"{where}[{i}]", problems)


def script_keys(path):
    """The metrics keys a script reads: m["k"], m.get("k") and read_json(..., [keys])."""
    text = open(path, encoding="utf-8").read()
    keys = set(re.findall(r"\bm\[\s*['\"]([A-Za-z0-9_]+)['\"]\s*\]", text))
    keys |= set(re.findall(r"\bm\.get\(\s*['\"]([A-Za-z0-9_]+)['\"]", text))
    for group in re.findall(r"metrics\.json['\"]\)\s*,\s*\[([^\]]*)\]", text):
        keys |= set(re.findall(r"['\"]([A-Za-z0-9_]+)['\"]", group))
    return keys


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    schema = json.load(open(argv[1], encoding="utf-8"))
    problems, scripts, files = [], [], []
    args = argv[2:]
    while args:
        a = args.pop(0)
        if a == "--script":
            scripts.append(args.pop(0))
        else:
            files.append(a)
    props = schema["properties"]
    if set(schema["required"]) != set(props):
        problems.append("schema: 'required' and 'properties' list different keys")
    for s in scripts:
        keys = script_keys(s)
        if not keys:
            problems.append(f"{s}: found no metrics key it reads (has the way it reads them changed?)")
        for k in sorted(keys - set(props)):
            problems.append(f"{s}: reads metrics key '{k}', which docs/metrics.schema.json does not define")
    for f in files:
        try:
            value = json.load(open(f, encoding="utf-8"))
        except (OSError, ValueError) as e:
            problems.append(f"{f}: cannot be read as JSON: {e}")
            continue
        validate(schema, schema, value, f, problems)
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

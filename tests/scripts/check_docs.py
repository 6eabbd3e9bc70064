#!/usr/bin/env python3
"""Checks that the documentation stays true to the code.

1. Every relative link in README.md, CHANGELOG.md, docs/**/*.md and configs/**/*.md resolves: the
   file or folder exists and, for a `#anchor`, the target holds a heading with that GitHub slug.
2. Every key the config loaders accept (src/config/*.cpp, read through YamlMap) and every
   ExplorationRRG parameter (declareParam in planners/src/*.cpp) has a row in
   docs/configuration.md, in the section of the file format that loader reads.
3. With --graphgain: `graphgain explore --config <tmp> --print-config` on a config that names only
   a world prints the default exploration config, and every leaf key of it has a row in
   docs/configuration.md showing that default.

Python's standard library only (the test machines have no PyYAML), so the printed YAML is read by
the small indentation parser below, which understands exactly the subset --print-config writes.
Exit 0 when every check passes, 1 with one line per problem otherwise.
"""

import argparse
import math
import os
import re
import subprocess
import sys
import tempfile
import unicodedata

# The loaders and the section of docs/configuration.md that documents the files each reads. A
# loader that is not listed here fails the check, so that a new file format gets its table.
LOADER_SECTIONS = {
    "explore_loader.cpp": "Exploration configs",
    "planner_loader.cpp": "Exploration configs",
    "world_loader.cpp": "World files",
    "campaign_loader.cpp": "Campaigns",
    "planner_bench_loader.cpp": "Planner benchmarks",
}
# Sources in src/config/ that read no keys of their own: the strict reader itself, and the
# printer of `explore --print-config`, whose output the defaults check (3.) compares instead.
NO_KEYS = {"yaml_reader.cpp", "explore_printer.cpp"}
# The fewest distinct keys each extraction must find. A refactor that breaks the patterns below
# would otherwise find nothing and pass vacuously; these floors sit well below today's counts.
MIN_KEYS = {
    "explore_loader.cpp": 50,
    "planner_loader.cpp": 20,
    "world_loader.cpp": 30,
    "campaign_loader.cpp": 8,
    "planner_bench_loader.cpp": 25,
    "declareParam": 10,
    "print-config": 80,
}
# The top-level sections --print-config must print.
PRINT_CONFIG_TOP = ["world", "seed", "shadow_gain", "robot", "sensor", "map", "loop", "planner",
                    "gain", "hull"]

# YamlMap's getters (src/config/yaml_reader.h) take the key as their first argument.
READER_CALL = re.compile(
    r"\.\s*(?:number|boolean|string|whole|wholes|numbers|strings|vec2|vec3|vec3s|map|forEach|has|"
    r"fail)\s*\(\s*(\"(?:[^\"\\]|\\.)*\"|k[A-Z]\w*)")
# Helpers that take the YamlMap first and the key second: integer(m, "key", ...),
# wholeNumber(top, "seed", ...), section(top, "robot", ...), plannerWindowHalf(p, kWindowHalfX...).
HELPER_CALL = re.compile(r"\b[A-Za-z_]\w*\s*\(\s*[a-z]\w*\s*,\s*(\"(?:[^\"\\]|\\.)*\"|k[A-Z]\w*)")
DECLARE_PARAM = re.compile(r"declareParam\s*<[^>]*>\s*\(\s*\"([^\"]+)\"")
CONSTANT = re.compile(r"constexpr\s+char\s+(k[A-Z]\w*)\s*\[\s*\]\s*=\s*\"([^\"]*)\"")
KEY_NAME = re.compile(r"^[a-z_][a-z0-9_]*$")
LINK = re.compile(r"(?<!!)\[(?:[^\]\[]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
IMAGE = re.compile(r"!\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")


def strip_comments(code):
    """C++ source without comments, so that a key named in a comment does not count."""
    code = re.sub(r"/\*.*?\*/", " ", code, flags=re.S)
    return re.sub(r"//[^\n]*", " ", code)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def markdown_files(root):
    files = [os.path.join(root, name) for name in ("README.md", "CHANGELOG.md")]
    for top in ("docs", "configs"):
        for folder, _, names in os.walk(os.path.join(root, top)):
            files += [os.path.join(folder, n) for n in sorted(names) if n.endswith(".md")]
    return [f for f in files if os.path.isfile(f)]


def prose_lines(text):
    """The lines of a Markdown text outside fenced code blocks, with their numbers."""
    fence = None
    for number, line in enumerate(text.split("\n"), 1):
        stripped = line.lstrip()
        if fence is None and (stripped.startswith("```") or stripped.startswith("~~~")):
            fence = stripped[:3]
            continue
        if fence is not None:
            if stripped.startswith(fence):
                fence = None
            continue
        yield number, line


def github_slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"`([^`]*)`", r"\1", heading)
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)  # a link keeps its text
    text = re.sub(r"<[^>]+>", "", text)
    out = []
    for ch in text.lower():
        if ch in " -_" or ch.isalnum() or unicodedata.category(ch).startswith("M"):
            out.append("-" if ch == " " else ch)
    return "".join(out)


def anchors(path, cache):
    if path not in cache:
        seen = {}
        slugs = set()
        for _, line in prose_lines(read(path)):
            m = HEADING.match(line)
            if not m:
                continue
            slug = github_slug(m.group(2))
            n = seen.get(slug, 0)
            seen[slug] = n + 1
            slugs.add(slug if n == 0 else "%s-%d" % (slug, n))
        cache[path] = slugs
    return cache[path]


def check_links(root):
    problems = []
    cache = {}
    files = markdown_files(root)
    if len(files) < 5:
        problems.append("links: found only %d Markdown files below %s; is --root right?"
                        % (len(files), root))
    for path in files:
        rel = os.path.relpath(path, root)
        for number, line in prose_lines(read(path)):
            line = re.sub(r"`[^`]*`", "", line)  # code spans hold no links
            for target in LINK.findall(line) + IMAGE.findall(line):
                if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) or target.startswith("//"):
                    continue  # an absolute URL (http:, mailto:) is not checked offline
                file_part, _, anchor = target.partition("#")
                dest = path if not file_part else os.path.normpath(
                    os.path.join(os.path.dirname(path), file_part))
                where = "%s:%d: link '%s'" % (rel, number, target)
                if not os.path.exists(dest):
                    problems.append("%s: %s does not exist" % (where, os.path.relpath(dest, root)))
                    continue
                if anchor:
                    if not dest.endswith(".md") or os.path.isdir(dest):
                        problems.append("%s: an anchor into a file that is not Markdown" % where)
                    elif anchor not in anchors(dest, cache):
                        problems.append("%s: %s has no heading with the anchor '#%s'"
                                        % (where, os.path.relpath(dest, root), anchor))
    return problems


def constants(root):
    """Named key constants (constexpr char kX[] = "...") of the headers and sources."""
    found = {}
    for top in ("include", "src", "planners"):
        for folder, _, names in os.walk(os.path.join(root, top)):
            for n in names:
                if n.endswith((".h", ".cpp")):
                    for name, value in CONSTANT.findall(read(os.path.join(folder, n))):
                        found[name] = value
    return found


def loader_keys(path, consts):
    """The keys a loader source reads: YamlMap getter and helper calls, constants resolved."""
    code = strip_comments(read(path))
    keys, unresolved = set(), set()
    for token in READER_CALL.findall(code) + HELPER_CALL.findall(code):
        if token.startswith('"'):
            value = token[1:-1]
        elif token in consts:
            value = consts[token]
        else:
            unresolved.add(token)
            continue
        if KEY_NAME.match(value):
            keys.add(value)
    return keys, unresolved


def doc_sections(text):
    """docs/configuration.md's level-2 sections: title -> the key column of their tables."""
    sections, current = {}, None
    for _, line in prose_lines(text):
        m = HEADING.match(line)
        if m and len(m.group(1)) == 2:
            current = sections.setdefault(m.group(2).strip(), {})
            continue
        if current is None or not line.startswith("|"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        key = re.fullmatch(r"`([^`]+)`", cells[0]) if cells else None
        if key:
            current[key.group(1)] = cells
    return sections


def key_parts(dotted):
    return [p.replace("[]", "") for p in dotted.split(".")]


def check_keys(root, doc):
    problems = []
    sections = doc_sections(doc)
    consts = constants(root)
    config_dir = os.path.join(root, "src", "config")
    for name in sorted(os.listdir(config_dir)):
        if not name.endswith(".cpp") or name in NO_KEYS:
            continue
        if name not in LOADER_SECTIONS:
            problems.append("keys: src/config/%s is a loader this check does not know; add it to "
                            "LOADER_SECTIONS in tests/scripts/check_docs.py and document its "
                            "keys in docs/configuration.md" % name)
            continue
        keys, unresolved = loader_keys(os.path.join(config_dir, name), consts)
        for token in sorted(unresolved):
            problems.append("keys: src/config/%s names the key constant %s, which no "
                            "'constexpr char %s[] = \"...\"' defines" % (name, token, token))
        if len(keys) < MIN_KEYS[name]:
            problems.append("keys: found only %d keys in src/config/%s (at least %d expected): "
                            "the extraction in tests/scripts/check_docs.py no longer matches the "
                            "loader's calls" % (len(keys), name, MIN_KEYS[name]))
        title = LOADER_SECTIONS[name]
        if title not in sections:
            problems.append("keys: docs/configuration.md has no section '## %s'" % title)
            continue
        parts = {p for k in sections[title] for p in key_parts(k)}
        for key in sorted(keys - parts):
            problems.append("keys: '%s' (read by src/config/%s) has no row in "
                            "docs/configuration.md, section '%s'" % (key, name, title))
    params = set()
    planner_src = os.path.join(root, "planners", "src")
    for name in sorted(os.listdir(planner_src)):
        if name.endswith(".cpp"):
            params |= set(DECLARE_PARAM.findall(strip_comments(read(os.path.join(planner_src, name)))))
    if len(params) < MIN_KEYS["declareParam"]:
        problems.append("keys: found only %d declareParam names in planners/src (at least %d "
                        "expected)" % (len(params), MIN_KEYS["declareParam"]))
    explore = sections.get(LOADER_SECTIONS["explore_loader.cpp"], {})
    for p in sorted(params):
        if "planner." + p not in explore:
            problems.append("keys: ExplorationRRG's parameter '%s' has no row `planner.%s` in "
                            "docs/configuration.md" % (p, p))
    return problems


def parse_scalar(text):
    text = text.strip()
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "'\"":
        return text[1:-1]
    if text.startswith("[") and text.endswith("]"):
        inner = text[1:-1].strip()
        return [parse_scalar(t) for t in inner.split(",")] if inner else []
    return text


def parse_yaml(text):
    """Nested block mappings of scalars and flow lists, as --print-config writes them."""
    root = {}
    stack = [(-1, root)]
    for number, raw in enumerate(text.split("\n"), 1):
        line = raw.split(" #")[0].rstrip() if not raw.lstrip().startswith("#") else ""
        if not line.strip() or line.strip() in ("---", "..."):
            continue
        indent = len(line) - len(line.lstrip(" "))
        m = re.match(r"^\s*([^:\s][^:]*?)\s*:(?:\s+(.*))?$", line)
        if not m:
            raise ValueError("line %d: not 'key: value': %r" % (number, raw))
        while indent <= stack[-1][0]:
            stack.pop()
        parent = stack[-1][1]
        key, value = m.group(1).strip().strip("'\""), m.group(2)
        if value is None or value.strip() == "":
            parent[key] = {}
            stack.append((indent, parent[key]))
        else:
            parent[key] = parse_scalar(value)
    return root


def leaves(tree, prefix=""):
    for key, value in tree.items():
        dotted = prefix + key
        if isinstance(value, dict) and value:
            yield from leaves(value, dotted + ".")
        else:
            yield dotted, value


def as_number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def same_value(printed, documented):
    if isinstance(printed, list):
        doc = parse_scalar(documented)
        return isinstance(doc, list) and len(doc) == len(printed) and all(
            same_value(p, str(d)) for p, d in zip(printed, doc))
    if isinstance(printed, dict):  # an empty mapping
        return documented in ("{}", "none")
    a, b = as_number(printed), as_number(documented)
    if a is not None and b is not None:
        return a == b or abs(a - b) <= 1e-12 * max(abs(a), abs(b))
    return str(printed).strip() == documented.strip()


def check_defaults(root, doc, graphgain):
    world = os.path.join(root, "configs", "worlds", "railing_room.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        config = os.path.join(tmp, "defaults.yaml")
        with open(config, "w", encoding="utf-8") as f:
            f.write("world: %s\n" % world)
        cmd = [graphgain, "explore", "--config", config, "--print-config"]
        try:
            run = subprocess.run(cmd, capture_output=True, text=True, timeout=120, cwd=tmp)
        except (OSError, subprocess.TimeoutExpired) as e:
            return ["defaults: '%s' failed: %s" % (" ".join(cmd), e)]
    if run.returncode != 0:
        return ["defaults: '%s' exited %d (does explore support --print-config?): %s"
                % (" ".join(cmd), run.returncode, (run.stderr or run.stdout).strip()[:400])]
    try:
        printed = parse_yaml(run.stdout)
    except ValueError as e:
        return ["defaults: --print-config's output is not the nested YAML expected: %s" % e]
    problems = ["defaults: --print-config printed no top-level '%s'" % k
                for k in PRINT_CONFIG_TOP if k not in printed]
    flat = list(leaves(printed))
    if len(flat) < MIN_KEYS["print-config"]:
        problems.append("defaults: --print-config printed only %d keys (at least %d expected)"
                        % (len(flat), MIN_KEYS["print-config"]))
    rows = doc_sections(doc).get(LOADER_SECTIONS["explore_loader.cpp"], {})
    printed_keys = {k for k, _ in flat}
    for key in sorted(rows):
        # Every documented key but the optional start override must be printed: --print-config
        # promises the effective config with every key.
        if key.split(".")[0] != "start" and key not in printed_keys:
            problems.append("defaults: `%s` is documented in docs/configuration.md but "
                            "--print-config does not print it" % key)
    for key, value in flat:
        if key == "world":
            continue  # the path given, not a default
        if key not in rows:
            problems.append("defaults: `%s` (printed by --print-config) has no row in "
                            "docs/configuration.md, section '%s'"
                            % (key, LOADER_SECTIONS["explore_loader.cpp"]))
            continue
        documented = rows[key][1] if len(rows[key]) > 1 else ""
        documented = documented.replace("`", "")
        if not same_value(value, documented):
            problems.append("defaults: `%s` defaults to %s (--print-config) but "
                            "docs/configuration.md says %s" % (key, value, documented))
    return problems


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "..")),
                        help="the source tree (default: two folders above this script)")
    parser.add_argument("--graphgain", help="the graphgain executable; without it the "
                        "defaults are not checked (a build without GG_BUILD_TOOLS)")
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    doc_path = os.path.join(root, "docs", "configuration.md")
    problems = check_links(root)
    if not os.path.isfile(doc_path):
        problems.append("keys: docs/configuration.md does not exist")
    else:
        doc = read(doc_path)
        problems += check_keys(root, doc)
        if args.graphgain:
            problems += check_defaults(root, doc, os.path.abspath(args.graphgain))
        else:
            print("check_docs: no --graphgain given, the defaults were not checked")
    for p in problems:
        print("check_docs: " + p)
    if problems:
        print("check_docs: %d problem(s); see docs/configuration.md and the links named above"
              % len(problems))
        return 1
    print("check_docs: links, config keys%s are documented" %
          (" and defaults" if args.graphgain else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())

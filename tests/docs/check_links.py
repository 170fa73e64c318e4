#!/usr/bin/python3
"""The documentation's links, and what no file of the repository may mention.

  check_links.py SOURCE_DIR      check the repository
  check_links.py --self-test     check the checker on made-up trees

Every relative link (and image) of README.md and docs/*.md must name a file
or folder of the repository, and a `#anchor` must be a heading of the target
page as GitHub makes its ids (below) or an explicit id; links in code are not
links. No file may mention the internal notes users do not have.
"""

import os
import pathlib
import re
import subprocess
import sys
import tempfile
import unicodedata
import urllib.parse

# Spelled in pieces, so that this file does not mention them itself.
FORBIDDEN = ["../" + "shared", "/work/" + "shared", "METHOD" + ".md", "DESIGN" + ".md", "STYLE" + ".md"]

FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
INLINE_LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*(<[^>]*>|[^\s()]*(?:\([^\s()]*\)[^\s()]*)*)"
                         r"(?:\s+(?:\"[^\"]*\"|'[^']*'))?\s*\)")
REFERENCE_DEFINITION = re.compile(r"^ {0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)")
HTML_LINK = re.compile(r"<(?:a|img)\b[^>]*?\b(?:href|src)\s*=\s*\"([^\"]*)\"", re.I)
HTML_ID = re.compile(r"<[a-z]+\b[^>]*?\b(?:id|name)\s*=\s*\"([^\"]*)\"", re.I)
ATX_HEADING = re.compile(r"^ {0,3}(#{1,6})(?:[ \t]+(.*?))?(?:[ \t]+#+)?[ \t]*$")
SETEXT_UNDERLINE = re.compile(r"^ {0,3}(=+|-+)[ \t]*$")
CODE_SPAN = re.compile(r"(`+)(.+?)\1", re.S)


def prose_lines(text):
    """The lines outside fenced code blocks, numbered from 1."""
    fence = None
    for number, line in enumerate(text.splitlines(), 1):
        m = FENCE.match(line)
        if fence is None and m:
            fence = m.group(1)
        elif fence is not None and m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence):
            fence = None
        elif fence is None:
            yield number, line


def heading_text(raw):
    """What GitHub shows of a heading's markdown: code without its backticks,
    links and images by their text, no emphasis marks or HTML tags."""
    text = CODE_SPAN.sub(lambda m: m.group(2).strip(), raw)
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = re.sub(r"<[^>]+>", "", text)
    text = re.sub(r"\*+", "", text)
    return re.sub(r"(?<![0-9A-Za-z])_+|_+(?![0-9A-Za-z])", "", text)


def github_slug(text):
    """GitHub's heading id: lower case; letters, digits, marks, '_', '-' and
    spaces kept, every other character dropped; each space a '-'."""
    kept = []
    for ch in text.strip().lower():
        category = unicodedata.category(ch)
        if ch in " -_" or category[0] in "LNM" or category == "Pc":
            kept.append(ch)
    return "".join(kept).replace(" ", "-")


def anchors(text):
    """The ids of a page: its headings' slugs (a repeated one gets -1, -2, ...)
    and explicit HTML ids."""
    ids, seen = set(), {}
    previous = None
    for _, line in prose_lines(text):
        title = None
        m = ATX_HEADING.match(line)
        if m:
            title = m.group(2) or ""
        elif SETEXT_UNDERLINE.match(line) and previous and previous.strip() and \
                not re.match(r"^ {0,3}([-*+>|]|\d+[.)])", previous):
            title = previous.strip()
        if title is not None:
            slug = github_slug(heading_text(title))
            count = seen.get(slug, 0)
            seen[slug] = count + 1
            ids.add(slug if count == 0 else f"{slug}-{count}")
        ids.update(HTML_ID.findall(line))
        previous = None if m else line
    return ids


def links(text):
    """(line, target) of every link of a page outside code."""
    for number, line in prose_lines(text):
        line = CODE_SPAN.sub("", line)
        for m in INLINE_LINK.finditer(line):
            yield number, m.group(1).strip("<>")
        m = REFERENCE_DEFINITION.match(line)
        if m:
            yield number, m.group(1).strip("<>")
        for target in HTML_LINK.findall(line):
            yield number, target


def check_page(root, page, errors):
    text = page.read_text(encoding="utf-8")
    for number, target in links(text):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) or target.startswith("//"):
            continue  # a URL: not checked offline
        where = f"{page.relative_to(root)}:{number}: link '{target}'"
        path_part, _, anchor = target.partition("#")
        path_part = urllib.parse.unquote(path_part)
        if path_part.startswith("/"):
            errors.append(f"{where}: an absolute path; write it relative to the page")
            continue
        resolved = (page.parent / path_part).resolve() if path_part else page.resolve()
        if root.resolve() not in resolved.parents and resolved != root.resolve():
            errors.append(f"{where}: leaves the repository")
            continue
        relative = resolved.relative_to(root.resolve()).as_posix()
        if not resolved.exists():
            errors.append(f"{where}: no file {relative}")
            continue
        if not anchor:
            continue
        if resolved.suffix == ".md":
            if urllib.parse.unquote(anchor) not in anchors(resolved.read_text(encoding="utf-8")):
                errors.append(f"{where}: {relative} has no heading '#{anchor}'")
        elif not re.fullmatch(r"L\d+(-L\d+)?", anchor):
            errors.append(f"{where}: '#{anchor}' in a file that is not a page (only #L12 or #L12-L20 work there)")


def repository_files(root):
    """The files of the repository: git's list (tracked and new, not ignored) in
    a clone, else every file outside build folders."""
    if (root / ".git").exists():
        out = subprocess.run(["git", "-C", str(root), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                             capture_output=True, check=True).stdout
        return [root / p for p in out.decode().split("\0") if p and (root / p).is_file()]
    files = []
    for folder, subfolders, names in os.walk(root):
        subfolders[:] = [d for d in subfolders if d != ".git" and not d.startswith("build")]
        files += [pathlib.Path(folder) / n for n in names]
    return files


def check_mentions(root, errors):
    for path in repository_files(root):
        data = path.read_bytes()
        if b"\0" in data:
            continue  # binary
        text = data.decode("utf-8", errors="replace")
        for word in FORBIDDEN:
            if word in text:
                line = text[: text.index(word)].count("\n") + 1
                errors.append(f"{path.relative_to(root)}:{line}: mentions '{word}', which users do not have")


def check(root):
    root = pathlib.Path(root)
    errors = []
    pages = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    for page in pages:
        if page.exists():
            check_page(root, page, errors)
    check_mentions(root, errors)
    return pages, errors


def self_test():
    """The checker passes a good tree and catches each kind of fault."""
    good = {
        "README.md": "# Tool\n\n[guide](docs/guide.md), [its floor](docs/guide.md#the-statistical-floor), "
                     "![figure](docs/figures/a.png), [folder](docs/), [web](https://example.org/x.md)\n\n"
                     "```sh\n[not a link](missing.md)\n```\n\n`[not a link either](missing.md)`\n\n"
                     "[ref]: docs/guide.md#two-robots-1\n",
        "docs/guide.md": "# Guide\n\n## The statistical floor\n\n## `--robot` and URDF_files: *a* [b](c.md)\n\n"
                         "## Calibration I (uniform 0.1 mm, ±1 mrad)\n\n## Two robots\n\n## Two robots\n\n"
                         "Setext heading\n--------------\n\n<a id=\"custom\"></a>\n\n"
                         "[self](#calibration-i-uniform-01-mm-1-mrad), [code](#--robot-and-urdf_files-a-b), "
                         "[setext](#setext-heading), [custom](#custom), [line](../src/a.cpp#L3-L5)\n",
        "docs/c.md": "# C\n",
        "docs/figures/a.png": "",
        "src/a.cpp": "int main() {}\n",
    }
    faults = {
        "a missing file": ("docs/guide.md", "[x](gone.md)\n"),
        "a missing anchor": ("docs/guide.md", "[x](#the-statistical-flor)\n"),
        "a duplicate heading's anchor that does not exist": ("docs/guide.md", "[x](#two-robots-2)\n"),
        "an anchor in another page": ("README.md", "[x](docs/guide.md#guide-1)\n"),
        "a link out of the repository": ("README.md", "[x](../outside.md)\n"),
        "an anchor in a source file": ("README.md", "[x](src/a.cpp#main)\n"),
        "a forbidden mention": ("src/a.cpp", "// see " + FORBIDDEN[2] + "\n"),
        "a missing image": ("README.md", "![x](docs/figures/b.png)\n"),
    }
    failed = []
    with tempfile.TemporaryDirectory() as tmp:
        def tree(extra=None):
            root = pathlib.Path(tempfile.mkdtemp(dir=tmp))
            files = dict(good)
            if extra:
                files[extra[0]] = files.get(extra[0], "") + extra[1]
            for name, content in files.items():
                (root / name).parent.mkdir(parents=True, exist_ok=True)
                (root / name).write_text(content, encoding="utf-8")
            return check(root)[1]

        errors = tree()
        if errors:
            failed.append(f"the good tree fails: {errors}")
        for what, fault in faults.items():
            errors = tree(fault)
            if len(errors) != 1:
                failed.append(f"{what}: expected one error, got {errors}")
            else:
                print(f"caught {what}: {errors[0]}")
    expected_slugs = {
        "The statistical floor": "the-statistical-floor",
        "`--robot` and URDF": "--robot-and-urdf",
        "Calibration I (uniform 0.1 mm)": "calibration-i-uniform-01-mm",
        "pose: a measured frame": "pose-a-measured-frame",
        "What's in `result.json`?": "whats-in-resultjson",
        "Planning, compensation and export": "planning-compensation-and-export",
        "A - B": "a---b",
        "Émile's café": "émiles-café",
    }
    for title, slug in expected_slugs.items():
        if github_slug(heading_text(title)) != slug:
            failed.append(f"slug of '{title}': {github_slug(heading_text(title))}, GitHub's is {slug}")
    for f in failed:
        print("FAIL:", f)
    return 1 if failed else 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    pages, errors = check(pathlib.Path(sys.argv[1]))
    for e in errors:
        print(e)
    print(f"{len(pages)} pages, {len(errors)} errors")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())

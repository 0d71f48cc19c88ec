#!/usr/bin/env python3
"""Lists every function in common/ and services/ (the .cpp and .hpp files git tracks) longer than a limit.

A function starts at a line at column 0 that begins a definition (its signature may run over several
lines, a `template <...>` line included) and ends at the `}` that closes its body (at column 0 in this
code's style). Namespaces, classes, structs, unions, enums, variables (a lambda assigned to one
included) and declarations are not functions. The length counts both ends: the first line of the
signature and the line of the closing brace.

  scripts/check-function-length.py [--limit 120] [--root DIR] [PATH ...]

Prints `path:line: name, N lines` per function over the limit, longest first, and exits 1 if there is
one, 0 otherwise (2 on a usage error). PATHs (files, relative to the root) replace the git listing.
"""
import argparse
import re
import subprocess
import sys
from pathlib import Path

DIRECTORIES = ("common", "services")
SUFFIXES = (".cpp", ".hpp")
NOT_FUNCTIONS = re.compile(r"^(?:(?:inline|export)\s+)*(?:namespace|class|struct|union|enum)\b")
# What a line at column 0 opens whose content is read line by line: a namespace, an extern "C" block
# (its string is blanked by then).
OPENS_SCOPE = re.compile(r"^(?:inline\s+)?namespace\b|^extern\s*\{")
RAW_STRING_PREFIX = re.compile(r"(?:^|[^\w])(?:u8|u|U|L)?$")


def blank_literals(text):
    """The text with comments, string and character literals replaced by spaces (newlines kept), so
    that the braces and parentheses left are the code's."""
    out = list(text)
    i, n = 0, len(text)

    def blank(start, end):
        for j in range(start, end):
            if out[j] != "\n":
                out[j] = " "

    while i < n:
        c = text[i]
        if text.startswith("//", i):
            end = text.find("\n", i)
            end = n if end < 0 else end
            blank(i, end)
            i = end
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            blank(i, end)
            i = end
        elif text.startswith('R"', i) and RAW_STRING_PREFIX.search(text[max(0, i - 3):i]):
            m = re.match(r'R"([^ ()\\\t\n]{0,16})\(', text[i:i + 20])
            if not m:
                i += 1
                continue
            close = ")" + m.group(1) + '"'
            end = text.find(close, i + m.end())
            end = n if end < 0 else end + len(close)
            blank(i + 1, end)
            i = end
        elif c == '"' or (c == "'" and not digit_separator(text, i)):
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            end = min(j + 1, n)
            blank(i, end)
            i = end
        else:
            i += 1
    return "".join(out)


def digit_separator(text, i):
    """Whether the quote at i separates digits (1'000'000): the token it is in starts with a digit."""
    j = i
    while j > 0 and (text[j - 1].isalnum() or text[j - 1] in "_'."):
        j -= 1
    return j < i and text[j].isdigit()


def strip_template_heads(header):
    """The header without its leading `template <...>` clauses."""
    while True:
        m = re.match(r"\s*template\s*<", header)
        if not m:
            return header
        depth, i = 1, m.end()
        while i < len(header) and depth:
            depth += {"<": 1, ">": -1}.get(header[i], 0)
            i += 1
        header = header[i:]


def is_function(header):
    """Whether a header (the code from a definition's first line to its first top-level `{`) is a
    function's: a parameter list, and no `=` of a variable before it."""
    header = strip_template_heads(header)
    if NOT_FUNCTIONS.match(header.lstrip()):
        return False
    paren = header.find("(")
    if paren < 0:
        return False
    before = header[:paren]
    return "operator" in before or "=" not in before


def function_name(header):
    header = strip_template_heads(header)
    m = re.search(r"((?:[A-Za-z_]\w*\s*::\s*)*(?:operator\s*\(\s*\)|operator\s*[^\s(]+|~?[A-Za-z_]\w*))\s*\(", header)
    return re.sub(r"\s+", "", m.group(1)) if m else header.strip().split("\n")[0][:40]


AFTER_PARAMETERS = re.compile(r"\)\s*(?:noexcept\s*)?$")  # `:` here opens a constructor's initialiser list
AFTER_NAME = re.compile(r"[\w>]\s*$")  # `{` here brace-initialises a member


def read_header(lines, i):
    """The header from line i on to its first `{` outside parentheses, and where that `{` is (line,
    column); None when a `;` makes it a declaration first. In a constructor's initialiser list
    (`) : a_{a}, b_(b) {`) the braces after a member's name are its initialiser, not the body."""
    header, paren, initialisers, member_braces = "", 0, False, 0
    for j in range(i, len(lines)):
        line = lines[j]
        for k, c in enumerate(line):
            if c in "([":
                paren += 1
            elif c in ")]":
                paren -= 1
            elif paren:
                pass
            elif c == ";":
                return header, None
            elif c == ":" and line[k + 1:k + 2] != ":" and AFTER_PARAMETERS.search(header):
                initialisers = True
            elif c == "{" and initialisers and (member_braces or AFTER_NAME.search(header)):
                member_braces += 1
            elif c == "}" and member_braces:
                member_braces -= 1
            elif c == "{":
                return header, (j, k)
            header += c
        header += "\n"
    return header, None


def matching_brace(lines, at):
    """The line of the `}` that closes the `{` at (line, column); the last line if none does."""
    depth = 0
    j, k = at
    for j in range(at[0], len(lines)):
        for c in lines[j][k:]:
            depth += {"{": 1, "}": -1}.get(c, 0)
            if depth == 0:
                return j
        k = 0
    return len(lines) - 1


def functions(text):
    """(first line, last line, name) of each function defined at column 0, lines counted from 1."""
    lines = blank_literals(text).split("\n")
    found = []
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("#"):  # a preprocessor line, with its continuations
            while line.endswith("\\") and i + 1 < len(lines):
                i += 1
                line = lines[i]
        if not line.strip() or line[0].isspace() or line[0] in "#}" or OPENS_SCOPE.match(line):
            i += 1  # what a namespace or an extern "C" block holds is read line by line
            continue
        header, body = read_header(lines, i)
        if body is None:  # a declaration
            while i < len(lines) and ";" not in lines[i]:
                i += 1
            i += 1
            continue
        end = matching_brace(lines, body)
        if is_function(header):
            found.append((i + 1, end + 1, function_name(header)))
        i = end + 1
    return found


def tracked_sources(root):
    """The .cpp and .hpp files of common/ and services/ that git tracks; outside a git checkout (a
    source archive), every such file there."""
    try:
        listing = subprocess.run(["git", "-C", str(root), "ls-files", "--", *DIRECTORIES], check=True,
                                 capture_output=True, text=True).stdout.splitlines()
    except (OSError, subprocess.CalledProcessError):
        print(f"{root} is not a git checkout: reading every file of {', '.join(DIRECTORIES)}", file=sys.stderr)
        listing = [p.relative_to(root).as_posix() for d in DIRECTORIES for p in sorted((root / d).rglob("*"))
                   if p.is_file()]
    return [p for p in listing if p.endswith(SUFFIXES)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--limit", type=int, default=120, help="the most lines a function may have (default 120)")
    parser.add_argument("--root", default=".", help="the source tree (default: the working directory)")
    parser.add_argument("paths", nargs="*", help="files to read instead of the git-tracked ones")
    args = parser.parse_args()
    root = Path(args.root)
    paths = args.paths or tracked_sources(root)
    long_ones = []
    for path in paths:
        text = (root / path).read_text(encoding="utf-8", errors="replace")
        for first, last, name in functions(text):
            if last - first + 1 > args.limit:
                long_ones.append((last - first + 1, path, first, name))
    for length, path, first, name in sorted(long_ones, key=lambda f: (-f[0], f[1], f[2])):
        print(f"{path}:{first}: {name}, {length} line{'s' if length > 1 else ''}")
    if long_ones:
        print(f"{len(long_ones)} function(s) over {args.limit} lines", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

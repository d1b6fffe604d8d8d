#!/usr/bin/env python3
"""Doxygen INPUT_FILTER for tebvs's public headers (docs/Doxyfile.in).

The headers use plain // comments (Google style). This filter hands doxygen
the same file with those comments as documentation: a comment block before a
declaration becomes its /// documentation, a trailing "// ..." after a member
becomes ///<, and the file's opening comment becomes its \\file text. Characters
doxygen would read as commands or HTML (\\ @ < > & #) are escaped, so the text
stays what the header says. Line numbers are kept.
"""
import re
import sys


def escape(text):
    text = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return re.sub(r"([\\@#$%])", r"\\\1", text)


def main(path):
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    out = []
    in_header = True  # the comment block before the include guard
    file_done = False
    for line in lines:
        m = re.match(r"^(\s*)//(?!/)\s?(.*)$", line)
        if m:
            indent, text = m.groups()
            if in_header and not file_done:
                # The file's own text; \file (no name: this file) on its
                # first line, to keep the line numbers.
                out.append("/// " + escape(text) + (" \\file" if not out else ""))
            else:
                out.append(indent + "/// " + escape(text))
            continue
        if in_header and line.startswith("#"):
            in_header = False
            file_done = True
        t = re.match(r"^(.*[;,])(\s*)//(?!/)\s?(.*)$", line)
        if t and '"' not in t.group(1):
            code, space, text = t.groups()
            out.append(code + space + "///< " + escape(text))
            continue
        out.append(line)
    sys.stdout.write("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1])

#!/usr/bin/env python3
"""Writes the ```cpp blocks of a Markdown file, in order, as one C++ source.

usage: extract_cpp_blocks.py DOC.md OUT.cc  (the api_doc_examples test compiles
docs/api.md's code this way; a #line directive per block points errors at the
document)."""
import re
import sys

doc, out = sys.argv[1], sys.argv[2]
text = open(doc, encoding="utf-8").read()
parts = [f"// Generated from {doc} by scripts/extract_cpp_blocks.py.\n"]
for m in re.finditer(r"^```cpp\n(.*?)^```", text, re.S | re.M):
    line = text.count("\n", 0, m.start(1)) + 1
    parts.append(f'#line {line} "{doc}"\n{m.group(1)}')
if len(parts) == 1:
    sys.exit(f"{doc}: no ```cpp block")
open(out, "w", encoding="utf-8").write("".join(parts))

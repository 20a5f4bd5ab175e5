#!/usr/bin/env python3
"""mark-public-api.py HEADER...: prefix every top-level function declaration and extern
object of squeal's public headers with SQ_API (sq_core.h), the export macro of libsqueal,
which is built with -fvisibility=hidden.  Idempotent; prints the headers it changed."""
import re
import sys

SKIP = ('typedef', '#', '/*', '*', '}', '{', 'struct', 'enum', 'union', 'SQ_API', 'static')


def mark(text):
    out, depth, in_comment, in_decl, prev = [], 0, False, False, ''
    for line in text.split('\n'):
        # the C++ guard's braces (extern "C" { ... }) do not nest declarations
        if line.startswith('extern "C"') or (line.strip() == '}' and prev.startswith('#ifdef __cplusplus')):
            out.append(line)
            prev = line
            continue
        prev = line
        s = line.strip()
        code = re.sub(r'/\*.*?\*/', '', line)
        if in_comment:
            if '*/' in line:
                in_comment = False
            out.append(line)
            continue
        if s.startswith('/*') and '*/' not in s:
            in_comment = True
            out.append(line)
            continue
        starts = (depth == 0 and not in_decl and line[:1].isalpha() and not s.startswith(SKIP)
                  and not line.startswith('extern "C"'))
        if starts and ('(' in code or code.startswith('extern ')) and not s.endswith('\\'):
            line = 'SQ_API ' + line
            in_decl = not code.rstrip().endswith(';')
        elif in_decl and code.rstrip().endswith(';'):
            in_decl = False
        depth += code.count('{') - code.count('}')
        out.append(line)
    return '\n'.join(out)


for path in sys.argv[1:]:
    with open(path) as f:
        old = f.read()
    new = mark(old)
    if new != old:
        with open(path, 'w') as f:
            f.write(new)
        print(path)

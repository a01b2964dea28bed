#!/usr/bin/env python3
"""long-functions.py [LIMIT] [DIR]: list C functions in DIR (default src/) whose body is
longer than LIMIT lines (default 120), longest first. A function is a line at column 0
that opens a body '{' at column 0 and ends at the next '}' at column 0 (the style of this
tree). Exit status 1 when any is found, so that a test can hold the limit."""
import os, re, sys
limit = int(sys.argv[1]) if len(sys.argv) > 1 else 120
root = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), '..', 'src')
found = []
for d, _, fs in os.walk(root):
    for f in fs:
        if not f.endswith('.c'):
            continue
        p = os.path.join(d, f)
        lines = open(p, encoding='utf-8', errors='replace').read().split('\n')
        start = name = None
        for i, l in enumerate(lines):
            if l == '{' and start is None:
                # the name: the last identifier before '(' in the lines above
                j = i - 1
                head = ''
                while j >= 0 and lines[j] and not lines[j].startswith(('}', '#', '/*', ' *')):
                    head = lines[j] + ' ' + head
                    if re.match(r'^[A-Za-z_]', lines[j]):
                        break
                    j -= 1
                m = re.search(r'([A-Za-z_][A-Za-z_0-9]*)\s*\(', head)
                if m and '=' not in head.split('(')[0]:
                    start, name = i, m.group(1)
            elif l.startswith('}') and start is not None:
                n = i - start - 1
                if n > limit:
                    found.append((n, os.path.relpath(p, root), start + 1, name))
                start = None
for n, p, line, name in sorted(found, reverse=True):
    print(f'{n:5d} {p}:{line} {name}')
sys.exit(1 if found else 0)

#!/usr/bin/env python3
"""Checks every relative link of the manual: README.md, docs/*.md and protocols/README.md.

A link [text](path#anchor) must name a file that exists (relative to the page), and its
anchor, if any, a heading of that file, slugged as GitHub slugs headings (lowercase; every
character but letters, digits, spaces, '-' and '_' dropped; spaces to '-'; a repeated heading
gets -1, -2, ...). Links inside code fences and to http(s)/mailto are not checked.

Usage: check_links.py SOURCE_DIR        exit 0 if every link resolves, 1 with one line each
       check_links.py --self-test       the checker finds a known broken file and anchor
"""
import os
import re
import sys
import tempfile

LINK = re.compile(r'!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+"[^"]*")?\)')
HEADING = re.compile(r'^(#{1,6})\s+(.*?)\s*#*\s*$')


def outside_fences(text):
    fence = False
    for number, line in enumerate(text.split('\n'), 1):
        if line.lstrip().startswith('```'):
            fence = not fence
            continue
        if not fence:
            yield number, line


def slug(heading):
    s = heading.strip().lower()
    s = re.sub(r'[^\w\- ]', '', s)  # \w keeps letters, digits and '_'
    return s.replace(' ', '-')


def anchors(path, cache={}):
    if path not in cache:
        seen = {}
        found = set()
        with open(path, encoding='utf-8') as f:
            for _, line in outside_fences(f.read()):
                m = HEADING.match(line)
                if not m:
                    continue
                base = slug(m.group(2))
                n = seen.get(base, 0)
                seen[base] = n + 1
                found.add(base if n == 0 else f'{base}-{n}')
        cache[path] = found
    return cache[path]


def pages(root):
    out = [os.path.join(root, 'README.md'), os.path.join(root, 'protocols', 'README.md')]
    docs = os.path.join(root, 'docs')
    if os.path.isdir(docs):
        out += sorted(os.path.join(docs, f) for f in os.listdir(docs) if f.endswith('.md'))
    return [p for p in out if os.path.exists(p)]


def check(root):
    problems = []
    for page in pages(root):
        with open(page, encoding='utf-8') as f:
            text = f.read()
        for number, line in outside_fences(text):
            # inline code spans may hold bracket syntax that is not a link
            line = re.sub(r'`[^`]*`', lambda m: ' ' * len(m.group(0)), line)
            for m in LINK.finditer(line):
                target = m.group(1)
                if re.match(r'^[a-z]+:', target):
                    continue
                path, _, anchor = target.partition('#')
                dest = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
                where = f'{os.path.relpath(page, root)}:{number}'
                if not os.path.exists(dest):
                    problems.append(f'{where}: link to {target}: no file {os.path.relpath(dest, root)}')
                elif anchor and dest.endswith('.md') and anchor not in anchors(dest):
                    problems.append(f'{where}: link to {target}: no heading #{anchor} in '
                                    f'{os.path.relpath(dest, root)}')
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, 'docs'))
        with open(os.path.join(root, 'README.md'), 'w') as f:
            f.write('# T\n\n## A `b` (c): d\n\n[ok](#a-b-c-d) [ok](docs/p.md#x-1) [bad](docs/q.md) '
                    '[bad](docs/p.md#y)\n```\n[fenced](nowhere.md)\n```\n')
        with open(os.path.join(root, 'docs', 'p.md'), 'w') as f:
            f.write('# P\n## x\n## x\n[up](../README.md) [web](https://example.org/x)\n')
        problems = check(root)
        expect = ['README.md:5: link to docs/q.md: no file docs/q.md',
                  'README.md:5: link to docs/p.md#y: no heading #y in docs/p.md']
        if problems != expect:
            print('self-test failed: got', problems, 'expected', expect)
            return 1
    print('self-test: the checker reports a missing file and a missing anchor, nothing else')
    return 0


if __name__ == '__main__':
    if len(sys.argv) == 2 and sys.argv[1] == '--self-test':
        sys.exit(self_test())
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    found = check(sys.argv[1])
    for p in found:
        print(p)
    print(f'{len(pages(sys.argv[1]))} pages checked, {len(found)} broken links')
    sys.exit(1 if found else 0)

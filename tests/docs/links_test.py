#!/usr/bin/env python3
"""links_test.py SOURCE_DIR: every relative Markdown link of the tracked .md files leads somewhere.

A link [text](PATH) or ![](PATH) must name a file or folder that exists, seen from the linking
file's folder, and a link PATH#ANCHOR (or #ANCHOR alone) into a Markdown file must name one of its
headings as GitHub spells the anchor (lower case, punctuation but '-' and '_' dropped, spaces as
'-'). Web links are left alone. Prints each broken link and exits 1 if there is one.
"""
import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, 'support'))
from tree_files import tree_files  # noqa: E402 (tests/support/tree_files.py)

LINK = re.compile(r'\]\(([^)\s]+)\)')


def anchor_of(heading):
    text = re.sub(r'[^\w\- ]', '', heading.strip().lower())
    return text.replace(' ', '-')


def headings(path):
    found, fence = set(), False
    with open(path, encoding='utf-8') as f:
        for line in f:
            if line.startswith('```'):
                fence = not fence
            elif not fence and line.startswith('#'):
                found.add(anchor_of(line.lstrip('#')))
    return found


def main():
    os.chdir(sys.argv[1])
    files = [f for f in tree_files() if f.endswith('.md')]
    files = [f for f in files if not f.startswith('tests/data/')]
    broken = checked = 0
    anchors = {}
    for doc in files:
        fence = False
        with open(doc, encoding='utf-8') as f:
            for number, line in enumerate(f, 1):
                if line.startswith('```'):
                    fence = not fence
                if fence:
                    continue
                for link in LINK.findall(line):
                    if re.match(r'[a-z]+:', link):
                        continue
                    checked += 1
                    path, _, anchor = link.partition('#')
                    target = os.path.normpath(os.path.join(os.path.dirname(doc), path)) if path else doc
                    if not os.path.exists(target):
                        print(f'FAIL: {doc}:{number}: {link}: no {target}')
                        broken += 1
                    elif anchor and target.endswith('.md'):
                        if target not in anchors:
                            anchors[target] = headings(target)
                        if anchor not in anchors[target]:
                            print(f'FAIL: {doc}:{number}: {link}: {target} has no heading #{anchor}')
                            broken += 1
    print(f'{checked} links in {len(files)} Markdown files, {broken} broken')
    return 1 if broken else 0


if __name__ == '__main__':
    sys.exit(main())

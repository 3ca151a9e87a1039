#!/usr/bin/env python3
"""Checks that every markdown link in README.md and docs/**/*.md resolves: the file exists and
its #anchor names a heading of that file (GitHub's rule: lower case, punctuation dropped, spaces
to hyphens, -1, -2 ... for repeats). Links inside code are not links. Exits 1 listing each broken
link as FILE: TARGET: why (a ctest test runs it). Usage: doc-links.py [TOP]"""
import pathlib
import re
import sys
import unicodedata

LINK = re.compile(r'!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+"[^"]*")?\)')
HEADING = re.compile(r'#{1,6}\s+(.*?)\s*#*$')


def slug(heading):
    text = heading.replace('`', '').strip().lower()
    kept = ''.join(c for c in text if c in ' -_' or unicodedata.category(c)[0] in 'LMN')
    return kept.replace(' ', '-')


def anchors(page):
    found, repeats, in_code = set(), {}, False
    for line in page.read_text(encoding='utf-8').split('\n'):
        if line.startswith('```'):
            in_code = not in_code
            continue
        heading = None if in_code else HEADING.match(line)
        if heading:
            base = slug(heading.group(1))
            n = repeats.get(base, 0)
            repeats[base] = n + 1
            found.add(base if n == 0 else f'{base}-{n}')
    return found


def broken_links(page):
    text = page.read_text(encoding='utf-8')
    text = re.sub(r'```.*?```', '', text, flags=re.S)
    text = re.sub(r'`[^`\n]*`', '', text)
    for target in LINK.findall(text):
        if re.match(r'[a-z][a-z0-9+.-]*:', target):  # http:, mailto: are not checked
            continue
        path, _, anchor = target.partition('#')
        dest = (page.parent / path).resolve() if path else page
        if not dest.exists():
            yield target, 'no such file'
        elif anchor and dest.suffix == '.md' and anchor not in anchors(dest):
            yield target, f'no heading #{anchor}'


def main():
    top = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else '.').resolve()
    pages = [top / 'README.md'] + sorted((top / 'docs').rglob('*.md'))
    broken = [(page, target, why) for page in pages for target, why in broken_links(page)]
    for page, target, why in broken:
        print(f'{page.relative_to(top)}: {target}: {why}', file=sys.stderr)
    print(f'{len(pages)} pages, {len(broken)} broken links')
    return 1 if broken else 0


if __name__ == '__main__':
    sys.exit(main())

#!/usr/bin/env python3
"""Re-wraps the comment paragraphs that hold a line over 100 columns (clang-format's ReflowComments
is off: it breaks a long line without joining the rest of its paragraph).

    scripts/reflow_comments.py FILE...   (then clang-format-14 -i FILE...)

A paragraph is a run of full-line comments with the same indentation and marker (/// or //); a list
item ('- ', '* ', '1. ') or a Doxygen command ('@brief ', '@param x ') starts one; its continuation
lines keep their indent (by default a list item hangs, a command does not). Blank comment lines, code (4 or more extra spaces), tables ('|'), ``` fences and marker lines
('// PROXEMICS_FAIL_EXPECT: …') end a paragraph and are never changed. Columns are characters."""
import re
import sys
import textwrap

LIMIT = 100
COMMENT = re.compile(r'^(\s*)(///|//)( ?)(.*)$')
ITEM = re.compile(r'^(\s*)([-*] |\d+[.)] |@(?:t?param(?:\[\w+\])? \w+|\w+) )')
MARKER = re.compile(r'^[A-Z][A-Z0-9_]{3,}:')


def comment(line):
    m = COMMENT.match(line)
    return (m.group(1), m.group(2), m.group(4)) if m else None


def fixed(text):
    t = text.strip()
    return (not t or t.startswith('```') or t.startswith('|') or text.startswith('    ')
            or MARKER.match(t))


def rewrap(lines):
    out, i, changed, fence = [], 0, 0, False
    while i < len(lines):
        c = comment(lines[i])
        if c is None:
            out.append(lines[i])
            i += 1
            continue
        ws, marker, text = c
        if text.strip().startswith('```'):
            fence = not fence
        if fence or fixed(text):
            out.append(lines[i])
            i += 1
            continue
        item = ITEM.match(text)
        lead = len(text) - len(text.lstrip())
        # Continuation lines keep the indent the next line has, if it is one a continuation can
        # have (the paragraph's, or up to the item's text); a list item hangs by default, a
        # Doxygen command (@brief …) does not.
        cont = lead + (len(item.group(2)) if item and not item.group(2).startswith('@') else 0)
        nxt = comment(lines[i + 1]) if i + 1 < len(lines) else None
        if item and nxt and nxt[:2] == (ws, marker) and not fixed(nxt[2]) and not ITEM.match(nxt[2]):
            indent = len(nxt[2]) - len(nxt[2].lstrip())
            if lead <= indent <= lead + len(item.group(2)):
                cont = indent
        words = [text.strip()]
        j = i + 1
        while j < len(lines):
            d = comment(lines[j])
            if d is None or d[:2] != (ws, marker) or fixed(d[2]) or ITEM.match(d[2]):
                break
            if len(d[2]) - len(d[2].lstrip()) != cont:
                break
            words.append(d[2].strip())
            j += 1
        if max(len(line) for line in lines[i:j]) <= LIMIT:
            out.extend(lines[i:j])
        else:
            body = ' '.join(words)
            head = item.group(2) if item else ''
            wrapper = textwrap.TextWrapper(
                width=LIMIT, initial_indent=f'{ws}{marker} {" " * lead}{head}',
                subsequent_indent=f'{ws}{marker} {" " * cont}', break_long_words=False,
                break_on_hyphens=False)
            out.extend(wrapper.wrap(body[len(head.strip()):].lstrip() if head else body))
            changed += 1
        i = j
    return out, changed


def main(paths):
    total = 0
    for path in paths:
        with open(path, encoding='utf-8') as f:
            lines = f.read().split('\n')
        new, changed = rewrap(lines)
        if changed:
            total += changed
            with open(path, 'w', encoding='utf-8') as f:
                f.write('\n'.join(new))
    print(f'{total} paragraphs re-wrapped', file=sys.stderr)


if __name__ == '__main__':
    main(sys.argv[1:])

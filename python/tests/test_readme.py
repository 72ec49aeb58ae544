"""The README's Python snippet runs and prints a solved path (docs stay true)."""

import contextlib
import io
import os
import re

from conftest import SOURCE_DIR


def test_readme_snippet_runs():
    with open(os.path.join(SOURCE_DIR, "README.md"), encoding="utf-8") as f:
        text = f.read()
    match = re.search(r"<!-- python-snippet[^\n]*-->\n```python\n(.*?)```", text, re.S)
    assert match, "README.md: no python-snippet block"
    code = match.group(1)
    assert len(code.strip().splitlines()) == 5
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "README.md", "exec"), {})  # pylint: disable=exec-used
    numbers = [float(x) for x in re.findall(r"-?[0-9.]+(?:e[-+]?[0-9]+)?", out.getvalue())]
    assert len(numbers) >= 4 and len(numbers) % 2 == 0, out.getvalue()
    assert numbers[:2] == [0.5, 0.5] and numbers[-2:] == [4.5, 4.5]  # start ... goal

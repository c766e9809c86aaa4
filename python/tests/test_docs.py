"""The Python snippets of README.md, python/README.md and docs/python.md's "Five lines"
run as written from the repository root."""

import os
import re

import pytest

from conftest import REPO

SNIPPETS = []
for doc in ("README.md", "python/README.md", "docs/python.md"):
    text = (REPO / doc).read_text()
    for k, block in enumerate(re.findall(r"```python\n(.*?)```", text, re.S)):
        if "faultline.Robot.load(" in block and "tcp://" not in block and "scheduler" not in block:
            SNIPPETS.append(pytest.param(block, id=f"{doc}#{k}"))


@pytest.mark.parametrize("code", SNIPPETS)
def test_snippet_runs(code, capsys, monkeypatch):
    monkeypatch.chdir(REPO)
    exec(compile(code, "<doc>", "exec"), {})
    assert capsys.readouterr().out.strip()


def test_the_snippets_were_found():
    assert len(SNIPPETS) >= 3
    assert os.path.exists(REPO / "docs/python.md")

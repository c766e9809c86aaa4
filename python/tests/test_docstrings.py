"""The `>>>` examples in faultline's docstrings, and docs/python.md's ```python blocks, run
as written.

The classes and functions of the compiled extension are collected with
`doctest.DocTestFinder` (their methods, static methods and properties included) and run
with `doctest.DocTestRunner`; a failing example fails the test. They run in a temporary
directory holding a `fixtures` link to the repository's, so the examples' relative robot
paths (`fixtures/robots/...`) work and the files they write land outside the repository.
"""

import doctest
import inspect
import os
import re

import numpy as np
import pytest

import faultline
import faultline.distributed
from conftest import REPO

# The methods the docs promise an example for (issue 28).
REQUIRED = {
    "faultline.Robot.load",
    "faultline.Robot.measure",
    "faultline.Robot.self_motion",
    "faultline.Robot.optimize",
    "faultline.Robot.map",
}


@pytest.fixture
def in_sandbox(tmp_path, monkeypatch):
    """cwd a fresh directory whose `fixtures` is the repository's."""
    os.symlink(REPO / "fixtures", tmp_path / "fixtures")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def _public():
    """(qualified name, object) of every public class and function of the package."""
    for name in faultline.__all__:
        obj = getattr(faultline, name)
        if inspect.isclass(obj) or inspect.isroutine(obj):
            yield f"faultline.{name}", obj
    for name in faultline.distributed.__all__:
        yield f"faultline.distributed.{name}", getattr(faultline.distributed, name)


def _doctests():
    finder = doctest.DocTestFinder(exclude_empty=True)
    parser = doctest.DocTestParser()
    globs = {"faultline": faultline, "np": np}
    tests = {}
    # The package's own docstring.
    for t in finder.find(faultline, "faultline", module=False, globs=globs):
        if t.name == "faultline":
            tests[t.name] = t
    for qualname, obj in _public():
        # module=False: the extension's objects have no Python module to check against.
        for t in finder.find(obj, qualname, module=False, globs=globs):
            tests[t.name] = t
        if inspect.isclass(obj):
            # Getters of a compiled class are getset descriptors, which the finder skips.
            for attr, val in vars(obj).items():
                doc = getattr(val, "__doc__", None)
                name = f"{qualname}.{attr}"
                if name not in tests and isinstance(doc, str) and ">>>" in doc and not attr.startswith("__"):
                    t = parser.get_doctest(doc, dict(globs), name, None, 0)
                    if t.examples:
                        tests[name] = t
    return [t for t in tests.values() if t.examples]


DOCTESTS = _doctests()


def test_the_required_methods_have_examples():
    names = {t.name for t in DOCTESTS}
    missing = REQUIRED - names
    assert not missing, f"no docstring example for {sorted(missing)}"


@pytest.mark.parametrize("test", DOCTESTS, ids=lambda t: t.name)
def test_docstring_examples(test, in_sandbox):
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    out = []
    result = runner.run(test, out=out.append)
    assert result.attempted > 0
    assert result.failed == 0, "".join(out)


def _python_md_blocks():
    text = (REPO / "docs/python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    # The cluster blocks need a running Dask scheduler (test_distributed.py covers them).
    return [b for b in blocks if "tcp://" not in b and "Client(" not in b]


def test_python_md_runs_in_order(in_sandbox, capsys):
    """docs/python.md's walk-through: every block, in order, in one namespace."""
    blocks = _python_md_blocks()
    assert len(blocks) >= 6
    namespace = {}
    for k, block in enumerate(blocks):
        exec(compile(block, f"docs/python.md#{k}", "exec"), namespace)
    assert capsys.readouterr().out.strip()

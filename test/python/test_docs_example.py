"""docs/python.md's example runs as written, so that the page cannot fall behind the API."""

import os
import pathlib
import re

import pytest

from conftest import run_app

DOC = pathlib.Path(os.environ.get("PCL_GRASP_SOURCE_DIR", ".")) / "docs" / "python.md"


def python_blocks():
    return re.findall(r"```python\n(.*?)```", DOC.read_text(), flags=re.S)


def test_the_page_has_an_example():
    assert python_blocks(), f"no ```python block in {DOC}"


def test_the_examples_run(tmp_path, monkeypatch, capsys):
    # The example classifies mug.ply in the current folder, as the page says to make it.
    run_app("pcl_grasp_generate", "mug", "-o", tmp_path / "mug.ply")
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "docs_python_md"}  # one after the other, as a reader runs them
    for i, code in enumerate(python_blocks()):
        exec(compile(code, f"{DOC}:block {i}", "exec"), namespace)
    printed = capsys.readouterr().out
    assert "mug" in printed

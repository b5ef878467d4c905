"""The README's Python example runs as written (with a shorter training)."""

import re

from conftest import REPO


def test_the_readme_example_runs(tmp_path, monkeypatch):
    text = (REPO / "README.md").read_text()
    example = re.search(r"## Python\n.*?```python\n(.*?)```", text, re.S).group(1)
    assert "epochs=30" in example
    monkeypatch.chdir(tmp_path)  # it saves rooms.hnt
    namespace = {}
    exec(example.replace("epochs=30", "epochs=1, pairs=4000, progress=False"), namespace)
    assert namespace["path"].exact and len(namespace["paths"]) == 100
    assert namespace["T"].shape == (10000,) and namespace["dT_dstart"].shape == (10000, 2)
    assert (tmp_path / "rooms.hntr").exists()

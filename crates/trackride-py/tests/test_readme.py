"""The README's Python example runs as shown."""

import re

from conftest import ROOT


def test_the_readme_python_example_runs(capsys):
    readme = (ROOT / "README.md").read_text()
    section = readme.split("## Using trackride from Python", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) == 1 and 8 <= len(blocks[0].strip().splitlines()) <= 12
    exec(compile(blocks[0], "README.md", "exec"), {})
    printed = capsys.readouterr().out
    assert "ride-limited speed" in printed


def test_the_examples_are_the_ones_the_readme_names():
    readme = (ROOT / "README.md").read_text()
    for example in ("examples/python/quickstart.py", "examples/python/dask_sweep.py"):
        assert example in readme and (ROOT / example).exists()


def test_the_readme_contact_table_is_what_the_example_prints(capsys):
    import runpy
    readme = (ROOT / "README.md").read_text()
    runpy.run_path(str(ROOT / "examples" / "python" / "contact_models.py"), run_name="__main__")
    printed = [line for line in capsys.readouterr().out.splitlines() if line.startswith("| ")]
    section = readme.split("#### Wheel-terrain contact", 1)[1].split("\n#", 1)[0]
    shown = [line for line in section.splitlines() if line.startswith("| ") and not line.startswith("|---")]
    assert printed == shown

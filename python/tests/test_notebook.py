"""examples/L44-H15-a40.ipynb executed as a reader would run it: debian's nbclient and the
`python3` kernel spec of python3-ipykernel, the kernel importing the built module, in a folder
of its own (the notebook writes nothing into the source tree)."""
import json
import math
import os
import re
from pathlib import Path

import pytest

import talus
from conftest import SOURCE

NOTEBOOK = SOURCE / "examples" / "L44-H15-a40.ipynb"
KERNEL = "python3"


def stream_text(nb):
    """every cell's printed text, in order."""
    return "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code"
                   for o in c.get("outputs", []) if o.get("output_type") == "stream")


def number_after(label, text):
    """the number printed after `label` (a regular expression)."""
    found = re.search(label + r"\s*([-+0-9.eE]+|nan|inf)", text)
    assert found, f"the notebook printed no `{label}`:\n{text}"
    return float(found.group(1))


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    # missing packages or kernel fail the test: the notebook is part of what the suite checks.
    try:
        import nbformat
        from jupyter_client.kernelspec import KernelSpecManager, NoSuchKernel
        from nbclient import NotebookClient
    except ImportError as e:
        pytest.fail(f"the notebook test needs python3-nbclient, python3-nbformat and "
                    f"python3-ipykernel (tools/setup.sh installs them): {e}")
    try:
        spec = KernelSpecManager().get_kernel_spec(KERNEL)
    except NoSuchKernel:
        pytest.fail(f"no jupyter kernel `{KERNEL}`: install python3-ipykernel (tools/setup.sh)")

    folder = tmp_path_factory.mktemp("notebook")
    out = folder / "out"
    package = Path(talus.__file__).resolve().parents[1]  # the built package the suite tests
    env = os.environ | {
        "PYTHONPATH": os.pathsep.join([str(package)] + [p for p in os.environ.get(
            "PYTHONPATH", "").split(os.pathsep) if p and Path(p).resolve() != package]),
        "TALUS_SOURCE": str(SOURCE),
        "TALUS_NOTEBOOK_OUT": str(out),
        "TALUS_PYTHON": os.environ.get("TALUS_PYTHON", "/usr/bin/python3"),
        # the kernel's state and files in the test's folder, not the home folder
        "IPYTHONDIR": str(folder / "ipython"),
        "JUPYTER_RUNTIME_DIR": str(folder / "runtime"),
        "MPLCONFIGDIR": str(folder / "matplotlib"),
        "PYDEVD_DISABLE_FILE_VALIDATION": "1",
    }
    before = NOTEBOOK.read_bytes()
    examples = sorted(p.name for p in NOTEBOOK.parent.iterdir())
    nb = nbformat.reads(before.decode("utf-8"), as_version=4)
    client = NotebookClient(nb, kernel_name=KERNEL, timeout=120,
                            resources={"metadata": {"path": str(folder)}})
    client.execute(env=env)
    assert NOTEBOOK.read_bytes() == before
    assert sorted(p.name for p in NOTEBOOK.parent.iterdir()) == examples
    return nb, out, spec


def test_the_notebook_is_committed_without_outputs():
    nb = json.loads(NOTEBOOK.read_text(encoding="utf-8"))
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert code
    assert all(c["outputs"] == [] and c["execution_count"] is None for c in code)


def test_the_kernel_is_debians_python_with_the_built_module(executed):
    nb, _, spec = executed
    text = stream_text(nb)
    expected = Path(os.environ.get("TALUS_PYTHON", "/usr/bin/python3")).resolve()
    assert Path(spec.argv[0]).resolve() == expected
    kernel_python = re.search(r"^python: (.+)$", text, re.M).group(1)
    assert Path(kernel_python).resolve() == expected
    talus_folder = re.search(r"^talus: \S+ from (.+)$", text, re.M).group(1)
    assert Path(talus_folder).resolve() == Path(talus.__file__).resolve().parent


def test_the_notebook_runs_and_its_numbers_are_the_runs(executed):
    nb, out, _ = executed
    text = stream_text(nb)
    run = json.loads((out / "run" / "run.json").read_text(encoding="utf-8"))
    assert number_after(r"spheres:", text) == run["spheres"] > 0
    assert number_after("spheres in run.json:", text) == run["spheres"]
    peak = number_after(r"F_total peak \(callback\):", text)
    assert math.isfinite(peak) and peak > 0
    # the callback's intervals are the records': its peak is wall_forces.csv's
    records = talus.Results(out / "run").wall_forces
    assert peak == pytest.approx(records["F_total"].max(), rel=1e-4, abs=1e-3)
    assert number_after(r"F_total peak \(talus\.run\):", text) == pytest.approx(peak, abs=1e-3)
    # a figure drawn, the table printed with the summary's smoothed peak
    assert any(o.get("output_type") == "display_data" and "image/png" in o.get("data", {})
               for c in nb.cells if c.cell_type == "code" for o in c.outputs)
    summary = json.loads((out / "run" / "summary.json").read_text(encoding="utf-8"))
    smoothed = number_after(r"F_total peak\s+N/m", text)
    assert smoothed == pytest.approx(summary["curves"]["F_total"]["peak"], rel=1e-3)
    assert (out / "forces_and_flow.png").stat().st_size > 0

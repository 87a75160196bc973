"""docs/notebook.ipynb runs headless from top to bottom in a fresh kernel: its matplotlib figure
is drawn, the refused scenario prints the core's message, and the widget is displayed."""

from __future__ import annotations

from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOK = ROOT / "docs" / "notebook.ipynb"
BUNDLED = ROOT / "dist" / "sepa-element.js"


def outputs(cell):
    return cell.get("outputs", [])


def test_the_notebook_runs_and_shows_its_figure_message_and_widget(tmp_path, monkeypatch):
    if not BUNDLED.is_file():
        # Until scripts/bundle has written the element module, the kernel's Widget carries a
        # module of the same shape (the widget's own test covers what it carries).
        module = tmp_path / "sepa-element.js"
        module.write_text("export default { render({ model, el }) {} };\n", encoding="utf-8")
        monkeypatch.setenv("SEPA_ELEMENT_JS", str(module))
    monkeypatch.setenv("JUPYTER_PLATFORM_DIRS", "1")
    nb = nbformat.read(NOTEBOOK, as_version=4)
    # Raises CellExecutionError, with the cell and its traceback, if any cell fails.
    NotebookClient(nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    code = [c for c in nb.cells if c.cell_type == "code"]
    data = [o.get("data", {}) for c in code for o in outputs(c)]
    assert any("image/png" in d for d in data), "the matplotlib figure"
    assert any("application/vnd.jupyter.widget-view+json" in d for d in data), "the widget's view"
    printed = "".join(o.get("text", "") for c in code for o in outputs(c) if o.get("output_type") == "stream")
    assert "kp[1] must be > 0, got -3" in printed
    assert "NPD: worst overshoot" in printed and "PD: worst overshoot" in printed

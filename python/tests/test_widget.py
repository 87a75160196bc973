"""`sepa.Widget` is an anywidget whose synced state carries the element module as `_esm` and
the permalink query as `query`, sent to the front end when it changes."""

from __future__ import annotations

from pathlib import Path

import anywidget
import pytest
import sepa
from sepa import _core, widget

ROOT = Path(__file__).resolve().parents[2]
BUNDLED = ROOT / "dist" / "sepa-element.js"

# A front end of the shape SPEC §19 gives the element module's default export.
MODULE = "export default { render({ model, el }) { el.textContent = model.get('query'); } };\n"


@pytest.fixture
def element(tmp_path, monkeypatch):
    path = tmp_path / "sepa-element.js"
    path.write_text(MODULE, encoding="utf-8")
    monkeypatch.setenv(widget.ENVIRONMENT_VARIABLE, str(path))
    return path


def sent_states(w):
    """The state updates the widget sends its front end from now on."""
    sent = []
    original = w.comm.send

    def record(data=None, metadata=None, buffers=None):
        sent.append(data)
        return original(data=data, metadata=metadata, buffers=buffers)

    w.comm.send = record
    return sent


def test_the_widget_serialises_its_query_and_carries_the_module(element):
    w = sepa.Widget(query="mode=serial&kp=9,9")
    assert isinstance(w, anywidget.AnyWidget)
    state = w.get_state()
    assert state["query"] == "mode=serial&kp=9,9"
    assert state["_esm"] == MODULE
    sent = sent_states(w)
    w.query = "mode=parallel&view=phase"
    updates = [m["state"] for m in sent if m and m.get("method") == "update"]
    assert {"query": "mode=parallel&view=phase"} in updates
    assert w.get_state()["query"] == "mode=parallel&view=phase"


def test_a_widget_made_without_a_query_syncs_the_empty_query(element):
    assert sepa.Widget().get_state()["query"] == ""


def test_the_widget_carries_the_bundled_element_module():
    if not BUNDLED.is_file():
        pytest.skip("dist/sepa-element.js is not bundled in this checkout (scripts/bundle)")
    text = BUNDLED.read_text(encoding="utf-8")
    # The package built after the bundle carries it; one built before reads the checkout's.
    assert widget.element_module() == text
    assert sepa.Widget(query="mode=serial").get_state()["_esm"] == text


def test_a_missing_element_module_raises_a_clear_error(monkeypatch, tmp_path):
    monkeypatch.delenv(widget.ENVIRONMENT_VARIABLE, raising=False)
    monkeypatch.setattr(_core, "element_module", lambda: None)
    monkeypatch.setattr(_core, "ELEMENT_PATH", str(tmp_path / "absent.js"))
    with pytest.raises(FileNotFoundError, match=r"scripts/bundle.*pip install \./python"):
        sepa.Widget(query="mode=serial")
    monkeypatch.setenv(widget.ENVIRONMENT_VARIABLE, str(tmp_path / "other.js"))
    with pytest.raises(FileNotFoundError, match="other.js"):
        sepa.Widget()

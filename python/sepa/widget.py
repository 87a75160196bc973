"""``sepa.Widget``: the playground's chart in a notebook, an anywidget (SPEC §19).

Its front end is the element module ``www/sepa-element.js`` as ``scripts/bundle`` writes it,
self-contained (the wasm inlined), to ``dist/sepa-element.js``; the module's default export
reads the model's ``query`` (a permalink query string) and redraws on ``change:query``.

Where the module's text comes from, first found, read when a widget is created:

1. the file named by the environment variable ``SEPA_ELEMENT_JS`` (another build of it);
2. the copy inside the extension, taken from ``dist/sepa-element.js`` when the package was
   built (``pip install ./python`` after ``scripts/bundle``);
3. the checkout's ``dist/sepa-element.js``, for a package built before the bundle existed.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import anywidget
import traitlets

from . import _core

ENVIRONMENT_VARIABLE = "SEPA_ELEMENT_JS"


def element_module() -> str:
    """The element module's text (see the module doc for where it is looked for).

    Raises:
        FileNotFoundError: when no copy is found, saying how to make one.
    """
    override = os.environ.get(ENVIRONMENT_VARIABLE)
    if override:
        path = Path(override)
        if not path.is_file():
            raise FileNotFoundError(
                f"{ENVIRONMENT_VARIABLE} names {path}, which is not a file",
            )
        return path.read_text(encoding="utf-8")
    carried = _core.element_module()
    if carried is not None:
        return carried
    checkout = Path(_core.ELEMENT_PATH)
    if checkout.is_file():
        return checkout.read_text(encoding="utf-8")
    raise FileNotFoundError(
        "sepa.Widget needs the element module dist/sepa-element.js, which this build of sepa "
        f"does not carry and {checkout} does not hold: run scripts/bundle in the checkout, then "
        f"pip install ./python again (or set {ENVIRONMENT_VARIABLE} to the module's path)",
    )


class Widget(anywidget.AnyWidget):
    """The playground's chart for a permalink query, as ``<sepa-chart>`` draws it.

    ``query`` is the permalink's query string (``"mode=parallel&kp=9,9&view=response"``; ``view``
    defaults to ``response``); assigning it redraws the chart. Show the widget by leaving it as a
    cell's last expression, or with ``IPython.display.display``.

    Raises:
        FileNotFoundError: at creation, when the element module is missing
            (:func:`element_module`).
    """

    query = traitlets.Unicode("").tag(sync=True)

    def __init__(self, query: str = "", **kwargs: Any) -> None:
        # Read now rather than at import, so `import sepa` works before the module is bundled;
        # AnyWidget's constructor turns the attribute into the synced `_esm` trait.
        self._esm = element_module()
        super().__init__(query=query, **kwargs)

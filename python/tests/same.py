"""`assert_same`: a Python answer holds exactly the CLI's JSON, every float to its bits."""

from __future__ import annotations

import math
import struct
from typing import Any

import numpy as np


def bits(x: float) -> int:
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def assert_same(got: Any, want: Any, path: str = "", nan_is_null: frozenset[str] = frozenset()) -> None:
    """`got` (Python, NumPy) holds exactly `want` (the CLI's JSON, as json.loads reads it):
    the same keys in the same order, the same kinds (a JSON float is a float, an int an int),
    every float with the same bits, a float array's rows as the JSON's nested lists. A key in
    `nan_is_null` may hold NaN where the JSON has null (sweep maps' `settlingTime`)."""
    where = path or "result"
    if isinstance(got, np.ndarray):
        key = path.rsplit(".", 1)[-1]
        assert isinstance(want, list), f"{where}: an array where the JSON has {want!r}"
        if key in nan_is_null and got.dtype == np.float64 and got.ndim == 1:
            assert len(got) == len(want), where
            for i, (g, w) in enumerate(zip(got.tolist(), want)):
                if w is None:
                    assert math.isnan(g), f"{where}[{i}]: {g} where the JSON has null"
                else:
                    assert bits(g) == bits(w), f"{where}[{i}]: {g!r} != {w!r}"
            return
        expected = np.array(want)
        assert got.shape == expected.shape, f"{where}: shape {got.shape} != {expected.shape}"
        if got.dtype == np.float64:
            assert all(isinstance(w, float) for w in expected.ravel().tolist()), where
            assert np.array_equal(got.view(np.uint64), expected.view(np.uint64)), f"{where}: bits differ"
        else:
            assert got.dtype == np.int64, f"{where}: dtype {got.dtype}"
            assert expected.dtype == np.int64 and np.array_equal(got, expected), where
        return
    if isinstance(want, dict):
        assert isinstance(got, dict), f"{where}: {type(got).__name__} where the JSON has an object"
        assert list(got) == list(want), f"{where}: keys {list(got)} != {list(want)}"
        for k in want:
            assert_same(got[k], want[k], f"{path}.{k}" if path else k, nan_is_null)
        return
    if isinstance(want, list):
        assert isinstance(got, list), f"{where}: {type(got).__name__} where the JSON has a list"
        assert len(got) == len(want), where
        for i, (g, w) in enumerate(zip(got, want)):
            assert_same(g, w, f"{path}[{i}]", nan_is_null)
        return
    assert type(got) is type(want), f"{where}: {type(got).__name__} != {type(want).__name__}"
    if isinstance(want, float):
        assert bits(got) == bits(want), f"{where}: {got!r} != {want!r}"
    else:
        assert got == want, f"{where}: {got!r} != {want!r}"

"""Hypothesis strategies that mutate real input files, and the check every parser must pass.

``FUZZ`` is the shared profile: derandomized (the suite stays deterministic), no example database,
a per-example deadline that turns a hang into a failure.  ``MMFN_FUZZ_EXAMPLES=5000`` runs that
many random (not derandomized) examples per test, to hunt for new findings.
"""

from __future__ import annotations

import copy
import os
import re

from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from mmfnsim.errors import MmfnError

_HUNT = int(os.environ.get("MMFN_FUZZ_EXAMPLES", "0"))
FUZZ = settings(max_examples=_HUNT or 40, deadline=3000, derandomize=not _HUNT, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture,
                                       HealthCheck.data_too_large])

#: values a user's file gets wrong: empty, words, non-finite, huge, tiny, negative, odd spellings
ODD_TEXT = st.one_of(
    st.sampled_from(["", " ", "abc", "nan", "NaN", "inf", "-inf", "1e308", "-1e308", "1e999", "1e-320", "0", "-0",
                     "-1", "1", "2", "0.5", "99999999999999999999", "1,5", "0x10", "true", "null", "[]", "-2147483649",
                     "\u00e9", "\x00"]),
    st.text(max_size=10),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(2 ** 70), 2 ** 70).map(str),
)

JSON_SCALARS = st.one_of(st.none(), st.booleans(), st.integers(-(2 ** 70), 2 ** 70),
                         st.floats(allow_nan=False, allow_infinity=False), ODD_TEXT)
JSON_VALUES = st.recursive(JSON_SCALARS, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=8), inner, max_size=4)), max_leaves=12)

_ATTR = re.compile(r'(\w+)="([^"]*)"')


def expect_clear(call, *args):
    """``call(*args)`` returns, or raises the project's error with a one-line message (nothing else)."""
    try:
        return call(*args)
    except MmfnError as err:
        text = str(err)
        assert text and "\n" not in text, repr(text)
        return err


@st.composite
def mutated_xml(draw, text: str, max_edits: int = 3) -> str:
    """``text`` with 1..max_edits edits: an attribute value replaced, a span deleted, bytes inserted, a cut."""
    for _ in range(draw(st.integers(1, max_edits))):
        kind = draw(st.sampled_from(["attribute", "attribute", "attribute", "delete", "insert", "cut"]))
        attrs = list(_ATTR.finditer(text))
        if kind == "attribute" and attrs:
            m = attrs[draw(st.integers(0, len(attrs) - 1))]
            value = draw(ODD_TEXT).replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;")
            text = text[:m.start(2)] + value + text[m.end(2):]
        elif kind == "delete" and text:
            i = draw(st.integers(0, len(text) - 1))
            text = text[:i] + text[i + draw(st.integers(1, 200)):]
        elif kind == "insert":
            i = draw(st.integers(0, len(text)))
            text = text[:i] + draw(st.text(max_size=20)) + text[i:]
        elif text:
            text = text[:draw(st.integers(0, len(text)))]
    return text


def _paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from _paths(value, (*prefix, i))


@st.composite
def mutated_json(draw, data, max_edits: int = 3):
    """A deep copy of ``data`` with 1..max_edits nodes replaced by other JSON values, or removed."""
    data = copy.deepcopy(data)
    for _ in range(draw(st.integers(1, max_edits))):
        paths = list(_paths(data))
        path = paths[draw(st.integers(0, len(paths) - 1))]
        if not path:
            data = draw(JSON_VALUES)
            continue
        parent = data
        for key in path[:-1]:
            parent = parent[key]
        if draw(st.booleans()) and isinstance(parent, dict):
            del parent[path[-1]]
        else:
            parent[path[-1]] = draw(JSON_VALUES)
    return data

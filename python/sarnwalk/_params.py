"""Keyword arguments to the CLI's ``key=value`` assignments.

Every parameter of sarnwalk lives in one field list in the C++ core (the same one the CLI's
``--set`` uses), so a keyword argument becomes an assignment and the core checks it: an unknown
name or a value out of range raises ValueError with the CLI's message (naming the value and the
valid range). Nested sections are written ``section__key=value`` or ``section={"key": value}``.
"""
from __future__ import annotations

import numbers


def value_text(value) -> str:
    """A Python value as the field parser reads it (bools as true/false, floats exactly)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    return str(value)


def assignments(kwargs: dict, prefix: str = "") -> list[str]:
    """``{"duration": 5, "reflex": {"rule": "dead-band"}, "sim__substeps": 8}`` ->
    ``["duration=5", "reflex.rule=dead-band", "sim.substeps=8"]`` (in the order given)."""
    out = []
    for key, value in kwargs.items():
        path = prefix + key.replace("__", ".")
        if isinstance(value, dict):
            out += assignments(value, path + ".")
        else:
            out.append(f"{path}={value_text(value)}")
    return out

"""Units, in one place: the SI unit each lifted type is stored in, the unit a person is
shown, the one formatter for showing a value, examples for messages, and values as they
are written in files ("20 deg", "30 cm", 0.3).

pint does every conversion that is not one of the few units files are usually written
in; it takes about a second to load, so it is loaded only when needed (one registry for
the whole process: the quantity reader uses it too).
"""

from __future__ import annotations

import math
import re
from functools import lru_cache

# lifted type -> the SI unit its values are stored in (m, deg, m/s)
SI_UNITS = {"distance": "m", "angle": "deg", "speed": "m/s"}
# lifted type -> the unit a person is shown, and that a bare number in a value answer is read in
DISPLAY_UNITS = {"distance": "cm", "angle": "deg", "speed": "cm/s"}
LIFTED_TYPES = tuple(SI_UNITS)
LIFTED_UNITS = set(SI_UNITS.values())  # the units a domain file may give a lifted type
# The largest value of each unit that still means something for a table-top robot (a
# domain's lifted type may set its own ``max``): a tilt beyond 180° bounds nothing, and a
# distance beyond the room or a speed beyond the arm's top speed is a slip, not a limit.
PLAUSIBLE_MAX = {"m": 5.0, "deg": 180.0, "m/s": 3.0}
_TYPE_OF_UNIT = {unit: lifted for lifted, unit in SI_UNITS.items()}

# How a value of each lifted type may be said, for messages that ask for one.
SPOKEN_EXAMPLES = {
    "distance": "'30 cm', 'one foot' or 'half a metre'",
    "angle": "'10 degrees' or '15°'",
    "speed": "'5 cm/s' or 'ten centimetres per second'",
}
# How a value is written in a scenario file, for its error messages.
FILE_EXAMPLES = {"m": "30 cm", "deg": "20 deg", "m/s": "10 cm/s"}


def format_quantity(unit: str, value: float) -> str:
    """A value in SI ``unit`` as people say it: 0.3 m -> "30 cm", 20 deg -> "20°"."""
    if abs(value) >= 1e5:  # a slip ("1e308 degrees") is echoed short, not as 300 digits
        short = {"m": " m", "deg": "°", "m/s": " m/s"}.get(unit, f" {unit}")
        return f"{value:.3g}{short}"
    if unit == "m":
        if abs(value) < 1.0:
            return f"{value * 100:.0f} cm"
        return f"{value:.2f} m"
    if unit == "deg":
        return f"{value:.0f}°"
    if unit == "m/s":
        if abs(value) < 1.0:
            return f"{value * 100:.0f} cm/s"
        return f"{value:.2f} m/s"
    return f"{value:g} {unit}"


def number_apart(shown: float, limit: float | None, decimals: int) -> str:
    """``shown`` with ``decimals`` decimals, or more where it would print as ``limit`` (both
    in the shown unit) without being it: a distance of 39.6 cm against "at least 40 cm" is
    "39.6", not "40", so a broken bound never reads as met. Up to two more decimals, then
    rounded away from the limit (39.996 -> "39.99")."""
    if limit is None or shown == limit or not math.isfinite(shown) or not math.isfinite(limit):
        return f"{shown:.{decimals}f}"
    for places in range(decimals, decimals + 3):
        if round(shown, places) != round(limit, places):
            return f"{shown:.{places}f}"
    scale = 10.0 ** places
    apart = (math.floor if shown < limit else math.ceil)(shown * scale) / scale
    return f"{apart:.{places}f}"


def lifted_type_of(unit: str | None) -> str | None:
    """The lifted type whose SI unit is ``unit`` ("m" -> "distance"), or None."""
    return _TYPE_OF_UNIT.get(unit or "")


def spoken_example(lifted_type: str | None) -> str:
    return SPOKEN_EXAMPLES.get(lifted_type or "", "a number with its unit")


def value_example(unit: str | None) -> str:
    """Examples of a value in SI ``unit`` as a person may say it."""
    return SPOKEN_EXAMPLES.get(lifted_type_of(unit) or "distance")


@lru_cache(maxsize=1)
def pint_registry():
    """The process's one pint UnitRegistry (loaded on first use, ~1 s)."""
    from pint import UnitRegistry

    return UnitRegistry()


def may_be_unit_of(token: str, units: tuple[str, ...]) -> bool:
    """Could pint read the word ``token`` as a unit of one of the SI ``units`` ("m", "deg",
    "m/s")? False only when it cannot: no prefix + unit name + suffix split of it (pint's
    own rule) names a unit whose dimension is one of theirs (or none: an angle). Read from
    pint's unit names cached on disk (``_unit_names``), so a word that names no length,
    angle or speed ("spilled", "cup") is told apart without loading pint (~1 CPU second);
    True means: ask pint (``registry.parse_units``), which decides."""
    if not token.isascii() or not token.isalpha():
        return True  # pint's expression parser reads more than a name: let it decide
    table = _unit_names()
    if table is None:
        return True
    names, wanted = table["names"], {table["references"].get(si) for si in units}
    for prefix in table["prefixes"]:
        if not token.startswith(prefix):
            continue
        for suffix in table["suffixes"]:
            if not token.endswith(suffix) or len(token) < len(prefix) + len(suffix):
                continue
            name = token[len(prefix):len(token) - len(suffix)] if suffix else token[len(prefix):]
            dims = names.get(name)
            if dims is not None and (dims in wanted or dims == "dimensionless" or None in wanted):
                return True
    return False


@lru_cache(maxsize=1)
def _unit_names() -> dict | None:
    """pint's unit names (symbols and aliases too) with their dimension, its prefixes and
    suffixes, and the dimension of each SI unit here: cached on disk per pint version
    (``disk_cache``; made with pint loaded the first time). None when pint cannot say."""
    from importlib.metadata import version

    from parsec_tui.core.disk_cache import cache_dir, read_json, write_json

    key = f"pint {version('pint')} unit names v1"
    path = cache_dir("quantities") / "pint_units.json"
    cached = read_json(path, key)
    if isinstance(cached, dict) and isinstance(cached.get("names"), dict) \
            and all(isinstance(k, str) and isinstance(v, str) for k, v in cached["names"].items()) \
            and all(isinstance(cached.get(f), list) and all(isinstance(x, str) for x in cached[f])
                    for f in ("prefixes", "suffixes")) \
            and isinstance(cached.get("references"), dict) \
            and all(isinstance(v, str) for v in cached["references"].values()):
        return cached
    registry = pint_registry()
    names = {}
    for name in list(registry._units):  # noqa: SLF001 - what parse_unit_name looks names up in
        try:
            names[name] = str(registry.get_dimensionality(name))
        except Exception:  # noqa: BLE001 - a name pint cannot resolve on its own: never matched
            continue
    references = {}
    for si in SI_UNITS.values():
        try:
            references[si] = str(registry.parse_units({"deg": "degree"}.get(si, si)).dimensionality)
        except Exception:  # noqa: BLE001 - no reference: may_be_unit_of asks pint
            continue
    table = {"names": names, "prefixes": sorted(registry._prefixes), "suffixes": sorted(registry._suffixes),  # noqa: SLF001
             "references": references}
    write_json(path, key, table)
    return table


# pint's name of each SI unit, and the units files are usually written in (read without pint)
_PINT_NAMES = {"m": "m", "deg": "degree", "m/s": "m/s"}
_FILE_UNITS = {"m": ("m", 1.0), "cm": ("m", 0.01), "mm": ("m", 0.001), "deg": ("deg", 1.0),
               "°": ("deg", 1.0), "degree": ("deg", 1.0), "degrees": ("deg", 1.0),
               "m/s": ("m/s", 1.0), "cm/s": ("m/s", 0.01)}
_FILE_VALUE = re.compile(r"\s*([-+]?\d+(?:\.\d*)?|\.\d+)\s*(m|cm|mm|deg|°|degrees?|m/s|cm/s)\s*")


def file_value(text: str | float | int, unit: str) -> float:
    """A value from a file ("20 deg", "30 cm", 0.3) in the SI unit ``unit``; ValueError
    (its message fit for the file's error) when it is none."""
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        return float(text)
    m = _FILE_VALUE.fullmatch(str(text))
    if m and _FILE_UNITS[m.group(2)][0] == unit:
        return float(m.group(1)) * _FILE_UNITS[m.group(2)][1]
    registry = pint_registry()
    try:
        quantity = registry.Quantity(str(text).replace("°", " degree"))
        if quantity.dimensionless and not isinstance(quantity.magnitude, str):
            return float(quantity.magnitude)
        return float(quantity.to(_PINT_NAMES[unit]).magnitude)
    except Exception as exc:  # pint raises several unrelated error types
        raise ValueError(f"'{text}' is not a quantity in {unit} ({exc.__class__.__name__})") from None

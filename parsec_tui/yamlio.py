"""YAML loading that remembers where every value came from.

Scenario and domain files are written by people, so a bad field must be reported with
its file, line and name. ``load_yaml`` returns plain Python data (dict, list, str, int,
float, bool, None) plus a side table of source positions; ``FileError`` formats the
message ("scenarios/handoff.yaml, line 12, field 'skill.goal': expected 7 numbers").
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from parsec_tui.errors import FileError

# Scenario, domain and script files are small; anything bigger is a mistake (or an attack),
# and reading it must not cost minutes or gigabytes.
MAX_FILE_BYTES = 1_000_000
MAX_VALUES = 100_000  # values after expanding YAML aliases (a "billion laughs" file has ~10^9)


class _CoreLoader(yaml.SafeLoader):
    """Safe loading with YAML 1.2's core scalars: only true/false are booleans, so a word
    list such as ``exact: [on, top, no]`` keeps its words (YAML 1.1 turned them into
    True/False), and 1e3 is a number (YAML 1.1 read it as text)."""


_CoreLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers
            if tag not in ("tag:yaml.org,2002:bool", "tag:yaml.org,2002:int", "tag:yaml.org,2002:float")]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_CoreLoader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                                  list("tTfF"))
_CoreLoader.add_implicit_resolver("tag:yaml.org,2002:int", re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$"),
                                  list("-+0123456789"))
_CoreLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"),
    list("-+.0123456789"))


def _core_bool(loader: yaml.SafeLoader, node: yaml.ScalarNode) -> bool:
    return loader.construct_scalar(node).lower() == "true"


def _core_int(loader: yaml.SafeLoader, node: yaml.ScalarNode) -> int:
    text = loader.construct_scalar(node)
    if text.startswith("0o"):
        return int(text[2:], 8)
    return int(text, 0) if text.startswith("0x") else int(text, 10)


_CoreLoader.add_constructor("tag:yaml.org,2002:bool", _core_bool)
_CoreLoader.add_constructor("tag:yaml.org,2002:int", _core_int)


@dataclass
class Doc:
    """Parsed YAML data and the line of each value, keyed by dotted field path."""

    path: Path
    data: Any
    lines: dict[str, int]

    def line(self, field: str) -> int | None:
        """Line of ``field``, or of its nearest parent that has one."""
        while field:
            if field in self.lines:
                return self.lines[field]
            field = field.rpartition(".")[0]
        return self.lines.get("")

    def error(self, field: str, message: str) -> FileError:
        return FileError(self.path, message, self.line(field), field or None)


_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]")  # C0 controls and DEL, but tab/newline/CR
_PLAIN_TAGS = {"tag:yaml.org,2002:map", "tag:yaml.org,2002:seq"}


def _to_python(node: yaml.Node, path: str, lines: dict[str, int], loader: yaml.SafeLoader) -> Any:
    if len(lines) > MAX_VALUES:  # every value visited gets a line entry, so this counts them
        raise FileError(loader.name, f"holds more than {MAX_VALUES:,} values once its anchors and aliases "
                                     "are expanded; write the values out plainly")
    lines[path] = node.start_mark.line + 1
    if isinstance(node, (yaml.MappingNode, yaml.SequenceNode)) and node.tag not in _PLAIN_TAGS:
        tag = str(node.tag).replace("tag:yaml.org,2002:", "!!")
        raise FileError(loader.name, f"the YAML tag '{tag}' is not allowed; write plain text, numbers, "
                                     "lists or mappings", node.start_mark.line + 1, path or None)
    if isinstance(node, yaml.MappingNode):
        out: dict[str, Any] = {}
        for key_node, value_node in node.value:
            key = str(_construct(key_node, path, loader))
            child = f"{path}.{key}" if path else key
            if key in out:
                raise FileError(loader.name, f"duplicate key '{key}'", key_node.start_mark.line + 1, child)
            lines[child] = key_node.start_mark.line + 1
            out[key] = _to_python(value_node, child, lines, loader)
            lines[child] = key_node.start_mark.line + 1
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_to_python(item, f"{path}[{i}]", lines, loader) for i, item in enumerate(node.value)]
    return _construct(node, path, loader)


def _construct(node: yaml.Node, path: str, loader: yaml.SafeLoader) -> Any:
    try:
        return loader.construct_object(node, deep=True)
    except yaml.MarkedYAMLError as exc:  # a tag such as !!python/object, which safe loading refuses
        tag = str(node.tag).replace("tag:yaml.org,2002:", "!!")
        raise FileError(loader.name, f"the YAML tag '{tag}' is not allowed ({exc.problem}); "
                                     "write plain text, numbers, lists or mappings",
                        node.start_mark.line + 1, path or None) from None


def parse_yaml(text: str, path: str | Path = "<string>") -> Doc:
    loader = _CoreLoader(text)
    loader.name = str(path)
    try:
        node = loader.get_single_node()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        raise FileError(path, f"not valid YAML: {exc.problem or exc}", mark.line + 1 if mark else None) from None
    finally:
        loader.dispose()
    lines: dict[str, int] = {}
    data = _to_python(node, "", lines, loader) if node is not None else None
    return Doc(Path(path), data, lines)


def read_text_file(path: str | Path, what: str = "a text file") -> str:
    """The UTF-8 text of a file a person wrote, or a FileError that says what is wrong.

    ``what`` names the kind of file for the directory case ("an explanations file").
    """
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES and path.is_file():
            raise FileError(path, f"is {size / 1e6:.1f} MB, too big for {what} "
                                  f"(at most {MAX_FILE_BYTES / 1e6:g} MB)")
        text = path.read_text(encoding="utf-8-sig")  # a BOM (some editors write one) is not text
    except FileNotFoundError:
        raise FileError(path, "file not found") from None
    except IsADirectoryError:
        raise FileError(path, f"is a directory, not {what}") from None
    except UnicodeDecodeError as exc:
        raise FileError(path, f"not UTF-8 text ({exc.reason} at byte {exc.start})",
                        _line_of_byte(path, exc.start)) from None
    except OSError as exc:
        raise FileError(path, f"cannot be read ({exc.strerror})") from None
    control = _CONTROL.search(text)
    if control:  # an escape sequence echoed back could clear or recolour the user's terminal
        line = text.count("\n", 0, control.start()) + 1
        raise FileError(path, f"holds a control character ({control.group()!r}); a text file a person "
                              "writes has none", line)
    return text


def _line_of_byte(path: Path, offset: int) -> int | None:
    try:
        return path.read_bytes()[:offset].count(b"\n") + 1
    except OSError:
        return None


def load_yaml(path: str | Path) -> Doc:
    return parse_yaml(read_text_file(path, "a YAML file"), Path(path))

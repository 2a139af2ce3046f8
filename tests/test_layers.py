"""The house's layers (docs/ARCHITECTURE.md, "Layers"): every import, at module level and
inside functions, points down or within its own package; the import graph has no circle;
the core is pure (no Drake, Textual, platformdirs, getpass, and no user-data I/O); nothing
below the commands imports the CLI. Read from the source, so a lazy import cannot hide a
circle or an upward step."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "parsec_tui"

# Lowest first. A module may import its own layer's modules of the same package and any
# lower layer; never a higher one, nor a sibling package of its layer.
LAYERS = [
    ["errors"],
    ["logs"],
    ["resources"],
    ["yamlio"],
    ["core"],
    ["scenario"],
    ["planning", "speech"],
    ["session"],
    ["evaluation"],
    ["tui"],
    ["commands"],
    ["cli"],
    ["__main__"],
]
LAYER = {name: i for i, names in enumerate(LAYERS) for name in names}
CORE_FORBIDDEN = {"pydrake", "textual", "textual_plotext", "platformdirs", "getpass"}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imports(path: Path) -> list[tuple[str, int]]:
    """(imported module, line) for every import statement in the file, at any depth."""
    name = module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            out += [(alias.name, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            # "from parsec_tui.core import text" imports the module parsec_tui.core.text (the
            # package itself is already loaded); a name that is no module comes from target
            names_only = False
            for alias in node.names:
                candidate = f"{target}.{alias.name}"
                if (PACKAGE.parent / Path(*candidate.split("."))).with_suffix(".py").exists() or \
                        (PACKAGE.parent / Path(*candidate.split(".")) / "__init__.py").exists():
                    out.append((candidate, node.lineno))
                else:
                    names_only = True
            if names_only:
                out.append((target, node.lineno))
    return out


def graph() -> dict[str, list[tuple[str, int]]]:
    modules = {module_name(p): p for p in PACKAGE.rglob("*.py")}
    return {name: [(t, line) for t, line in imports(path) if t in modules and t != name]
            for name, path in modules.items()}


def layer_of(module: str) -> tuple[int, str]:
    top = module.split(".")[1] if "." in module else module
    return LAYER[top], top


def test_every_module_has_a_layer():
    for name in graph():
        if name != "parsec_tui":
            assert name.split(".")[1] in LAYER, f"{name} is in no layer of LAYERS"


def test_no_import_goes_up_or_sideways():
    wrong = []
    for source, targets in graph().items():
        if source == "parsec_tui":
            continue
        s_layer, s_top = layer_of(source)
        for target, line in targets:
            if target == "parsec_tui":
                continue
            t_layer, t_top = layer_of(target)
            if t_layer > s_layer or (t_layer == s_layer and t_top != s_top):
                wrong.append(f"{source}:{line} imports {target}")
    assert not wrong, "\n".join(wrong)


def test_the_import_graph_has_no_circle():
    edges = {m: sorted({t for t, _ in ts}) for m, ts in graph().items()}
    state: dict[str, int] = {}
    cycles = []

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in edges.get(node, []):
            if state.get(nxt) == 1:
                cycles.append(" -> ".join(path[path.index(nxt):] + [nxt]))
            elif nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = 2

    for node in edges:
        if node not in state:
            visit(node, [node])
    assert not cycles, "\n".join(cycles)


def test_core_imports_no_drake_textual_or_user_data_libraries():
    wrong = []
    for path in (PACKAGE / "core").rglob("*.py"):
        for target, line in imports(path):
            if target.split(".")[0] in CORE_FORBIDDEN:
                wrong.append(f"{module_name(path)}:{line} imports {target}")
    assert not wrong, "\n".join(wrong)


def test_nothing_below_the_commands_imports_the_cli():
    wrong = [f"{source}:{line}" for source, targets in graph().items() for target, line in targets
             if target == "parsec_tui.cli" and layer_of(source)[0] < LAYER["commands"]]
    assert not wrong, "\n".join(wrong)


def test_importing_the_core_loads_no_drake_or_textual():
    code = (
        "import sys, parsec_tui.core.dialogue, parsec_tui.core.methods, parsec_tui.core.feedback, "
        "parsec_tui.core.simulated_user, parsec_tui.scenario, parsec_tui.session.repair, "
        "parsec_tui.session.script, parsec_tui.commands.ask\n"
        "bad = [m for m in sys.modules if m.split('.')[0] in ('pydrake', 'textual')]\n"
        "print(bad); sys.exit(1 if bad else 0)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def test_the_architecture_map_lists_every_module_and_only_those():
    """docs/ARCHITECTURE.md's tree names each module of the package (no drift either way)."""
    import re

    text = (PACKAGE.parent / "docs" / "ARCHITECTURE.md").read_text(encoding="utf-8")
    block = text.split("```", 2)[1]
    listed: set[str] = set()
    stack: list[str] = []
    inside = False
    for line in block.splitlines():
        if not line.strip():
            continue
        indent = (len(line) - len(line.lstrip())) // 2
        first = re.split(r"\s{2,}", line.strip())[0]
        if indent == 0:
            inside = first == "parsec_tui/"
            stack = []
            continue
        if not inside:
            continue
        del stack[indent - 1:]
        for entry in first.split():
            if entry.endswith("/") and entry.count("/") == 1:
                stack.append(entry.rstrip("/"))
            elif entry.endswith(".py"):
                listed.add("/".join(stack + [entry]))
    actual = {p.relative_to(PACKAGE).as_posix() for p in PACKAGE.rglob("*.py")}
    modules = {p for p in actual if not p.endswith("__init__.py")}
    assert listed <= actual, f"listed but missing: {sorted(listed - actual)}"
    assert modules <= listed, f"not in docs/ARCHITECTURE.md: {sorted(modules - listed)}"

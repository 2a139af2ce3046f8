"""Pick another scenario (the YAML files next to the current one)."""
from __future__ import annotations

from pathlib import Path

from textual.binding import Binding
from textual.containers import Vertical
from textual.screen import ModalScreen
from textual.widgets import OptionList, Static
from textual.widgets.option_list import Option


def scenario_files(current: Path) -> list[Path]:
    """The scenario files next to the current one, and the project's own scenarios/."""
    from parsec_tui.scenario import SCENARIO_DIR

    found = {p.resolve() for folder in (current.resolve().parent, SCENARIO_DIR)
             for p in folder.glob("*.yaml") if p.is_file()}
    return sorted(found, key=lambda p: (p.parent != current.resolve().parent, p.stem))


def scenario_title(path: Path) -> str:
    """The file's ``title:``; a broken file just shows no title (opening it says what is wrong).

    Read with the project's bounded loader: a hostile file in the folder cannot hang the picker."""
    from parsec_tui.yamlio import FileError, load_yaml

    try:
        data = load_yaml(path).data
    except FileError:
        return ""
    return str(data.get("title", "")) if isinstance(data, dict) else ""


class ScenarioPicker(ModalScreen[Path | None]):
    BINDINGS = [Binding("escape", "cancel", "Cancel", id="picker.cancel")]

    def __init__(self, current: Path, titles: dict[Path, str] | None = None) -> None:
        super().__init__()
        self.current = current.resolve()
        self.files = scenario_files(current)
        self.titles = titles or {}

    def compose(self):
        with Vertical(id="picker-box") as box:
            box.border_title = "Switch scenario — enter picks, esc cancels"
            if not self.files:
                yield Static("No other scenario files next to this one.")
            options = []
            for path in self.files:
                mark = "  (current)" if path == self.current else ""
                title = self.titles.get(path, "")
                where = "" if path.parent == self.current.parent else f"  [{path.parent.name}/]"
                label = f"{path.stem}{mark}{where}" + (f" — {title}" if title else "")
                options.append(Option(label, id=str(path)))
            yield OptionList(*options, id="picker-list")

    def on_mount(self) -> None:
        listing = self.query_one(OptionList)
        for i, path in enumerate(self.files):
            if path == self.current:
                listing.highlighted = i
        listing.focus()

    def on_option_list_option_selected(self, event: OptionList.OptionSelected) -> None:
        self.dismiss(Path(event.option.id) if event.option.id else None)

    def action_cancel(self) -> None:
        self.dismiss(None)

"""The key footer, rebuilt only when what it shows changes.

Textual's ``Footer`` rebuilds itself (unmounts and mounts one widget per key, styles
applied to each) after every ``refresh_bindings``, and the repair screen refreshes its
bindings at every phase change: from Enter to the first question that was several
rebuilds of an unchanged footer on the UI thread (~0.2 CPU s measured with cProfile),
drawn before the question could be. This one compares what it would show (each shown
key, its description, whether it is enabled, its tooltip) with what it shows, and
rebuilds only when that differs, once per refresh however often it was asked.
"""

from __future__ import annotations

from textual.screen import Screen
from textual.widgets import Footer


class KeyFooter(Footer):
    """``Footer``, rebuilt only when its keys change (see the module docstring)."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._shown: tuple | None = None
        self._pending = False

    def _keys(self, screen: Screen) -> tuple:
        shown = tuple((binding.key, binding.description, binding.action, bool(enabled), tooltip)
                      for (_, binding, enabled, tooltip) in screen.active_bindings.values() if binding.show)
        return shown, self.show_command_palette, self.compact

    def bindings_changed(self, screen: Screen) -> None:
        self._bindings_ready = True
        if not screen.app.app_focus or not self.is_attached or screen is not self.screen or self._pending:
            return
        self._pending = True
        self.call_after_refresh(self._rebuild)

    async def _rebuild(self) -> None:
        self._pending = False
        if not self.is_attached:
            return
        keys = self._keys(self.screen)
        if keys == self._shown:
            return
        self._shown = keys
        await self.recompose()

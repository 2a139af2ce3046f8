"""Where the Vosk model comes from: --vosk-model DIR, $PARSEC_VOSK_MODEL, or the config file.

The config file is ``<user config dir>/parsec-tui/config.toml`` (platformdirs; on Linux
``~/.config/parsec-tui/config.toml``) with a line ``vosk_model = "/path/to/model"``.
"""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass
from pathlib import Path

from .errors import SpeechError

ENV_VAR = "PARSEC_VOSK_MODEL"
CONFIG_KEY = "vosk_model"


def config_path() -> Path:
    from platformdirs import user_config_dir

    return Path(user_config_dir("parsec-tui")) / "config.toml"


@dataclass(frozen=True)
class ModelSetting:
    path: Path | None
    source: str  # "--vosk-model", "$PARSEC_VOSK_MODEL", the config file path, or "not set"


def resolve_vosk_model(explicit: str | Path | None = None) -> ModelSetting:
    """The Vosk model directory in force and where it was set (first of flag, env, config)."""
    if explicit:
        return ModelSetting(Path(explicit).expanduser(), "--vosk-model")
    env = os.environ.get(ENV_VAR, "").strip()
    if env:
        return ModelSetting(Path(env).expanduser(), f"${ENV_VAR}")
    path = config_path()
    if path.is_file():
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except (tomllib.TOMLDecodeError, OSError, UnicodeDecodeError) as exc:
            raise SpeechError(f"{path}: not a valid TOML config file ({exc})") from None
        value = data.get(CONFIG_KEY)
        if value is not None:
            if not isinstance(value, str) or not value.strip():
                raise SpeechError(f"{path}: '{CONFIG_KEY}' must be a directory path in quotes")
            return ModelSetting(Path(value).expanduser(), str(path))
    return ModelSetting(None, "not set")


def how_to_add_vosk_model() -> str:
    """One line telling how to make Vosk available (shown when no model is set)."""
    return (f"Speech: PocketSphinx (built-in English). For Vosk, unpack a model (e.g. "
            f"vosk-model-small-en-us) and pass --vosk-model DIR, set ${ENV_VAR}=DIR, or put "
            f"{CONFIG_KEY} = \"DIR\" in {config_path()}")

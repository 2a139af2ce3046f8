"""Command-line entry point (filled in by the subcommand modules)."""
def main() -> int:
    return 0

"""``python -m export`` is ``dsm export`` (the same command, without the rest of the CLI)."""

from export.command import export_command

if __name__ == "__main__":
    export_command()

"""``python -m export`` is ``dsm export``."""

from cli import main

if __name__ == "__main__":
    main(["export", *__import__("sys").argv[1:]])

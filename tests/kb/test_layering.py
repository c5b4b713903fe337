"""app.kb sits at the bottom of the package layering: it imports nothing else of app."""
from __future__ import annotations

import ast
from pathlib import Path

KB = Path(__file__).resolve().parents[2] / "app" / "kb"


def test_kb_imports_only_itself() -> None:
    offenders = []
    for path in KB.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            offenders += [f"{path.name}: {n}" for n in names if n.startswith("app") and not n.startswith("app.kb")]
    assert offenders == []

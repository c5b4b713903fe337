"""The ``cogito`` command line (typer).

Heavy libraries (spaCy, pybullet, pgmpy) are imported inside the commands so ``cogito --help``
answers at once.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Optional

import typer

app = typer.Typer(help="cogito: web how-to instructions -> robot plans debugged and optimized in simulation.",
                  no_args_is_help=True, add_completion=False)
db_app = typer.Typer(help="Database maintenance.", no_args_is_help=True)
eval_app = typer.Typer(help="Evaluations against gold data and the paper's experiments.", no_args_is_help=True)
bench_app = typer.Typer(help="Benchmarks: they print figures and never fail a build.", no_args_is_help=True)
probcog_app = typer.Typer(help="Bayesian logic networks (PROBCOG).", no_args_is_help=True)
app.add_typer(db_app, name="db")
app.add_typer(eval_app, name="eval")
app.add_typer(bench_app, name="bench")
app.add_typer(probcog_app, name="probcog")


def _fail(message: str, code: int = 2) -> None:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(code)


def _print_json(obj) -> None:
    typer.echo(json.dumps(obj, indent=2, ensure_ascii=False, default=str))


# --- service commands (lead) -------------------------------------------------------------

# --- import (importer) -------------------------------------------------------------------

# --- probcog -----------------------------------------------------------------------------

# --- bench -------------------------------------------------------------------------------


def main() -> None:
    app()


if __name__ == "__main__":
    main()

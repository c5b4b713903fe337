"""The ``cogito`` command line (typer).

Heavy libraries (spaCy, pybullet, pgmpy) are imported inside the commands so ``cogito --help``
answers at once.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import List, Optional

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


def _settings():
    from app.config import SettingsError, get_settings
    try:
        return get_settings()
    except SettingsError as exc:
        _fail(str(exc))


@db_app.command("upgrade")
def db_upgrade(revision: str = typer.Argument("head", help="Alembic revision")) -> None:
    """Migrate the database (COGITO_DATABASE_URL) to the newest schema."""
    from app.migrate import upgrade
    settings = _settings()
    upgrade(settings.database_url, revision)
    typer.echo(f"database at {revision}: {settings.database_url}")


@app.command()
def serve(host: Optional[str] = typer.Option(None, help="default COGITO_HOST (127.0.0.1)"),
          port: Optional[int] = typer.Option(None, help="default COGITO_PORT (8000)"),
          api_workers: int = typer.Option(1, "--api-workers", min=1, help="uvicorn worker processes")) -> None:
    """Migrate, then serve the API and (unless COGITO_EMBEDDED_WORKER=0) a job consumer."""
    import subprocess

    import uvicorn

    from app.migrate import upgrade
    settings = _settings()
    upgrade(settings.database_url)
    consumer = None
    if settings.embedded_worker and settings.queue_backend != "immediate":
        consumer = subprocess.Popen([sys.executable, "-m", "app.cli", "worker"])
    try:
        uvicorn.run("app.main:app", host=host or settings.host, port=port or settings.port,
                    workers=api_workers, log_level="info", access_log=False)
    finally:
        if consumer is not None:
            consumer.terminate()
            try:
                consumer.wait(timeout=10)
            except subprocess.TimeoutExpired:
                consumer.kill()


@app.command()
def worker(workers: Optional[int] = typer.Option(None, min=1, help="worker processes (default COGITO_WORKERS)")) -> None:
    """Run a job consumer only (Huey, worker processes, plus the janitor that retries orphaned jobs)."""
    import logging

    import app.pipeline
    from app.jobs import run_consumer
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    settings = _settings()
    if settings.queue_backend == "immediate":
        _fail("COGITO_QUEUE_BACKEND=immediate runs jobs inside the API; there is nothing to consume")
    app.pipeline.warm_up(settings)   # load the models once; the forked workers share them
    run_consumer(settings, workers)

# --- import (importer) -------------------------------------------------------------------


@app.command("import")
def import_cmd(source: str = typer.Argument(..., help="a URL (http:// or https://) or a FILE: .html/.htm is a "
                                                      "saved page, anything else plain text (one step per line)"),
               as_json: bool = typer.Option(False, "--json", help="print the instructions in the gold file's fields")) -> None:
    """Import a how-to and print its formal instructions (methodForAction / actionSequence)."""
    from app.importer.errors import ImporterError
    from app.importer.render import howto_json, render_howto
    from app.importer.service import import_html, import_text
    from app.pipeline import import_url_with

    settings = _settings()
    try:
        if source.startswith(("http://", "https://")):
            formal = import_url_with(settings, source)
        else:
            path = Path(source)
            if not path.is_file():
                _fail(f"no such file: {source} (give a file or an http:// or https:// URL)")
            text = path.read_bytes().decode("utf-8", errors="replace")
            if path.suffix.lower() in (".html", ".htm"):
                formal = import_html(text, str(path), model=settings.spacy_model)
            else:
                # a plain-text how-to has no title line: its file name is the best title we have
                formal = import_text(text, title=path.stem.replace("_", " ").replace("-", " ").capitalize(),
                                     model=settings.spacy_model)
    except ImporterError as err:
        _fail(str(err))
    if as_json:
        _print_json(howto_json(formal))
    else:
        typer.echo(render_howto(formal))


@eval_app.command("import")
def eval_import(gold: Optional[List[Path]] = typer.Option(None, "--gold", help="gold file (JSON Lines, "
                                                         "eval/GOLD_FORMAT.md); repeat it to pool several files"),
                as_json: bool = typer.Option(False, "--json", help="print one JSON object"),
                cross_validate: bool = typer.Option(False, "--cv", help="leave-one-how-to-out: learn word senses "
                                                                        "from the other how-tos of the file"),
                loso: bool = typer.Option(False, "--loso", help="leave-one-set-out over the --gold files: learn word "
                                                                "senses from the other files"),
                untrained: Optional[List[Path]] = typer.Option(None, "--untrained", help="with --loso: a gold file "
                                                               "scored but kept out of every training (repeatable)"),
                virtualhome: Optional[Path] = typer.Option(None, "--virtualhome", help="SILVER coverage on VirtualHome "
                                                           "descriptions (JSON Lines) instead of a gold file"),
                limit: Optional[int] = typer.Option(None, "--limit", min=1, help="with --virtualhome: first N records"),
                errors: bool = typer.Option(False, "--errors", help="also list every failure: where, its cause, "
                                                                    "gold vs predicted")) -> None:
    """Score the importer against a gold file: the paper's Tables 2/3 and Fig. 15, plus word senses
    (or, with --virtualhome, silver coverage figures on VirtualHome task descriptions)."""
    from app.importer import evaluate as ev
    from app.importer.errors import ImporterError
    from app.importer.render import print_report

    if virtualhome is not None:
        from app.importer.silver import evaluate_silver, print_silver

        try:
            silver = evaluate_silver(virtualhome, limit)
        except ImporterError as err:
            _fail(str(err))
        if as_json:
            _print_json(silver.to_json())
        else:
            print_silver(silver)
        return
    golds = list(gold or []) + [u for u in untrained or [] if u not in (gold or [])]
    if not golds:
        _fail("give --gold FILE (or --virtualhome FILE for silver coverage)")
    if loso and cross_validate:
        _fail("choose --cv (leave one how-to out) or --loso (leave one gold file out), not both")
    if untrained and not loso:
        _fail("--untrained only makes sense with --loso")
    try:
        if loso:
            report = ev.leave_one_set_out(golds, untrained or [])
        else:
            report = ev.combine(ev.cross_validate(g) if cross_validate else ev.evaluate(g) for g in golds)
    except ImporterError as err:
        _fail(str(err))
    if as_json:
        _print_json(report.to_json(errors=errors))
        return
    print_report(report)
    if errors:
        from app.importer.render import error_lines

        print("\n".join(error_lines(report)))


@bench_app.command("import")
def bench_import(as_json: bool = typer.Option(False, "--json", help="print one JSON object")) -> None:
    """Importer speed: a 12-step how-to after warm-up, start-up with models loaded, peak memory."""
    from app.bench.importer import run

    run(as_json)

# --- probcog -----------------------------------------------------------------------------


@probcog_app.command("query")
def probcog_query(
        model: str = typer.Option(..., "--model", help="our YAML, a ProbCog .blnd, a directory, or 'table_setting'"),
        evidence: Optional[Path] = typer.Option(None, "--evidence", help="file of ground atoms, one a line"),
        query: list[str] = typer.Option(..., "--query", help="atom pattern, e.g. usesAnyIn(P1,?u,M); repeatable"),
        method: str = typer.Option("auto", "--method", help="auto | exact | sampling"),
        samples: int = typer.Option(20000, "--samples", min=1), seed: int = typer.Option(0, "--seed"),
        as_json: bool = typer.Option(False, "--json", help="print one JSON object")) -> None:
    """Probabilities of the ground atoms matching the query patterns, given the evidence."""
    from app.probcog.database import Database
    from app.probcog.errors import ProbcogError
    from app.probcog.service import load_model, query as run_query
    try:
        bln = load_model(model)
        ev = Database.from_file(evidence) if evidence is not None else Database()
        result = run_query(bln, ev, query, method=method, samples=samples, seed=seed)
    except ProbcogError as exc:
        _fail(str(exc))
    if as_json:
        _print_json({"results": result.results, "method": result.method, "seconds": round(result.seconds, 4),
                     "algorithm": result.algorithm, "ess": result.ess})
        return
    width = max(len(k) for k in result.results)
    for key, p in result.results.items():
        typer.echo(f"{key:<{width}}  {p:.4f}")
    ess = f", ESS {result.ess:.0f}" if result.ess is not None else ""
    typer.echo(f"({result.method}: {result.algorithm}, {result.seconds:.3f} s{ess})")


@bench_app.command("probcog")
def bench_probcog(as_json: bool = typer.Option(False, "--json", help="print one JSON object")) -> None:
    """BLN inference: query1 latency (exact, sampling), learning time, 6 persons on 4 vs 6 seats."""
    from app.bench.probcog import run
    result = run(as_json=as_json)
    if as_json:
        _print_json(result)

# --- bench -------------------------------------------------------------------------------


@bench_app.command("projection")
def bench_projection(as_json: bool = typer.Option(False, "--json", help="print one JSON object")) -> None:
    """Projection speed: the default table-setting plan (4 persons, both tables), x real time."""
    from app.bench.projection import run
    result = run(as_json=as_json)
    if as_json:
        _print_json(result)


@bench_app.command("api")
def bench_api(as_json: bool = typer.Option(False, "--json", help="print one JSON object"),
              plans: int = typer.Option(10_000, min=1), requests: int = typer.Option(6000, min=1),
              threads: int = typer.Option(4, min=1),
              api_workers: int = typer.Option(2, min=1, help="uvicorn workers (one per core here)")) -> None:
    """Plan-library browse endpoints: req/s and p50/p95 latency over 10,000 plans (SQLite)."""
    from app.bench.api import run
    result = run(as_json=as_json, plans=plans, requests=requests, threads=threads, api_workers=api_workers)
    if as_json:
        _print_json(result)


def main() -> None:
    app()


if __name__ == "__main__":
    main()
